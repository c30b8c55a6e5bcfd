#!/usr/bin/env bash
# Installs every Debian package seatfe needs (idempotent). Verified on Debian 12.
# Usage: bash scripts/setup.sh        (run as root, or with sudo available)
set -euo pipefail
PKGS=(libeigen3-dev liblcm-dev liblcm-bin liblcm-java libsundials-dev libembree-dev libcgal-dev
  libgtest-dev libgmock-dev libbenchmark-dev ninja-build cmake libgmp-dev libmpfr-dev
  libboost-dev libsuitesparse-dev pkg-config g++ make python3 python3-venv clang-format)
SUDO=""
if [ "$(id -u)" != "0" ]; then SUDO="sudo"; fi
missing=()
for p in "${PKGS[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]}"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
else
  echo "setup: all Debian packages present"
fi
