#!/usr/bin/env bash
# Installs, builds and runs the main job on the built-in characters: builds the cast with its
# aura meshes (out/cast), authors a two-person hug on the average man and woman (out/scene),
# retargets it onto the tall and the heavy character (out/retarget) and prints the summary.
# A clip converted offline can afford the penetration guard that live streams leave off.
set -euo pipefail
cd "$(dirname "$0")/.."

bash scripts/build.sh
bin=build/bin
mkdir -p out
if ! ls out/cast/*.aura > /dev/null 2>&1; then
  "$bin/aura-build" cast --out out/cast --summary out/cast/summary.json
fi
"$bin/aura-scene" --kind hug --assets out/cast --out out/scene
"$bin/aura-retarget" --source out/scene/a.bvh out/scene/b.bvh --targets tall heavy \
  --assets out/cast --out out/retarget --report out/retarget/report.json --guard-rounds 2
echo "report: out/retarget/report.json; retargeted clips: out/retarget/*.bvh"
