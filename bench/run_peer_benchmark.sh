#!/usr/bin/env bash
# Installs CalculiX (Debian calculix-ccx), builds, and runs the peer benchmark.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
dpkg-query -W -f='${Status}' calculix-ccx 2>/dev/null | grep -q "install ok installed" || {
  SUDO=""; [ "$(id -u)" = "0" ] || SUDO=sudo
  $SUDO apt-get update -qq && DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends calculix-ccx
}
bash scripts/build.sh
./build/bench/bench_peer_calculix "$@"
