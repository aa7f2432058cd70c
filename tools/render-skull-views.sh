#!/usr/bin/env bash
# Renders the skull from the front, three-quarter and side with `quatskull render` and joins the views
# into docs/skull-views.png (the contact sheet the README shows). Needs a build (tools/demo.sh or
# tools/test.sh) and ImageMagick's `convert` (apt-get install imagemagick).
set -euo pipefail
cd "$(dirname "$0")/.."
exe=build/bin/quatskull
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
for view in "front 0" "threequarter 35" "side 90"; do
  set -- $view
  # One key: the skull 6.5 units in front of the camera, turned $2 degrees about y, half size.
  cat > "$tmp/$1.json" <<JSON
{"version": 1, "loop": false, "keyframes": [
  {"time": 0, "translation": [0, -0.2, -6.5], "scale": 0.5, "rotation": {"axis": [0, 1, 0], "degrees": $2}}
]}
JSON
  VK_DRIVER_FILES=${VK_DRIVER_FILES:-/usr/share/vulkan/icd.d/lvp_icd.x86_64.json} \
    "$exe" render --keyframes "$tmp/$1.json" --time 0 --size 480x400 --msaa 4 --out "$tmp/$1.png"
done
convert "$tmp/front.png" "$tmp/threequarter.png" "$tmp/side.png" +append -resize 75% docs/skull-views.png
echo "wrote docs/skull-views.png"
