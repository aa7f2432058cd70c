#!/usr/bin/env bash
# Installs the Debian packages quatskull needs, only those that are missing (idempotent).
# As root it uses apt-get, otherwise sudo; if neither works it prints the list to install by hand.
set -euo pipefail
packages=(
  build-essential cmake ninja-build pkg-config
  libvulkan-dev mesa-vulkan-drivers vulkan-validationlayers vulkan-tools glslang-tools
  libglfw3-dev libglm-dev libtinygltf-dev nlohmann-json3-dev libtinyobjloader-dev libstb-dev
  libspng-dev libdeflate-dev zlib1g-dev libgtest-dev libgmock-dev libbenchmark-dev libcli11-dev libimgui-dev libmeshoptimizer-dev
  libavcodec-dev libavformat-dev libswscale-dev libavutil-dev ffmpeg
  xvfb xauth libxtst6 python3 clang-format clang-tidy-14
  clang-14 libclang-rt-14-dev llvm-14
)
# libav*-dev: `render --out loop.mp4/.webm/.gif` (bookworm's libavcodec59 links libx264 and libvpx);
# ffmpeg: ffprobe and decoding in the video tests.
# libxtst6: the window idle test presses a key through X's test extension while the window waits.
# clang-14 + libclang-rt-14-dev: the fuzz preset (-fsanitize=fuzzer takes libFuzzer from clang's runtime
# library package; the separate libfuzzer-14-dev is not needed); llvm-14: llvm-symbolizer for
# readable sanitizer stacks.
# node + npm run the glTF checks (tests/gltf: Khronos glTF-Validator, three.js), whose packages CTest
# installs into the build tree. A node that came with its own npm (e.g. NodeSource's) is kept: Debian's
# npm package conflicts with it.
if ! command -v node >/dev/null 2>&1 || ! command -v npm >/dev/null 2>&1; then
  packages+=(nodejs npm)
fi
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "setup-deps: all ${#packages[@]} packages are installed"
  exit 0
fi
echo "setup-deps: installing ${missing[*]}"
if [ "$(id -u)" -eq 0 ]; then
  apt=(env DEBIAN_FRONTEND=noninteractive apt-get)
elif command -v sudo >/dev/null 2>&1 && sudo -n true 2>/dev/null; then
  apt=(sudo env DEBIAN_FRONTEND=noninteractive apt-get)
else
  echo "setup-deps: cannot install packages (not root, no sudo). Install them with:" >&2
  echo "  sudo apt-get update && sudo apt-get install -y ${missing[*]}" >&2
  exit 1
fi
"${apt[@]}" update -qq
"${apt[@]}" install -y -qq --no-install-recommends "${missing[@]}"
