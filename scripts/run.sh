#!/usr/bin/env bash
# The main job: installs the dependencies, builds, and solves the shipped example deck
# (a seat-foam block settling under a 4 kg dead load by dynamic relaxation), then prints the
# summary. Outputs (VTU/PVD for ParaView, summary.json) go to out/foam_block_dead_load/.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
./build/harness/seatfe solve data/examples/foam_block_dead_load.k --out out/foam_block_dead_load "$@"
