#!/usr/bin/env bash
# Installs the Debian packages (if missing) and builds Aura into build/ (or $AURA_BUILD_DIR).
# Usage: scripts/build.sh [--sanitize] [extra cmake -D options]
set -euo pipefail
cd "$(dirname "$0")/.."

build_dir=${AURA_BUILD_DIR:-build}
cmake_args=(-DCMAKE_BUILD_TYPE=Release)
if [ "${1:-}" = "--sanitize" ]; then
  shift
  build_dir=${AURA_BUILD_DIR:-build-sanitize}
  cmake_args=(-DCMAKE_BUILD_TYPE=RelWithDebInfo -DAURA_SANITIZE=ON)
fi

bash scripts/install-deps.sh
cmake -S . -B "$build_dir" "${cmake_args[@]}" "$@" > /dev/null
cmake --build "$build_dir" -j"$(nproc)"
echo "build: binaries in $build_dir/bin"
