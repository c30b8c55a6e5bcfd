#!/usr/bin/env bash
# Installs every Debian package seatfe needs and the dashboard's Python packages into .venv
# (idempotent). Verified on Debian 12.
# Usage: bash scripts/setup.sh        (run as root, or with sudo available)
set -euo pipefail
cd "$(dirname "$0")/.."
PKGS=(libeigen3-dev liblcm-dev liblcm-bin liblcm-java libsundials-dev libembree-dev libcgal-dev
  libgtest-dev libgmock-dev libbenchmark-dev ninja-build cmake libgmp-dev libmpfr-dev
  libboost-dev libsuitesparse-dev libopenblas-dev liblapack-dev zlib1g-dev libpng-dev libhypre-dev libtomlplusplus-dev nlohmann-json3-dev libcli11-dev libopenmpi-dev openmpi-bin pkg-config g++ make python3
  python3-venv clang-format clang libclang-rt-14-dev default-jdk-headless libjchart2d-java)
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
# The dashboard's Python packages (PyPI) in .venv: lcm (wire-compatible with the C++ LCM 1.3.1),
# numpy, matplotlib. Versions pinned: the ones this project was tested with.
VENV_PKGS=(lcm==1.5.3 numpy==2.4.6 matplotlib==3.11.2)
if .venv/bin/python3 -c "import lcm, numpy, matplotlib" 2>/dev/null; then
  echo "setup: .venv has the dashboard's packages"
else
  echo "setup: creating .venv with ${VENV_PKGS[*]}"
  python3 -m venv .venv
  .venv/bin/pip install -q --disable-pip-version-check "${VENV_PKGS[@]}" || {
    echo "setup: pip could not install ${VENV_PKGS[*]} into .venv (is PyPI reachable?)" >&2
    exit 1
  }
fi
