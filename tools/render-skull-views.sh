#!/usr/bin/env bash
# Renders the skull from the front, three-quarter, side and top with `quatskull render` and joins the
# views into docs/skull-views.png (the contact sheet docs/architecture.md shows). Needs a build (tools/demo.sh or
# tools/test.sh) and, for the sheet, ImageMagick's `convert` (apt-get install imagemagick).
#   tools/render-skull-views.sh [MODEL [OUT.png [VIEWS_DIR]]]
# MODEL defaults to the bundled skull, OUT.png to docs/skull-views.png; OUT.png "-" writes no sheet.
# With VIEWS_DIR the single views are kept there (front.png, threequarter.png, side.png, top.png), with
# empty.png, the same scene without the model: a view's pixels that differ from it are the model's
# silhouette (tests/skullgen measures the views' proportions that way). QUATSKULL names the executable
# (default build/bin/quatskull).
set -euo pipefail
cd "$(dirname "$0")/.."
exe=${QUATSKULL:-build/bin/quatskull}
model=${1:-assets/models/skull.glb}
out=${2:-docs/skull-views.png}
keep=${3:-}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
# name, rotation axis, degrees, translation. The camera sits at (0, 2, -15) looking along +z; the skull
# stands 8.5 units in front of it at half size. The top view tips the crown toward the camera (face
# at the bottom of the picture) and moves the skull back so it fills the frame like the others. The
# empty view puts the model behind the camera.
views=("front 0,1,0 0 0,-0.2,-6.5" "threequarter 0,1,0 35 0,-0.2,-6.5" "side 0,1,0 90 0,-0.2,-6.5"
       "top 1,0,0 -80 0,1.2,-4.5")
if [[ -n $keep ]]; then views+=("empty 0,1,0 0 0,0,-100"); fi
files=()
for view in "${views[@]}"; do
  read -r name axis degrees at <<<"$view"
  cat > "$tmp/$name.json" <<JSON
{"version": 1, "loop": false, "keyframes": [
  {"time": 0, "translation": [$at], "scale": 0.5, "rotation": {"axis": [$axis], "degrees": $degrees}}
]}
JSON
  VK_DRIVER_FILES=${VK_DRIVER_FILES:-/usr/share/vulkan/icd.d/lvp_icd.x86_64.json} \
    "$exe" render --model "$model" --keyframes "$tmp/$name.json" --time 0 --size 480x400 --msaa 4 \
    --out "$tmp/$name.png"
  if [[ $name != empty ]]; then files+=("$tmp/$name.png"); fi
  if [[ -n $keep ]]; then
    mkdir -p "$keep"
    cp "$tmp/$name.png" "$keep/$name.png"
  fi
done
if [[ $out != - ]]; then
  convert "${files[@]}" +append -resize 75% "$out"
  echo "wrote $out"
fi
