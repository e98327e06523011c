#!/usr/bin/env bash
# Configures and builds fdem in Release in ./build (ccache is used when present).
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/setup.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j2
