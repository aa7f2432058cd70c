#!/usr/bin/env bash
# Fresh machine -> all tests: installs dependencies, builds with warnings as errors, runs CTest
# (unit, CLI, golden-image and window tests; the window tests start their own Xvfb).
set -euo pipefail
cd "$(dirname "$0")/.."
tools/setup-deps.sh
cmake --preset ci
cmake --build --preset ci
ctest --preset ci -j2 "$@"
