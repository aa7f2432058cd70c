#!/usr/bin/env bash
# Runs clang-tidy (the checks in .clang-tidy) over the project's own sources under src/ and tools/, with
# every warning an error. Needs a configured build tree with compile_commands.json (default: build/,
# which tools/test.sh makes); pass another as the first argument. Fix a finding, or where the code is
# right as written, say why in a NOLINTNEXTLINE(check-name) comment.
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
command -v run-clang-tidy-14 >/dev/null || { echo "check-tidy: run-clang-tidy-14 not found (tools/setup-deps.sh)" >&2; exit 2; }
[ -f "$build/compile_commands.json" ] || { echo "check-tidy: $build/compile_commands.json not found (configure first)" >&2; exit 2; }
jobs=$(nproc)
# Only files the project builds and tracks: compile_commands.json also lists generated ImGui backends.
mapfile -t files < <(git ls-files -- 'src/*.cpp' 'tools/*.cpp')
log=$(mktemp)
trap 'rm -f "$log"' EXIT
# run-clang-tidy-14 has no -warnings-as-errors: a finding is any "file:line:col: warning|error:" line
# (its own exit status also catches a file clang-tidy could not compile).
status=0
run-clang-tidy-14 -p "$build" -quiet -j "$jobs" "${files[@]/#/$PWD/}" >"$log" 2>&1 || status=$?
sed -i 's/\x1b\[[0-9;]*m//g' "$log"  # it colours its output even into a file
if [ $status -ne 0 ] || grep -qE "^[^ ]+:[0-9]+:[0-9]+: (warning|error):" "$log"; then
  grep -E "^[^ ]+:[0-9]+:[0-9]+: (warning|error):" "$log" | sort -u >&2 || tail -20 "$log" >&2
  echo "check-tidy: findings above" >&2
  exit 1
fi
echo "check-tidy: ${#files[@]} files clean ($(clang-tidy-14 --version | grep -o 'version [0-9.]*'))"
