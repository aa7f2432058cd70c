#!/usr/bin/env bash
# Fresh machine -> running demo: installs dependencies, builds, then opens the window when a display
# is there; otherwise renders the default animation headless and says where the images went.
set -euo pipefail
cd "$(dirname "$0")/.."
tools/setup-deps.sh
cmake --preset default -DQS_TEST_SUITES= >/dev/null
cmake --build --preset default
exe=build/bin/quatskull
if [ -n "${DISPLAY:-}${WAYLAND_DISPLAY:-}" ]; then
  set +e
  "$exe" "$@"
  rc=$?
  set -e
  [ $rc -ne 4 ] && exit $rc
  echo "demo: no usable display; rendering headless instead"
else
  echo "demo: no DISPLAY or WAYLAND_DISPLAY; rendering the default animation headless"
fi
out=build/demo-frames
"$exe" render --frames 0:480:10 --out "$out"  # every 1/6 s of the 8 s loop
echo "demo: wrote $(ls "$out" | wc -l) frames of the default animation to $PWD/$out"
