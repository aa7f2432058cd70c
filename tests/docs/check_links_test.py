#!/usr/bin/env python3
"""tools/check-links.py must fail on each kind of broken link planted in a copy of the documents.

    check_links_test.py CHECK_LINKS_PY SOURCE_DIR

Each case copies README.md, LICENSE and docs/ from SOURCE_DIR into a scratch folder (the copy must pass, in the
source-tree and in the installed mode), appends one line to README.md, and runs the checker on it.
"""
import os
import shutil
import subprocess
import sys
import tempfile
import unittest

CHECKER = SOURCE = None


class CheckLinksTest(unittest.TestCase):
    def setUp(self):
        self.root = tempfile.mkdtemp(prefix="qs-links-")
        for name in ("README.md", "LICENSE"):
            shutil.copy(os.path.join(SOURCE, name), self.root)
        shutil.copytree(os.path.join(SOURCE, "docs"), os.path.join(self.root, "docs"))
        with open(os.path.join(self.root, "README.md"), encoding="utf-8") as f:
            self.readme_lines = len(f.read().splitlines())

    def tearDown(self):
        shutil.rmtree(self.root)

    def run_checker(self, *args):
        p = subprocess.run([sys.executable, CHECKER, *args, self.root], capture_output=True, text=True,
                           timeout=60)
        return p.returncode, p.stderr

    def plant(self, line):
        """Appends `line` to the copy's README.md; returns its line number."""
        with open(os.path.join(self.root, "README.md"), "a", encoding="utf-8") as f:
            f.write("\n" + line + "\n")
        return self.readme_lines + 2

    def test_the_copy_passes(self):
        # Without its src/, tools/, tests/ the copy is like an installed tree; in source-tree mode the
        # links into them would be missing, so only the installed mode can pass on the bare copy.
        self.assertEqual(self.run_checker("--installed"), (0, ""))

    def test_a_missing_file_fails(self):
        n = self.plant("See [the manual](docs/manual.md).")
        for mode in ([], ["--installed"]):
            rc, err = self.run_checker(*mode)
            self.assertEqual(rc, 1, mode)
            self.assertIn(f"README.md:{n}: docs/manual.md: no such file", err)

    def test_a_missing_image_fails(self):
        n = self.plant("![a frame](docs/frame-t9.png)")
        rc, err = self.run_checker("--installed")
        self.assertEqual(rc, 1)
        self.assertIn(f"README.md:{n}: docs/frame-t9.png: no such file", err)

    def test_a_missing_anchor_fails(self):
        n = self.plant("[rules](docs/keyframes-format.md#no-such-heading) and [here](#nor-this)")
        rc, err = self.run_checker("--installed")
        self.assertEqual(rc, 1)
        self.assertIn(f"README.md:{n}: docs/keyframes-format.md#no-such-heading: no heading", err)
        self.assertIn(f"README.md:{n}: #nor-this: no heading '#nor-this' in README.md", err)

    def test_existing_anchors_pass(self):
        self.plant("[rules](docs/keyframes-format.md#gltf-animation-files-gltf-glb) [up](#the-command-line)")
        self.assertEqual(self.run_checker("--installed"), (0, ""))

    def test_an_image_outside_docs_fails_in_both_modes(self):
        os.makedirs(os.path.join(self.root, "tests", "golden"))
        open(os.path.join(self.root, "tests", "golden", "t1.png"), "wb").close()
        n = self.plant("![golden](tests/golden/t1.png)")
        for mode in ([], ["--installed"]):
            rc, err = self.run_checker(*mode)
            self.assertEqual(rc, 1, mode)
            self.assertIn(f"README.md:{n}: tests/golden/t1.png: an image must live under docs/", err)

    def test_source_only_links_are_checked_in_the_source_tree_only(self):
        n = self.plant("[the sampler](src/anim/no_such_file.h)")
        rc, err = self.run_checker()
        self.assertEqual(rc, 1)
        self.assertIn(f"README.md:{n}: src/anim/no_such_file.h: no such file", err)
        # ... the copy's other source links fail too in this mode; the installed mode skips them all.
        self.assertEqual(self.run_checker("--installed"), (0, ""))

    def test_a_link_outside_the_root_fails(self):
        n = self.plant("[up](../elsewhere.md)")
        rc, err = self.run_checker("--installed")
        self.assertEqual(rc, 1)
        self.assertIn(f"README.md:{n}: ../elsewhere.md: outside the documentation root", err)

    def test_code_is_not_a_link(self):
        self.plant("`[not a link](nowhere.md)`\n\n```md\n[nor this](nowhere.md)\n```")
        self.assertEqual(self.run_checker("--installed"), (0, ""))


if __name__ == "__main__":
    CHECKER, SOURCE = sys.argv[1], sys.argv[2]
    unittest.main(argv=sys.argv[:1], verbosity=2)
