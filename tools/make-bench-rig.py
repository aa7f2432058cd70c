"""Blender script: the skinning benchmark's rig (issue 22, docs/performance.md), the demonstration rig of
tools/make-test-rigs.py (same tube, chain, automatic weights and LINEAR clip) made finer: 250 rings of 80
vertices, 20,000 vertices.

  blender -b --factory-startup --python tools/make-bench-rig.py -- OUT.glb

Uses make-test-rigs.py's functions as they are (its file is read and run without its main()).
"""
import os
import sys

here = os.path.dirname(os.path.abspath(__file__))
with open(os.path.join(here, "make-test-rigs.py")) as f:
    source = f.read()
rigs = {"__name__": "make_test_rigs", "__file__": os.path.join(here, "make-test-rigs.py")}
exec(compile(source.rsplit("\nmain()", 1)[0], "make-test-rigs.py", "exec"), rigs)

out = sys.argv[sys.argv.index("--") + 1]
rigs["twist"](out, "LINEAR", 250, 80)
