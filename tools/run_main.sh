#!/usr/bin/env bash
# Sets everything up, builds, and runs the main job (the default scene).
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/build.sh
scene=${1:-prm/planar_slide.prm}
[ -f "$scene" ] || scene=prm/column_under_gravity.prm
# The main job is rerun as a whole: its earlier output is replaced.
./build/fdem --overwrite "$scene"
