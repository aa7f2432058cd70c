#!/usr/bin/env bash
# Fuzzes the project's input parsers with libFuzzer (tests/fuzz/; docs/testing.md "Fuzzing").
#   tools/fuzz.sh TARGET SECONDS [libFuzzer options...]
# TARGET is json, keyframes, obj, gltf, glb, gltf_anim, skull_txt, m3d, png or png_encode, or "all" for each
# in turn (SECONDS each). Builds the `fuzz` preset (clang-14, build-fuzz/) and runs one fuzzing process per target.
# New inputs go to build-fuzz/corpus/TARGET (the committed seeds in tests/fuzz/corpus/TARGET are read,
# never written); a crash, leak, timeout or absurd allocation is saved in build-fuzz/crashes/TARGET/
# and ends the run with a non-zero exit. Copy such a file to tests/fuzz/corpus/TARGET/crash_<what>
# (the replay test then runs it in every build) and add a regression test next to the code it hit.
set -euo pipefail
cd "$(dirname "$0")/.."
targets=(json keyframes obj gltf glb gltf_anim skull_txt m3d png png_encode)
usage() {
  echo "usage: tools/fuzz.sh {${targets[*]}|all} SECONDS [libFuzzer options...]" >&2
  exit 2
}
[ $# -ge 2 ] || usage
target=$1
seconds=$2
shift 2
[[ $seconds =~ ^[0-9]+$ ]] || usage
if [ "$target" = all ]; then
  selected=("${targets[@]}")
else
  [[ " ${targets[*]} " == *" $target "* ]] || usage
  selected=("$target")
fi

dict_for() {
  case $1 in
    json | keyframes) echo json ;;
    gltf | glb) echo gltf ;;
    *) echo "$1" ;;
  esac
}

cmake --preset fuzz >/dev/null
if [ "$target" = all ]; then
  cmake --build --preset fuzz
else
  cmake --build --preset fuzz --target "fuzz_$target"
fi

failed=()
for t in "${selected[@]}"; do
  mkdir -p "build-fuzz/corpus/$t" "build-fuzz/crashes/$t"
  echo "== fuzz_$t for ${seconds}s =="
  dict=tests/fuzz/$(dict_for "$t").dict
  dict_opt=()
  [ -f "$dict" ] && dict_opt=(-dict="$dict")  # png_encode reads pixels: no tokens to suggest
  # -malloc_limit_mb: a single allocation of 512 MiB from a few-KiB input is the "absurd allocation"
  # of issue 11; -timeout: any input slower than 10 s is a hang.
  if ! UBSAN_OPTIONS=print_stacktrace=1 "build-fuzz/tests/fuzz/fuzz_$t" \
      -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -malloc_limit_mb=512 \
      -print_final_stats=1 "${dict_opt[@]}" \
      -artifact_prefix="build-fuzz/crashes/$t/" "$@" "build-fuzz/corpus/$t" "tests/fuzz/corpus/$t"; then
    failed+=("$t")
  fi
done
if [ ${#failed[@]} -gt 0 ]; then
  echo "fuzz: findings in ${failed[*]} (see build-fuzz/crashes/)" >&2
  exit 1
fi
