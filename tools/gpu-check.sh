#!/usr/bin/env bash
# The real-GPU check (issue 24), in two halves:
#   tools/gpu-check.sh pack [BUILD]   here: packs what the binary needs into .gpu-pack/ (ignored by git):
#                                     quatskull and qs_golden (stripped), their data, every shared library
#                                     they load except glibc's, and the Khronos validation layer with its
#                                     manifest, as one .tar.xz (the device tool carries at most 64 MiB).
#   tools/gpu-check.sh run [--driver nvidia|lavapipe] [--out DIR]
#                                     there (or here): unpacks, then 1) --list-devices must show the
#                                     wanted driver's device as chosen, 2) every golden case is rendered
#                                     with --validate=best-practices (0 messages outside the allow-list)
#                                     and compared with lavapipe's goldens: exact on lavapipe, within
#                                     golden::kCrossDriverTolerance elsewhere, statistics per case,
#                                     3) a montage of the renders to look at, 4) bench --json.
# One run on the GPU machine (no network, no Debian packages of ours), from the repository root:
#   device run, carry [".gpu-pack"], command: tools/gpu-check.sh run --driver nvidia --out $OUT
# Exit status: 0 when every check passed, 1 otherwise (the files under --out say which).
set -uo pipefail
cd "$(dirname "$0")/.."
pack_dir=.gpu-pack
lvp_key=lvp-mesa22.3.6-llvm15  # the goldens' driver key

pack() {
  local build=${1:-build} stage=/tmp/qs-gpu-pack.$$
  set -e
  rm -rf "$stage" && mkdir -p "$stage/bin" "$stage/lib" "$stage/layer" "$stage/share"
  strip -o "$stage/bin/quatskull" "$build/bin/quatskull"
  strip -o "$stage/bin/qs_golden" "$build/tests/golden/qs_golden"
  cp -rL "$build/share/quatskull" "$stage/share/"
  # Every library either binary loads, except the C library's own (the machine's glibc is newer).
  { ldd "$build/bin/quatskull"; ldd "$build/tests/golden/qs_golden"; } | awk '/=>/ {print $3}' | sort -u |
    grep -v -E '/(libc|libm|libdl|libpthread|librt|libresolv|ld-linux[^/]*)\.so' |
    while read -r lib; do cp -L "$lib" "$stage/lib/"; done
  cp -L /usr/lib/x86_64-linux-gnu/libVkLayer_khronos_validation.so "$stage/layer/"
  sed 's|"library_path": *"[^"]*"|"library_path": "./libVkLayer_khronos_validation.so"|' \
    /usr/share/vulkan/explicit_layer.d/VkLayer_khronos_validation.json >"$stage/layer/VkLayer_khronos_validation.json"
  mkdir -p "$pack_dir"
  tar -C "$stage" -cf - . | xz -T2 -6 >"$pack_dir/pack.tar.xz"
  rm -rf "$stage"
  du -h "$pack_dir/pack.tar.xz"
}

# Prints and logs one line.
say() { echo "$*" | tee -a "$out/summary.txt"; }

run_checks() {
  local driver=lavapipe
  out=/tmp/qs-gpu-check
  while [ $# -gt 0 ]; do
    case $1 in
      --driver) driver=$2; shift 2 ;;
      --out) out=$2; shift 2 ;;
      *) echo "usage: $0 run [--driver nvidia|lavapipe] [--out DIR]" >&2; exit 2 ;;
    esac
  done
  mkdir -p "$out" && : >"$out/summary.txt"
  local root=/tmp/qs-gpu-root
  rm -rf "$root" && mkdir -p "$root" && xz -dc "$pack_dir/pack.tar.xz" | tar -C "$root" -xf - || exit 1
  # The C++ runtime: the machine's own where it has one (it is at least as new on any distribution
  # with a newer glibc, and a vendor driver loaded into the process may need its newer symbols).
  if /sbin/ldconfig -p 2>/dev/null | grep -q 'libstdc++.so.6 '; then rm -f "$root/lib/libstdc++.so.6" "$root/lib/libgcc_s.so.1"; fi
  export LD_LIBRARY_PATH="$root/lib${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}" VK_LAYER_PATH="$root/layer"
  case $driver in
    nvidia) export VK_DRIVER_FILES=${QS_NVIDIA_ICD:-/usr/local/nvidia/share/vulkan/icd.d/nvidia_icd.json}
            [ -f "$VK_DRIVER_FILES" ] || VK_DRIVER_FILES=$(ls /usr/share/vulkan/icd.d/nvidia_icd*.json /etc/vulkan/icd.d/nvidia_icd*.json 2>/dev/null | head -1)
            want='NVIDIA' ;;
    lavapipe) export VK_DRIVER_FILES=/usr/share/vulkan/icd.d/lvp_icd.x86_64.json; want='llvmpipe' ;;
    *) echo "unknown --driver $driver (nvidia or lavapipe)" >&2; exit 2 ;;
  esac
  export VK_ICD_FILENAMES=$VK_DRIVER_FILES
  local qs="$root/bin/quatskull" fail=0
  say "driver $driver: VK_DRIVER_FILES=$VK_DRIVER_FILES"
  command -v nvidia-smi >/dev/null && nvidia-smi --query-gpu=name,driver_version --format=csv,noheader | tee -a "$out/summary.txt"
  "$qs" --list-devices >"$out/devices.txt" 2>&1
  cat "$out/devices.txt" | tee -a "$out/summary.txt"
  if grep -q "^\* .*$want" "$out/devices.txt"; then say "ok: the $want device is chosen"; else say "FAIL: no chosen $want device"; fail=1; fi
  golden_cases || fail=1
  bench_json "$driver" || fail=1
  say "gpu-check: $([ $fail = 0 ] && echo PASS || echo FAIL)"
  return $fail
}

# Every golden case under best practices, compared with lavapipe's golden; one line of statistics each.
golden_cases() {
  local ok=0 against=() names=() key renders=/tmp/qs-gpu-golden
  rm -rf "$renders"
  key=$("$root/bin/quatskull" render --print-driver-key 2>/dev/null)
  [ "$key" = "$lvp_key" ] || against=(--against "$lvp_key")
  say "render key $key; goldens of $lvp_key${against:+ (cross-driver tolerance)}"
  for c in $(awk '/^[a-z0-9_]+ / {print $1}' tests/golden/cases.txt); do
    "$root/bin/qs_golden" run --validate best-practices "${against[@]}" --quatskull "$root/bin/quatskull" \
      --cases tests/golden/cases.txt --goldens tests/golden --out "$renders" --skull assets/models/skull.glb \
      --case "$c" >>"$out/golden.log" 2>&1 || ok=1
    grep -E "^(PASS|FAIL) $c:|^qs_golden: case $c" "$out/golden.log" | tail -1 | tee -a "$out/summary.txt"
    names+=("$renders/$key/$c/actual.png")
  done
  grep -h "allow-list" "$out/golden.log" | sort | uniq -c | tee -a "$out/summary.txt"
  [ $ok = 0 ] || say "FAIL: a golden case failed or had a validation message (golden.log)"
  # The 400x300 cases side by side, to look at (t7_compare is 480x360: montage wants one size).
  local same=()
  for f in "${names[@]}"; do case $f in *t7_compare*) ;; *) [ -f "$f" ] && same+=("$f") ;; esac; done
  [ ${#same[@]} -gt 0 ] && "$root/bin/qs_golden" montage "${same[@]}" --out "$out/montage.png" --columns 6
  cp "$renders/$key/t7_compare/actual.png" "$out/t7_compare.png" 2>/dev/null
  cat "$renders/$key"/*/results.json >"$out/golden-results.json" 2>/dev/null  # every case's statistics
  return $ok
}

bench_json() {
  if "$root/bin/quatskull" bench --json --frames 30 --warmup 5 >"$out/bench-$1.json" 2>>"$out/bench.log"; then
    say "bench --json: $out/bench-$1.json"
  else
    say "FAIL: bench (bench.log)"
    return 1
  fi
}

case ${1:-} in
  pack) shift; pack "$@" ;;
  run) shift; run_checks "$@" ;;
  *) echo "usage: $0 pack [BUILD] | run [--driver nvidia|lavapipe] [--out DIR]" >&2; exit 2 ;;
esac
