#!/usr/bin/env bash
# Installs, builds and runs the whole test suite under ctest.
# Usage: scripts/test.sh [--sanitize]   (--sanitize: AddressSanitizer + UBSan build)
set -euo pipefail
cd "$(dirname "$0")/.."

build_dir=build
if [ "${1:-}" = "--sanitize" ]; then build_dir=build-sanitize; fi
bash scripts/build.sh "$@"
cd "$build_dir"
ctest --output-on-failure -j"$(nproc)" --timeout 900
