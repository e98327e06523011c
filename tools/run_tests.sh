#!/usr/bin/env bash
# Sets everything up, builds, and runs the whole default test suite with ctest.
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/build.sh
cd build
ctest -j2 --output-on-failure "$@"
