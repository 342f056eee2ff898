#!/usr/bin/env bash
# Installs, builds and runs the main job: builds the built-in cast of characters with their
# aura meshes into out/cast and prints the summary.
set -euo pipefail
cd "$(dirname "$0")/.."

bash scripts/build.sh

mkdir -p out/cast
./build/bin/aura-build cast --out out/cast --json | tee out/cast/summary.json
echo "summary: out/cast/summary.json"
