#!/usr/bin/env python3
"""Checks that every relative link and image in README.md and docs/**/*.md resolves.

    tools/check-links.py [--installed] ROOT

ROOT is the source tree, or with --installed the installed documentation folder
(PREFIX/share/doc/quatskull, where `cmake --install` puts README.md, LICENSE and all of docs/).

A link resolves when the file or folder it names exists and, for `FILE.md#anchor` or `#anchor`,
the anchor is a heading of that file (GitHub's rule: lower case, punctuation dropped, spaces to
hyphens, `-1`, `-2`, ... for repeated headings). Links with a scheme (https:, mailto:) are not
fetched. Links into the source-only folders (REPO_ONLY: src/, tools/, tests/, ...) are checked in
the source tree and skipped in the installed tree, where those folders do not exist; an image there
is an error in both, because the installed documents would show a broken picture. Links inside code
(fenced blocks and `spans`) are not links. Exit 0 when everything resolves, else 1 with one
`FILE:LINE: ...` line per broken link.
"""
import argparse
import functools
import os
import re
import sys

# Folders and files that exist in the source tree only (not installed under share/doc/quatskull).
REPO_ONLY = ("src/", "tools/", "tests/", "bench/", "shaders/", "assets/", "cmake/", ".ci/",
             "CMakeLists.txt", "CMakePresets.json")

FENCE = re.compile(r"^\s*(```|~~~)")
CODE_SPAN = re.compile(r"(`+)(?:(?!\1).)+?\1")
# [text](target "title") and ![alt](target); text may hold one level of [...] (an image in a link).
INLINE = re.compile(r"(!?)\[((?:[^\[\]]|\[[^\[\]]*\])*)\]\(\s*<?([^)\s>]*)>?(?:\s+\"[^\"]*\")?\s*\)")
REFERENCE = re.compile(r"^\s{0,3}\[[^\]]+\]:\s*<?(\S+?)>?(?:\s+\"[^\"]*\")?\s*$")
HTML = re.compile(r"<(img|a)\s[^>]*?(src|href)\s*=\s*\"([^\"]*)\"", re.IGNORECASE)
HEADING = re.compile(r"^\s{0,3}(#{1,6})\s+(.*?)\s*#*\s*$")
SCHEME = re.compile(r"^[a-zA-Z][a-zA-Z0-9+.-]*:")


def prose_lines(text):
    """(line number, line) outside fenced code blocks, with code spans blanked."""
    fenced = False
    for number, line in enumerate(text.splitlines(), 1):
        if FENCE.match(line):
            fenced = not fenced
            continue
        if not fenced:
            yield number, CODE_SPAN.sub(lambda m: " " * len(m.group(0)), line)


def slug(heading):
    """GitHub's anchor for a heading's text."""
    text = re.sub(r"!?\[([^\]]*)\]\([^)]*\)", r"\1", heading)  # a link's text only
    text = re.sub(r"<[^>]+>", "", text).lower()
    text = re.sub(r"[^\w\- ]", "", text)
    return text.replace(" ", "-")


@functools.lru_cache(maxsize=None)
def anchors(path):
    """The anchors of a Markdown file's headings."""
    seen, found, fenced = {}, set(), False
    with open(path, encoding="utf-8") as f:
        for line in f:
            if FENCE.match(line):
                fenced = not fenced
                continue
            m = None if fenced else HEADING.match(line)
            if m:
                base = slug(m.group(2))
                n = seen.get(base, 0)
                seen[base] = n + 1
                found.add(base if n == 0 else f"{base}-{n}")
    return found


def links(path):
    """(line, target, is_image) for every link in a Markdown file."""
    with open(path, encoding="utf-8") as f:
        text = f.read()
    for number, line in prose_lines(text):
        for m in INLINE.finditer(line):
            yield number, m.group(3), m.group(1) == "!"
            # An image inside a link's text: [![alt](img)](target)
            for inner in INLINE.finditer(m.group(2)):
                yield number, inner.group(3), inner.group(1) == "!"
        m = REFERENCE.match(line)
        if m:
            yield number, m.group(1), False
        for m in HTML.finditer(line):
            yield number, m.group(3), m.group(1).lower() == "img"


def check(root, installed):
    """Broken-link messages for README.md and docs/**/*.md under root."""
    root = os.path.abspath(root)
    files = [os.path.join(root, "README.md")]
    for folder, _, names in os.walk(os.path.join(root, "docs")):
        files += [os.path.join(folder, n) for n in sorted(names) if n.endswith(".md")]
    problems, skipped, checked = [], 0, 0
    for md in files:
        if not os.path.isfile(md):
            problems.append(f"{md}: missing")
            continue
        shown = os.path.relpath(md, root)
        for line, target, image in links(md):
            if not target or SCHEME.match(target):
                continue
            where, _, anchor = target.partition("#")
            resolved = os.path.normpath(os.path.join(os.path.dirname(md), where)) if where else md
            rel = os.path.relpath(resolved, root).replace(os.sep, "/")
            checked += 1
            if rel.startswith("../"):
                problems.append(f"{shown}:{line}: {target}: outside the documentation root")
                continue
            if rel.startswith(REPO_ONLY):
                if image:
                    problems.append(f"{shown}:{line}: {target}: an image must live under docs/ "
                                    f"(it is installed; {rel.split('/')[0]} is not)")
                    continue
                if installed:
                    skipped += 1
                    continue
            if not os.path.exists(resolved):
                problems.append(f"{shown}:{line}: {target}: no such file ({rel})")
            elif anchor and resolved.endswith(".md") and anchor not in anchors(resolved):
                problems.append(f"{shown}:{line}: {target}: no heading '#{anchor}' in {rel}")
    return problems, checked, skipped, len(files)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("root", help="the source tree, or the installed share/doc/quatskull")
    parser.add_argument("--installed", action="store_true",
                        help="skip links into source-only folders (" + " ".join(REPO_ONLY) + ")")
    args = parser.parse_args()
    problems, checked, skipped, files = check(args.root, args.installed)
    for p in problems:
        print(p, file=sys.stderr)
    note = f", {skipped} into source-only folders skipped" if args.installed else ""
    print(f"check-links: {files} files, {checked} relative links{note}, {len(problems)} broken")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
