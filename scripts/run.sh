#!/usr/bin/env bash
# The main job: installs the dependencies, builds, and runs the seating study of the default
# configuration (SPA0: seat pan flat, backrest at 100 degrees, the 1.74 m / 80 kg subject):
# the body is built and meshed, settles under gravity on the seat, Newton's method takes it
# from there to the static equilibrium, and the measures are printed beside the experiment's. Outputs (frame JSON, PNG pressure maps, VTU/PVD for
# ParaView) go to out/SPA0/. Extra arguments go to `seatfe run` (e.g. --coarse).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
./build/harness/seatfe run data/scenarios/SPA0.toml "$@"
