#!/usr/bin/env bash
# Fresh machine -> all tests: installs dependencies, builds, runs CTest (unit, CLI, golden-image, install
# and window tests; the window tests start their own Xvfb). Under CI (CI=true) warnings are errors.
# Shares build/ with tools/demo.sh, so running one after the other does not rebuild.
set -euo pipefail
cd "$(dirname "$0")/.."
tools/setup-deps.sh
werror=OFF
[ "${CI:-}" = true ] && werror=ON
cmake --preset default -DQS_WERROR=$werror -DQS_TEST_SUITES=
cmake --build --preset default
ctest --preset default -j2 "$@"
