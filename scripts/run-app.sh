#!/usr/bin/env bash
# Installs dependencies, builds sculptkit (Release) and launches the app on the bundled sample.
# Extra arguments go to the app, e.g. scripts/run-app.sh path/to/character.gltf
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release
cmake --build build -j "$(nproc)"
if [ "$#" -eq 0 ]; then set -- assets/sample_arm.glb; fi
exec build/bin/sculptkit "$@"
