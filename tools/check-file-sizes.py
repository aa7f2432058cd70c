#!/usr/bin/env python3
"""Fails when a source file under src/ is over 500 lines (issue 20: a file that long holds more than one
job; split it by what its parts do). Function length (60 lines) is clang-tidy's
readability-function-size in .clang-tidy (CI step 2). Run by CTest as lint.file_sizes.

usage: check-file-sizes.py [SRC_DIR] [--max N]   (default: the src/ next to this script's tools/, 500)
"""
import pathlib
import sys

SUFFIXES = {".h", ".hpp", ".cpp", ".cc", ".c"}


def main(argv):
    args = [a for a in argv if not a.startswith("--max")]
    limit = 500
    for i, a in enumerate(argv):
        if a == "--max" and i + 1 < len(argv):
            limit = int(argv[i + 1])
            args.remove(argv[i + 1])
    root = pathlib.Path(args[0]) if args else pathlib.Path(__file__).resolve().parent.parent / "src"
    files = sorted(p for p in root.rglob("*") if p.suffix in SUFFIXES and p.is_file())
    if not files:
        print(f"check-file-sizes: no source files under {root}", file=sys.stderr)
        return 2
    over = []
    for p in files:
        n = len(p.read_text(encoding="utf-8", errors="replace").splitlines())
        if n > limit:
            over.append((p, n))
    for p, n in over:
        print(f"{p}: {n} lines (at most {limit}: split it by what its parts do)", file=sys.stderr)
    if over:
        return 1
    largest = max(files, key=lambda p: len(p.read_text(encoding="utf-8", errors="replace").splitlines()))
    print(f"check-file-sizes: {len(files)} files, none over {limit} lines (largest {largest.relative_to(root)})")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
