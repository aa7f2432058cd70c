#!/usr/bin/env bash
# Checks that the git-tracked C++ sources (src, tests, bench, tools) are formatted as .clang-format says,
# without changing any file: clang-format --dry-run -Werror reports every difference and exits non-zero if
# there is one. To fix a file: clang-format -i FILE.
set -euo pipefail
cd "$(dirname "$0")/.."
command -v clang-format >/dev/null || { echo "check-format: clang-format not found (tools/setup-deps.sh)" >&2; exit 2; }
# Neither third-party nor generated C++ is tracked today; list such paths here (git pathspecs) if any come.
exclude=()
mapfile -d '' files < <(git ls-files -z -- \
  'src/*.cpp' 'src/*.h' 'src/*.inl' 'tests/*.cpp' 'tests/*.h' 'tests/*.inl' \
  'bench/*.cpp' 'bench/*.h' 'tools/*.cpp' 'tools/*.h' 'tools/*.inl' "${exclude[@]/#/:!}")
if [ ${#files[@]} -eq 0 ]; then
  echo "check-format: no tracked C++ sources found" >&2
  exit 2
fi
clang-format --dry-run -Werror "${files[@]}"
echo "check-format: ${#files[@]} files formatted as .clang-format says ($(clang-format --version))"
