#!/usr/bin/env python3
"""Window tests: run the real quatskull window and assert on its --report JSON (what the run did, as
data: src/app/core/window_report.h), not on its log wording. CTest starts the tests that need a
display under a private Xvfb (xvfb-run -a) with lavapipe pinned.

Usage: window_test.py QUATSKULL COMPARE WORKDIR COVERAGE [unittest arguments, e.g. HotReloadTest]
COMPARE is qs_window_compare (the golden suite's tolerance), COVERAGE qs_overlay_coverage. The window's stderr goes to a log file in
WORKDIR that a failing test prints.
"""
import ctypes
import json
import os
import re
import shutil
import signal
import subprocess
import sys
import time
import unittest

QS = COMPARE = WORKDIR = COVERAGE = None


class Window:
    """One quatskull window process with a --report file and a log."""

    def __init__(self, test, name):
        self.test = test
        self.dir = os.path.join(WORKDIR, name)  # also the working directory (F12 writes there)
        shutil.rmtree(self.dir, ignore_errors=True)
        os.makedirs(self.dir)
        self.report_path = os.path.join(self.dir, "report.json")
        self.log_path = os.path.join(self.dir, "window.log")
        self.proc = None

    def command(self, args):
        return [QS, *args, "--report", self.report_path]

    def log(self):
        with open(self.log_path, errors="replace") as f:
            return f.read()

    def fail(self, why):
        if self.proc and self.proc.poll() is None:
            self.proc.kill()
            self.proc.wait()
        self.test.fail(f"{why}\n--- window log:\n{self.log()}")

    def run(self, *args, timeout=170):
        """Runs to completion; returns (exit code, final report)."""
        with open(self.log_path, "w") as log:
            p = subprocess.run(self.command(args), stderr=log, stdout=subprocess.DEVNULL, cwd=self.dir,
                               timeout=timeout)
        return p.returncode, self.report()

    def start(self, *args):
        with open(self.log_path, "w") as log:
            self.proc = subprocess.Popen(self.command(args), stderr=log, stdout=subprocess.DEVNULL,
                                         cwd=self.dir)

    def report(self):
        """The report as written last (written atomically: never half a file), or None."""
        try:
            with open(self.report_path) as f:
                return json.load(f)
        except FileNotFoundError:
            return None

    def wait_for(self, what, predicate, timeout):
        """Polls the report until predicate(report) holds; returns that report and the seconds it took."""
        start = time.monotonic()
        while True:
            r = self.report()
            if r is not None and predicate(r):
                return r, time.monotonic() - start
            if self.proc.poll() is not None:
                self.fail(f"quatskull exited ({self.proc.returncode}) while waiting for: {what}")
            if time.monotonic() - start > timeout:
                self.fail(f"timed out after {timeout} s waiting for: {what}")
            time.sleep(0.02)

    def stop(self, timeout=20):
        """SIGTERM; returns (exit code, final report)."""
        self.proc.send_signal(signal.SIGTERM)
        try:
            rc = self.proc.wait(timeout=timeout)
        except subprocess.TimeoutExpired:
            self.fail(f"still running {timeout} s after SIGTERM")
        return rc, self.report()

    def assert_complete(self, rc, r):
        if rc != 0:
            self.fail(f"quatskull exited {rc}")
        self.test.assertTrue(r["complete"], r)
        self.test.assertEqual(r["exit_code"], 0)
        self.test.assertFalse(r["minimised"])


def sizes(report):
    return [(s["width"], s["height"]) for s in report["swapchain_recreations"]]


class ResizeMinimiseMsaaScreenshotTest(unittest.TestCase):
    """Resizes 5 times, minimises for 400 ms, toggles 4x MSAA on and off and presses F12 through the
    --script-window hook, all with --validate; the screenshots equal the headless render."""

    def test_run(self):
        script = ("5:800x600,10:500x400,15:iconify=400,20:1000x700,25:key=F2,30:320x200,35:key=F2,"
                  "40:640x480,50:key=F12")
        w = Window(self, "resize")
        shot = os.path.join(w.dir, "window.png")
        rc, r = w.run("--size", "640x480", "--time", "2.5", "--paused", "--frames", "60", "--validate",
                      "--script-window", script, "--screenshot", shot)
        w.assert_complete(rc, r)
        self.assertEqual(r["validation_messages"], 0)
        self.assertEqual(r["frames_presented"], 60)
        self.assertGreaterEqual(len(r["swapchain_recreations"]), 5, sizes(r))
        self.assertIn((640, 480), sizes(r))
        self.assertEqual(r["final_size"], {"width": 640, "height": 480})
        # One minimised episode of 400 ms: a handful of blocking waits, not a busy loop (thousands).
        self.assertEqual(len(r["minimised_episodes"]), 1, r["minimised_episodes"])
        self.assertTrue(1 <= r["minimised_episodes"][0] <= 20, r["minimised_episodes"])
        self.assertEqual(r["minimised_waits"], r["minimised_episodes"][0])
        # F2 twice: 4x (lavapipe has it), then back to 1x.
        self.assertEqual(r["msaa_changes"], [{"requested": 4, "samples": 4}, {"requested": 1, "samples": 1}])
        self.assertEqual(r["reloads"], [])
        self.assertEqual(r["rejections"], [])

        shots = {s["path"]: s for s in r["screenshots"]}
        self.assertEqual(len(shots), 2, r["screenshots"])
        self.assertEqual(shots[shot], {"path": shot, "size": {"width": 640, "height": 480}, "overlay": False})
        f12 = [p for p in shots if p != shot][0]
        self.assertRegex(f12, r"^quatskull-\d{8}-\d{6}-\d+\.png$")  # written into the working directory
        self.assertEqual(shots[f12]["size"], {"width": 640, "height": 480})
        self.assertFalse(shots[f12]["overlay"])

        headless = os.path.join(w.dir, "headless.png")
        p = subprocess.run([QS, "render", "--time", "2.5", "--size", "640x480", "--out", headless],
                           capture_output=True, text=True, timeout=120)
        self.assertEqual(p.returncode, 0, p.stderr)
        for png in (shot, os.path.join(w.dir, f12)):
            c = subprocess.run([COMPARE, headless, png], capture_output=True, text=True)
            self.assertEqual(c.returncode, 0, f"{png} differs from the headless render: {c.stdout}{c.stderr}")


KEY = ('    {{"time": {t}, "translation": [{x}, 0, 0], "scale": 0.25, '
       '"rotation": {{"axis": [0, 1, 0], "degrees": {d}}}}}')
# Line 6, column 14 is the string where a number must be.
INVALID = """{
  "version": 1,
  "loop": true,
  "keyframes": [
    {"time": 0, "translation": [0, 0, 0], "scale": 1, "rotation": {"axis": [0, 1, 0], "degrees": 0}},
    {"time": "later", "translation": [1, 0, 0], "scale": 1, "rotation": {"axis": [0, 1, 0], "degrees": 0}}
  ]
}
"""


def clip(n):
    """N keys, one second apart."""
    keys = ",\n".join(KEY.format(t=i, x=i * 2 - 4, d=i * 30) for i in range(n))
    return '{\n  "version": 1,\n  "loop": true,\n  "keyframes": [\n' + keys + "\n  ]\n}\n"


def put(path, text):
    """Writes the way editors and io::save_keyframes do: a temporary file, then rename."""
    with open(path + ".tmp", "w") as f:
        f.write(text)
    os.replace(path + ".tmp", path)


class HotReloadTest(unittest.TestCase):
    """Rewrites the watched keyframes file valid -> invalid -> valid while the window runs."""

    def test_reload_reject_reload(self):
        w = Window(self, "hot_reload")
        keys = os.path.join(w.dir, "keys.json")
        put(keys, clip(2))
        w.start("--size", "320x240", "--no-vsync", "--keyframes", keys)
        w.wait_for("the first frame", lambda r: r["frames_presented"] >= 1, 60)
        time.sleep(0.5)  # a few frames
        put(keys, clip(3))
        _, t1 = w.wait_for("the 3-key reload", lambda r: len(r["reloads"]) >= 1, 30)
        put(keys, INVALID)
        _, t2 = w.wait_for("the rejection", lambda r: len(r["rejections"]) >= 1, 30)
        time.sleep(0.5)  # the old animation must keep playing meanwhile
        put(keys, clip(4))
        _, t3 = w.wait_for("the 4-key reload", lambda r: len(r["reloads"]) >= 2, 30)
        time.sleep(0.2)
        rc, r = w.stop()
        w.assert_complete(rc, r)

        reloads, rejections = r["reloads"], r["rejections"]
        self.assertEqual([x["keys"] for x in reloads], [3, 4], reloads)
        self.assertEqual(len(rejections), 1, rejections)
        rejected = rejections[0]
        self.assertEqual(rejected["keys"], 3, "the invalid version replaced the animation")
        self.assertEqual(len(rejected["errors"]), 1, rejected["errors"])
        e = rejected["errors"][0]
        self.assertEqual((e["file"], e["line"], e["column"]), (keys, 6, 14))
        self.assertEqual(e["path"], "keyframes[1].time")
        self.assertNotEqual(e["message"], "")
        self.assertLess(reloads[0]["frame"], rejected["frame"])
        self.assertGreater(reloads[1]["frame"], rejected["frame"],
                           "no frames were presented after the rejection")
        self.assertNotEqual(reloads[1]["animation_time"], rejected["animation_time"],
                            "the animation did not advance after the rejection")
        self.assertEqual(r["validation_messages"], None)  # no --validate
        print(f"reload seen after {t1:.2f} s, rejection after {t2:.2f} s, reload after {t3:.2f} s")


class GltfHotReloadTest(unittest.TestCase):
    """The window plays a .glb's animation and reloads it when the file is replaced (issue 12)."""

    def export(self, w, n, glb):
        src = os.path.join(w.dir, f"clip{n}.json")
        put(src, clip(n))
        tmp = glb + ".new.glb"  # exported next to it, then renamed over it as an editor would
        p = subprocess.run([QS, "export", "--keyframes", src, "--out", tmp], capture_output=True, text=True,
                           timeout=60)
        self.assertEqual(p.returncode, 0, p.stderr)
        os.replace(tmp, glb)

    def test_reload_reject_reload_glb(self):
        w = Window(self, "gltf_hot_reload")
        glb = os.path.join(w.dir, "anim.glb")
        self.export(w, 2, glb)
        w.start("--size", "320x240", "--no-vsync", "--keyframes", glb, "--animation", "0", "--node", "skull")
        w.wait_for("the first frame", lambda r: r["frames_presented"] >= 1, 60)
        self.export(w, 3, glb)
        w.wait_for("the 3-key reload", lambda r: len(r["reloads"]) >= 1, 30)
        with open(glb + ".tmp", "wb") as f:  # a cut-off GLB
            f.write(b"glTF\x02\x00\x00\x00\xff\x00\x00\x00")
        os.replace(glb + ".tmp", glb)
        w.wait_for("the rejection", lambda r: len(r["rejections"]) >= 1, 30)
        self.export(w, 4, glb)
        w.wait_for("the 4-key reload", lambda r: len(r["reloads"]) >= 2, 30)
        rc, r = w.stop()
        w.assert_complete(rc, r)
        self.assertEqual([x["keys"] for x in r["reloads"]], [3, 4], r["reloads"])
        e = r["rejections"][0]["errors"][0]
        self.assertEqual(e["file"], glb)
        self.assertIn("GLB header says", e["message"])


class QuitWhileMinimisedTest(unittest.TestCase):
    """SIGTERM must end the window while it is blocked waiting for events with nothing to draw."""

    def test_sigterm_while_minimised(self):
        w = Window(self, "minimised_quit")
        # Minimised (the script hook) for far longer than the test runs.
        w.start("--size", "160x120", "--no-vsync", "--script-window", "2:iconify=600000")
        w.wait_for("minimised", lambda r: r["minimised"], 60)  # a loaded CI box starts lavapipe slowly
        time.sleep(0.3)  # well inside a blocking event wait
        rc, r = w.stop(timeout=20)
        w.assert_complete(rc, r)
        self.assertGreaterEqual(r["frames_presented"], 2)
        self.assertEqual(len(r["minimised_episodes"]), 1, r["minimised_episodes"])
        # Blocking waits of at most 0.25 s each over well under 20 s: a busy loop would make thousands.
        self.assertTrue(1 <= r["minimised_waits"] <= 100, r["minimised_waits"])


class ScreenshotFolderTest(unittest.TestCase):
    """A --screenshot into a folder that does not exist fails before the window opens (it used to run
    every frame and fail at exit): exit 1 with the sentence, and no report, since no frame ran."""

    def test_missing_folder_fails_before_the_first_frame(self):
        w = Window(self, "screenshot_folder")
        missing = os.path.join(w.dir, "missing")
        rc, r = w.run("--size", "160x120", "--frames", "30", "--screenshot", os.path.join(missing, "x.png"))
        self.assertEqual(rc, 1, w.log())
        self.assertIn(f"--screenshot {missing}/x.png: the folder {missing} does not exist", w.log())
        self.assertIsNone(r, "the window opened and reported")
        self.assertEqual(sorted(os.listdir(w.dir)), ["window.log"])


class StaticCacheTest(unittest.TestCase):
    """How the window draws, from the report's scene_frames and frame_time: with a still camera the
    static layer is drawn once and copied into every later frame, --no-static-cache draws every object
    every frame, both give the headless render's exact bytes; a moving camera (the move hook) draws
    every object, with trilinear filtering in interactive mode (on by default, off with
    --no-interactive), and the cache comes back once the camera stops. Frame times are counted per
    frame interval (still / moving), not judged: timings are the benchmark's business."""

    def still(self, name, *extra):
        w = Window(self, name)
        shot = os.path.join(w.dir, "window.png")
        rc, r = w.run("--size", "320x240", "--time", "1", "--paused", "--frames", "30", "--validate",
                      "--screenshot", shot, *extra)
        w.assert_complete(rc, r)
        self.assertEqual(r["validation_messages"], 0)
        self.assertEqual(r["frame_time"]["frames"], 29)  # every interval after the first frame
        self.assertEqual(r["frame_time_still_camera"]["frames"], 29)
        self.assertEqual(r["frame_time_moving_camera"]["frames"], 0)
        self.assertGreater(r["frame_time"]["median_ms"], 0)
        return w, shot, r

    def test_still_camera_cached_and_uncached_give_the_headless_bytes(self):
        _, cached_shot, cached = self.still("cache_on")
        self.assertTrue(cached["static_cache"])
        self.assertEqual(cached["scene_frames"], {"cached": 29, "static_redrawn": 1, "direct": 0, "trilinear": 0})
        w, direct_shot, direct = self.still("cache_off", "--no-static-cache")
        self.assertFalse(direct["static_cache"])
        self.assertEqual(direct["scene_frames"], {"cached": 0, "static_redrawn": 0, "direct": 30, "trilinear": 0})
        headless = os.path.join(w.dir, "headless.png")
        p = subprocess.run([QS, "render", "--time", "1", "--size", "320x240", "--out", headless],
                           capture_output=True, text=True, timeout=120)
        self.assertEqual(p.returncode, 0, p.stderr)
        for png in (cached_shot, direct_shot):
            c = subprocess.run([COMPARE, headless, png], capture_output=True, text=True)
            self.assertEqual(c.returncode, 0, c.stdout + c.stderr)
            self.assertIn("exact yes", c.stdout, f"{png}: {c.stdout}")

    def moving(self, name, *extra):
        w = Window(self, name)
        rc, r = w.run("--size", "320x240", "--time", "1", "--paused", "--frames", "40", "--validate",
                      "--script-window", "10:move=10", *extra)
        w.assert_complete(rc, r)
        self.assertEqual(r["validation_messages"], 0)
        self.assertEqual(r["frame_time_moving_camera"]["frames"], 10)
        self.assertEqual(r["frame_time_still_camera"]["frames"], 29)
        self.assertGreater(r["frame_time_moving_camera"]["median_ms"], 0)
        return r

    def test_moving_camera_draws_uncached_and_trilinear_in_interactive_mode(self):
        # Frame 0 draws the cache, 1-9 copy it; 10-19 move (one pass, trilinear); 20 is still but exact
        # filtering again (a new key: one pass), 21 redraws the cache, 22-39 copy it.
        r = self.moving("moving_interactive")
        self.assertTrue(r["interactive"])
        self.assertEqual(r["scene_frames"], {"cached": 27, "static_redrawn": 2, "direct": 11, "trilinear": 10})
        # Without interactive mode the frame after the camera stops already redraws the cache.
        r = self.moving("moving_exact", "--no-interactive")
        self.assertFalse(r["interactive"])
        self.assertEqual(r["scene_frames"], {"cached": 28, "static_redrawn": 2, "direct": 10, "trilinear": 0})


class NoDisplayTest(unittest.TestCase):
    """Without a display the window exits 4 with a clear message (and writes no report); the headless
    path needs no display at all."""

    def run_without(self, env_changes, *args):
        env = {k: v for k, v in os.environ.items() if k not in ("DISPLAY", "WAYLAND_DISPLAY")}
        env.update(env_changes)
        return subprocess.run([QS, *args], capture_output=True, text=True, env=env, timeout=60)

    def test_exit_4(self):
        d = os.path.join(WORKDIR, "no_display")
        shutil.rmtree(d, ignore_errors=True)
        os.makedirs(d)
        report = os.path.join(d, "report.json")
        p = self.run_without({}, "--frames", "1", "--report", report)
        self.assertEqual(p.returncode, 4, p.stderr)
        self.assertIn("no display", p.stderr)
        self.assertFalse(os.path.exists(report))
        p = self.run_without({"DISPLAY": ":4321"}, "--frames", "1")
        self.assertEqual(p.returncode, 4, p.stderr)
        self.assertIn("cannot open the display", p.stderr)
        png = os.path.join(d, "h.png")
        p = self.run_without({}, "render", "--time", "1", "--size", "64x48", "--out", png)
        self.assertEqual(p.returncode, 0, p.stderr)
        self.assertGreater(os.path.getsize(png), 0)


class OverlayLayoutTest(unittest.TestCase):
    """The compact overlay: every panel inside the window after resizes, none overlapping another, and at
    most 20 % of the 800x600 scene hidden (pixels that differ with the overlay, motion path included)."""

    def check_inside(self, w, r, width, height, names=("keyframes", "stats", "timeline")):
        o = r["overlay"]
        self.assertEqual((o["viewport"]["width"], o["viewport"]["height"]), (width, height), r)
        panels = o["panels"]
        self.assertEqual(sorted(p["name"] for p in panels), sorted(names), panels)
        for p in panels:
            self.assertGreaterEqual(p["x"], 0, p)
            self.assertGreaterEqual(p["y"], 0, p)
            self.assertLessEqual(p["x"] + p["width"], width, p)
            self.assertLessEqual(p["y"] + p["height"], height, p)
            self.assertGreater(p["width"] * p["height"], 0, p)
        for i, a in enumerate(panels):
            for b in panels[i + 1:]:
                apart = (a["x"] + a["width"] <= b["x"] or b["x"] + b["width"] <= a["x"] or
                         a["y"] + a["height"] <= b["y"] or b["y"] + b["height"] <= a["y"])
                self.assertTrue(apart, (a, b))

    def test_panels_inside_the_window_after_resizes(self):
        for width, height in ((640, 400), (1600, 900)):
            w = Window(self, f"layout_{width}x{height}")
            rc, r = w.run("--size", "800x600", "--time", "2", "--paused", "--quit-after", "30",
                          "--script-window", f"5:{width}x{height}")
            w.assert_complete(rc, r)
            self.assertEqual((r["final_size"]["width"], r["final_size"]["height"]), (width, height))
            self.check_inside(w, r, width, height)

    def test_coverage_at_800x600_is_at_most_20_percent(self):
        w = Window(self, "coverage")
        scene, shown = os.path.join(w.dir, "scene.png"), os.path.join(w.dir, "shown.png")
        rc, r = w.run("--size", "800x600", "--time", "2", "--paused", "--quit-after", "10", "--screenshot", scene,
                      "--screenshot-with-overlay", shown)
        w.assert_complete(rc, r)
        self.check_inside(w, r, 800, 600)
        p = subprocess.run([COVERAGE, scene, shown, "20"], capture_output=True, text=True)
        print(p.stdout, end="")
        self.assertEqual(p.returncode, 0, p.stdout + p.stderr)


ALL_METHODS = "slerp,nlerp,lerp,euler,matrix,squad"


class CompareModeTest(unittest.TestCase):
    """The interpolation lab's compare mode: key C (through the script hook) or --compare turns it on,
    the scene shows one cell per method, and the --screenshot has exactly the bytes of `quatskull render
    --compare` with the same methods, time and size (labels included), all with --validate; C again
    turns it off; R puts a moved camera back. With the lab panel the overlay stays inside the window
    and apart from the other panels."""

    def headless(self, w, name, *args):
        out = os.path.join(w.dir, name)
        p = subprocess.run([QS, "render", *args, "--out", out], capture_output=True, text=True, timeout=120)
        self.assertEqual(p.returncode, 0, p.stderr)
        return out

    def assert_same_bytes(self, expected, actual, crop=None):
        c = subprocess.run([COMPARE, expected, actual, *([",".join(map(str, crop))] if crop else [])],
                           capture_output=True, text=True)
        self.assertEqual(c.returncode, 0, c.stdout + c.stderr)
        self.assertIn("exact yes", c.stdout, f"{actual}: {c.stdout}")

    def test_key_c_shows_six_cells_equal_to_render_compare(self):
        # With the panels shown the grid leaves the lab a column at the right (640 - 280 pixels wide):
        # that area of the screenshot has exactly the bytes of `render --compare` at the area's size.
        w = Window(self, "compare_key")
        shot = os.path.join(w.dir, "window.png")
        rc, r = w.run("--size", "640x480", "--time", "5", "--paused", "--frames", "12", "--validate",
                      "--script-window", "3:key=C", "--screenshot", shot)
        w.assert_complete(rc, r)
        self.assertEqual(r["validation_messages"], 0)
        self.assertEqual(r["compare"], {"methods": ALL_METHODS.split(","), "cells": 6})
        # Frames 0-2 are the single view (the static layer drawn for it); C changes the cache's key.
        self.assertEqual(r["scene_frames"]["static_redrawn"], 2, r["scene_frames"])
        grid = r["layout"]["grid"]
        self.assertEqual(grid, [0, 0, 360, 480])
        self.assertEqual(len(r["layout"]["cells"]), 6)
        expected = self.headless(w, "headless.png", "--compare", ALL_METHODS, "--time", "5", "--size", "360x480")
        self.assertEqual(r["screenshots"][0]["size"], {"width": 640, "height": 480})
        self.assert_same_bytes(expected, shot, grid)
        # With the overlay hidden (--no-overlay, or Tab) the grid takes the whole window again.
        w = Window(self, "compare_key_no_overlay")
        shot = os.path.join(w.dir, "window.png")
        rc, r = w.run("--size", "640x480", "--time", "5", "--paused", "--frames", "6", "--no-overlay",
                      "--script-window", "2:key=C", "--screenshot", shot)
        w.assert_complete(rc, r)
        self.assertEqual(r["layout"]["grid"], [0, 0, 640, 480])
        self.assertEqual(r["layout"]["panels"], {})
        expected = self.headless(w, "headless.png", "--compare", ALL_METHODS, "--time", "5", "--size", "640x480")
        self.assert_same_bytes(expected, shot)

    def test_no_panel_but_the_strip_covers_a_cell(self):
        """Issue 21: at 640x480, 800x600 and 1280x720 with 2, 3, 4 and 6 methods, no overlay panel but the
        timeline strip along the bottom covers more than 2 % of any compare cell (the report's layout)."""
        for width, height in ((640, 480), (800, 600), (1280, 720)):
            for methods in ("slerp,nlerp", "slerp,nlerp,euler", "slerp,nlerp,lerp,euler", ALL_METHODS):
                w = Window(self, f"cover_{width}x{height}_{methods.count(',') + 1}")
                rc, r = w.run("--size", f"{width}x{height}", "--time", "1", "--paused", "--quit-after", "4",
                              "--compare", methods)
                w.assert_complete(rc, r)
                cells, panels = r["layout"]["cells"], r["layout"]["panels"]
                self.assertEqual(len(cells), methods.count(",") + 1, r["layout"])
                self.assertEqual(sorted(panels), ["keyframes", "lab", "stats", "timeline"], r["layout"])
                for name, (px, py, pw, ph) in panels.items():
                    if name == "timeline":
                        continue
                    for cx, cy, cw, ch in cells:
                        ix = max(0, min(px + pw, cx + cw) - max(px, cx))
                        iy = max(0, min(py + ph, cy + ch) - max(py, cy))
                        self.assertLessEqual(ix * iy, 0.02 * cw * ch,
                                             f"{width}x{height} {methods}: {name} {panels[name]} over cell "
                                             f"{[cx, cy, cw, ch]}")
                OverlayLayoutTest.check_inside(self, w, r, width, height, ("keyframes", "lab", "stats", "timeline"))

    def test_compare_option_chooses_the_cells_and_c_turns_it_off(self):
        w = Window(self, "compare_option")
        shot = os.path.join(w.dir, "window.png")
        rc, r = w.run("--size", "480x360", "--time", "7", "--paused", "--frames", "8", "--validate",
                      "--compare", "euler,slerp,matrix", "--screenshot", shot)
        w.assert_complete(rc, r)
        self.assertEqual(r["validation_messages"], 0)
        self.assertEqual(r["compare"], {"methods": ["euler", "slerp", "matrix"], "cells": 3})
        expected = self.headless(w, "headless.png", "--compare", "euler,slerp,matrix", "--time", "7", "--size",
                                 "480x360")
        self.assert_same_bytes(expected, shot)
        w = Window(self, "compare_off")
        shot = os.path.join(w.dir, "window.png")
        rc, r = w.run("--size", "480x360", "--time", "7", "--paused", "--frames", "8", "--validate",
                      "--compare", "slerp", "--script-window", "3:key=C", "--screenshot", shot)
        w.assert_complete(rc, r)
        self.assertEqual(r["compare"], {"methods": [], "cells": 0})
        self.assert_same_bytes(self.headless(w, "plain.png", "--time", "7", "--size", "480x360"), shot)

    def test_clip_hook_plays_a_bundled_clip(self):
        """F:clip=NAME (the lab's clip menu) plays a bundled demonstration clip from its start, and Save would
        write the user's copy of it, never the installed file; a name that is no bundled clip is refused."""
        w = Window(self, "clip_pitch")
        shot = os.path.join(w.dir, "window.png")
        env_home = os.path.join(w.dir, "xdg")
        os.environ["XDG_DATA_HOME"] = env_home
        try:
            rc, r = w.run("--size", "320x240", "--time", "3", "--paused", "--frames", "8", "--script-window",
                          "2:clip=pitch", "--screenshot", shot)
        finally:
            del os.environ["XDG_DATA_HOME"]
        w.assert_complete(rc, r)
        clip = r["clip"]
        self.assertEqual(os.path.basename(clip["path"]), "pitch.json", clip)
        self.assertEqual(os.path.realpath(os.path.dirname(clip["path"])),
                         os.path.realpath(os.path.join(os.path.dirname(QS), "..", "share", "quatskull", "assets",
                                                       "animations")), clip)
        self.assertEqual(clip["save_path"], os.path.join(env_home, "quatskull", "pitch.json"), clip)
        self.assertEqual((clip["keys"], clip["start"], clip["end"]), (7, 0, 12), clip)
        self.assertEqual(r["animation_time"], 0, r)  # the new clip starts at its start (paused)
        self.assert_same_bytes(self.headless(w, "pitch_t0.png", "--keyframes", "pitch", "--time", "0", "--size",
                                             "320x240"), shot)
        p = subprocess.run([QS, "--script-window", "2:clip=nosuch", "--quit-after", "1"], capture_output=True,
                           text=True, timeout=60)
        self.assertEqual(p.returncode, 1, p.stderr)  # as every malformed --script-window
        self.assertIn("unknown clip 'nosuch'", p.stderr)
        self.assertIn("skull, turns, pitch, twist", p.stderr)

    def test_r_resets_the_moved_camera(self):
        w = Window(self, "camera_reset")
        shot = os.path.join(w.dir, "window.png")
        rc, r = w.run("--size", "320x240", "--time", "1", "--paused", "--frames", "25", "--validate",
                      "--script-window", "2:move=8,15:key=R", "--screenshot", shot)
        w.assert_complete(rc, r)
        self.assertEqual(r["validation_messages"], 0)
        # 8 frames walking forward, and the frame R puts it back (a camera change too).
        self.assertEqual(r["frame_time_moving_camera"]["frames"], 9)
        self.assert_same_bytes(self.headless(w, "start_view.png", "--time", "1", "--size", "320x240"), shot)

    def test_lab_panel_inside_and_apart(self):
        for width, height in ((800, 600), (1600, 900)):
            w = Window(self, f"lab_layout_{width}x{height}")
            rc, r = w.run("--size", f"{width}x{height}", "--time", "2", "--paused", "--quit-after", "8",
                          "--compare", ALL_METHODS)
            w.assert_complete(rc, r)
            OverlayLayoutTest.check_inside(self, w, r, width, height,
                                           ("keyframes", "lab", "stats", "timeline"))


def fake_key_press(keysym):
    """Presses and releases a key through the X server's XTEST extension (libXtst, as xdotool does),
    after moving the pointer onto the window at (0, 0): a bare Xvfb gives the focus to the window under
    the pointer."""
    x11 = ctypes.CDLL("libX11.so.6")
    xtst = ctypes.CDLL("libXtst.so.6")
    x11.XOpenDisplay.restype = ctypes.c_void_p
    dpy = ctypes.c_void_p(x11.XOpenDisplay(None))
    if not dpy:
        raise RuntimeError("cannot open the X display")
    code = x11.XKeysymToKeycode(dpy, ctypes.c_ulong(keysym))
    xtst.XTestFakeMotionEvent(dpy, 0, 20, 20, 0)
    xtst.XTestFakeKeyEvent(dpy, code, True, 0)
    xtst.XTestFakeKeyEvent(dpy, code, False, 0)
    x11.XFlush(dpy)
    x11.XCloseDisplay(dpy)


def window_titles():
    """The names (WM_NAME) of the X server's top-level windows: a bare Xvfb has no window manager, so
    the quatskull window is a child of the root."""
    x11 = ctypes.CDLL("libX11.so.6")
    x11.XOpenDisplay.restype = ctypes.c_void_p
    x11.XDefaultRootWindow.argtypes = [ctypes.c_void_p]
    x11.XDefaultRootWindow.restype = ctypes.c_ulong
    win_p = ctypes.POINTER(ctypes.c_ulong)
    x11.XQueryTree.argtypes = [ctypes.c_void_p, ctypes.c_ulong, win_p, win_p, ctypes.POINTER(win_p),
                               ctypes.POINTER(ctypes.c_uint)]
    x11.XFetchName.argtypes = [ctypes.c_void_p, ctypes.c_ulong, ctypes.POINTER(ctypes.c_void_p)]
    x11.XFree.argtypes = [ctypes.c_void_p]
    dpy = ctypes.c_void_p(x11.XOpenDisplay(None))
    if not dpy:
        raise RuntimeError("cannot open the X display")
    root, parent, children, count = ctypes.c_ulong(), ctypes.c_ulong(), win_p(), ctypes.c_uint()
    names = []
    if x11.XQueryTree(dpy, x11.XDefaultRootWindow(dpy), ctypes.byref(root), ctypes.byref(parent),
                      ctypes.byref(children), ctypes.byref(count)):
        for i in range(count.value):
            name = ctypes.c_void_p()
            if x11.XFetchName(dpy, children[i], ctypes.byref(name)) and name.value:
                names.append(ctypes.string_at(name.value).decode(errors="replace"))
                x11.XFree(name)
        if children:
            x11.XFree(children)
    x11.XCloseDisplay(dpy)
    return names


class IdleTest(unittest.TestCase):
    """A paused window with a still camera and no input stops drawing (idle.frames_skipped), still
    reloads a changed keyframes file, and wakes for input; --no-idle draws every iteration."""

    def test_paused_run_skips_frames(self):
        w = Window(self, "idle")
        rc, r = w.run("--size", "160x120", "--paused", "--no-vsync", "--quit-after-seconds", "2")
        w.assert_complete(rc, r)
        self.assertGreater(r["idle"]["frames_skipped"], 0, r["idle"])
        self.assertGreater(r["idle"]["wall_seconds"], 0)
        self.assertGreater(r["idle"]["cpu_seconds"], 0)
        w = Window(self, "no_idle")
        rc, r = w.run("--size", "160x120", "--paused", "--no-vsync", "--quit-after-seconds", "1", "--no-idle")
        w.assert_complete(rc, r)
        self.assertEqual(r["idle"]["frames_skipped"], 0)

    def test_title_says_idle_instead_of_the_last_rate(self):
        w = Window(self, "idle_title")
        w.start("--size", "160x120", "--paused", "--no-vsync")
        w.wait_for("the first frame", lambda r: r["frames_presented"] >= 1, 60)

        def wait_title(what, pattern):
            start = time.monotonic()
            while not any(re.fullmatch(pattern, t) for t in window_titles()):
                if time.monotonic() - start > 30:
                    w.fail(f"no window title {what} in 30 s: {window_titles()}")
                time.sleep(0.05)

        wait_title("saying idle", r"quatskull - idle")  # a few grace frames, then no more drawing
        fake_key_press(0x20)  # XK_space: the clock runs, the window draws again and has a rate
        wait_title("with a rate", r"quatskull - \d+\.\d fps")
        rc, r = w.stop()
        w.assert_complete(rc, r)

    def test_reload_and_key_while_idle(self):
        w = Window(self, "idle_reload")
        keys = os.path.join(w.dir, "keys.json")
        put(keys, clip(2))
        w.start("--size", "160x120", "--paused", "--no-vsync", "--keyframes", keys)
        w.wait_for("the first frame", lambda r: r["frames_presented"] >= 1, 60)
        time.sleep(1.5)  # idle by now: a handful of grace frames take well under a second
        put(keys, clip(3))
        r, _ = w.wait_for("the reload", lambda r: len(r["reloads"]) >= 1, 30)
        self.assertGreater(r["idle"]["frames_skipped"], 0, "the reload did not come while idle")
        time.sleep(1.0)  # idle again after the reload's grace frames
        fake_key_press(0x20)  # XK_space: the clock starts, so frames are drawn again
        time.sleep(1.0)
        rc, r = w.stop()
        w.assert_complete(rc, r)
        self.assertGreater(r["animation_time"], 0.0, "the key pressed while idle was not answered")


class EditorTest(unittest.TestCase):
    """The keyframe editor never loses work (issue 21), through the hook: focus= puts the keyboard in a
    field's text entry as a Ctrl+click does, edit= types and confirms a value, key= sends real GLFW key
    events (Escape, Ctrl+Z, ...), answer= answers the unsaved-edits prompt, close is the close button.
    Each run ends on its own (Esc, the prompt) or by --quit-after, which never asks."""

    FRAMES = 40

    def run_editor(self, name, script, frames=FRAMES, keys_text=None):
        w = Window(self, name)
        keys = os.path.join(w.dir, "keys.json")
        put(keys, keys_text or clip(4))
        rc, r = w.run("--size", "320x240", "--no-vsync", "--keyframes", keys, "--quit-after", str(frames),
                      "--script-window", script)
        w.assert_complete(rc, r)
        with open(keys) as f:
            return w, r, f.read()

    def test_esc_in_a_focused_field_cancels_the_entry_and_keeps_running(self):
        w, r, text = self.run_editor("esc_focused", "3:focus=1.translation.x,10:key=Escape")
        self.assertEqual(r["exit_reason"], "quit-after", w.log())
        self.assertEqual(r["frames_presented"], self.FRAMES)
        self.assertEqual(text, clip(4))
        # The same Escape without the focus quits at once: the Escape above did arrive.
        w, r, _ = self.run_editor("esc_plain", "10:key=Escape")
        self.assertEqual(r["exit_reason"], "quit", w.log())
        self.assertLess(r["frames_presented"], self.FRAMES)
        self.assertEqual(r["prompts"], 0)

    def test_esc_with_unsaved_edits_prompts_and_cancel_keeps_running(self):
        w, r, text = self.run_editor("esc_cancel", "3:edit=1.time=1.5,6:key=Escape,12:answer=cancel")
        self.assertEqual(r["exit_reason"], "quit-after", w.log())
        self.assertEqual(r["prompts"], 1)
        self.assertTrue(r["unsaved_edits"])  # --quit-after quit without asking and without writing
        self.assertEqual(text, clip(4))

    def test_discard_quits_without_writing(self):
        w, r, text = self.run_editor("discard", "3:edit=1.time=1.5,6:key=Escape,12:answer=discard")
        self.assertEqual(r["exit_reason"], "quit", w.log())
        self.assertLess(r["frames_presented"], self.FRAMES)
        self.assertEqual(r["prompts"], 1)
        self.assertTrue(r["unsaved_edits"])
        self.assertEqual(text, clip(4))  # byte for byte

    def test_close_button_and_save_write_then_quit(self):
        w, r, text = self.run_editor("close_save", "3:edit=1.time=1.5,6:close,12:answer=save")
        self.assertEqual(r["exit_reason"], "closed", w.log())
        self.assertLess(r["frames_presented"], self.FRAMES)
        self.assertEqual(r["prompts"], 1)
        self.assertFalse(r["unsaved_edits"])
        self.assertEqual(text, clip(4).replace('"time": 1,', '"time": 1.5,'))

    def test_refused_save_keeps_the_window_open_and_names_the_rule(self):
        w, r, text = self.run_editor("refused", "3:edit=2.time=1,6:key=Escape,12:answer=save")
        self.assertEqual(r["exit_reason"], "quit-after", w.log())
        self.assertTrue(r["unsaved_edits"])
        self.assertEqual(text, clip(4))
        self.assertIn("save: keyframes[2].time: must be greater than keyframes[1].time (1 <= 1) "
                      "(nothing written)", w.log())

    def test_undo_redo_round_trips_give_the_same_bytes(self):
        edits = "3:edit=1.time=1.5,4:edit=2.scale=0.75,5:edit=3.quaternion.w=0.5"
        w, r, edited = self.run_editor("edited", edits + ",8:key=Ctrl+S")
        self.assertNotEqual(edited, clip(4))
        self.assertIn('"time": 2, "translation": [0, 0, 0], "scale": 0.75,', edited)  # uniform: a number
        self.assertEqual(r["undo"]["depth"], 3, w.log())
        w, r, undone = self.run_editor("undone", edits + ",8:key=Ctrl+Z,10:key=Ctrl+Z,12:key=Ctrl+Z,14:key=Ctrl+S")
        self.assertEqual(undone, clip(4), w.log())
        self.assertEqual(r["undo"], {"depth": 0, "undone": 3, "redone": 0})
        self.assertFalse(r["unsaved_edits"])
        w, r, redone = self.run_editor(
            "redone", edits + ",8:key=Ctrl+Z,10:key=Ctrl+Z,12:key=Ctrl+Z,14:key=Ctrl+Y,16:key=Ctrl+Shift+Z,"
            "18:key=Ctrl+Y,20:key=Ctrl+S")
        self.assertEqual(redone, edited, w.log())
        self.assertEqual(r["undo"], {"depth": 3, "undone": 3, "redone": 3})

    def test_quick_taps_confirm_and_cancel_a_text_entry(self):
        """Keys pressed and released between two frames (xdotool, XTEST) still reach the text entry:
        Return confirms the typed 45 and leaves the entry, so the next Esc is the window's (the prompt)."""
        w = Window(self, "taps")
        keys = os.path.join(w.dir, "keys.json")
        put(keys, clip(4))
        w.start("--size", "320x240", "--no-vsync", "--keyframes", keys, "--script-window", "3:focus=1.translation.x")
        w.wait_for("the first frame", lambda r: r["frames_presented"] >= 1, 60)
        time.sleep(1.5)  # the focus= step is at frame 3; the entry's caret keeps the window drawing
        for keysym in (0x34, 0x35, 0xFF0D):  # XK_4, XK_5, XK_Return
            fake_key_press(keysym)
            time.sleep(0.2)
        time.sleep(0.5)
        fake_key_press(0xFF1B)  # XK_Escape: the entry is left, so it asks about the unsaved 45
        time.sleep(1.0)
        rc, r = w.stop()
        w.assert_complete(rc, r)
        self.assertEqual(r["exit_reason"], "signal", w.log())
        self.assertEqual(r["prompts"], 1)
        self.assertTrue(r["unsaved_edits"])
        with open(keys) as f:
            self.assertEqual(f.read(), clip(4))

    def test_esc_after_typing_restores_the_value_bit_for_bit(self):
        """ImGui's Esc writes the value back as the entry printed it (-2.123 for -2.12345); the editor takes
        the entry's step back instead, so nothing is edited and nothing is left to undo."""
        w = Window(self, "cancel_exact")
        keys = os.path.join(w.dir, "keys.json")
        text = clip(4).replace('"translation": [-2, 0, 0]', '"translation": [-2.12345, 0, 0]')
        put(keys, text)
        w.start("--size", "320x240", "--no-vsync", "--keyframes", keys, "--script-window", "3:focus=1.translation.x")
        w.wait_for("the first frame", lambda r: r["frames_presented"] >= 1, 60)
        time.sleep(1.5)
        fake_key_press(0x34)  # XK_4: the entry now reads 4 (and the key plays it)
        time.sleep(0.3)
        fake_key_press(0xFF1B)  # XK_Escape: cancelled
        time.sleep(1.0)
        rc, r = w.stop()
        w.assert_complete(rc, r)
        self.assertFalse(r["unsaved_edits"], w.log())
        self.assertEqual(r["undo"]["depth"], 0)
        self.assertEqual(r["prompts"], 0)

    def run_clip(self, name, script):
        """run_editor with the user's data folder (where edits of a bundled clip are saved) in WORKDIR."""
        os.environ["XDG_DATA_HOME"] = os.path.join(WORKDIR, name + "_xdg")
        try:
            return self.run_editor(name, script)
        finally:
            del os.environ["XDG_DATA_HOME"]

    def test_clip_menu_over_unsaved_edits_asks_first(self):
        """The Clips menu (here its hook, clip=) in the plain view: over unsaved edits it shows the prompt;
        cancel keeps the edits and the file, discard opens the clip without writing, save writes, then
        opens it."""
        edit = "3:edit=1.time=1.5,6:clip=pitch,"
        w, r, text = self.run_clip("clip_cancel", edit + "12:answer=cancel")
        self.assertEqual(r["prompts"], 1, w.log())
        self.assertEqual(os.path.basename(r["clip"]["path"]), "keys.json")
        self.assertTrue(r["unsaved_edits"])
        self.assertEqual(r["exit_reason"], "quit-after")
        self.assertEqual(text, clip(4))
        w, r, text = self.run_clip("clip_discard", edit + "12:answer=discard")
        self.assertEqual(r["prompts"], 1, w.log())
        self.assertEqual(os.path.basename(r["clip"]["path"]), "pitch.json")
        self.assertEqual(r["clip"]["keys"], 7)
        self.assertFalse(r["unsaved_edits"])
        self.assertEqual(r["exit_reason"], "quit-after")  # Discard for a clip never quits
        self.assertEqual(text, clip(4))
        w, r, text = self.run_clip("clip_save", edit + "12:answer=save")
        self.assertEqual(os.path.basename(r["clip"]["path"]), "pitch.json", w.log())
        self.assertEqual(text, clip(4).replace('"time": 1,', '"time": 1.5,'))

    def test_n_opens_the_next_bundled_clip(self):
        w, r, _ = self.run_clip("clip_n", "3:key=N")
        self.assertEqual(os.path.basename(r["clip"]["path"]), "skull.json", w.log())  # an own file: the first
        self.assertEqual(r["prompts"], 0)
        w, r, _ = self.run_clip("clip_nn", "3:key=N,8:key=N")
        self.assertEqual(os.path.basename(r["clip"]["path"]), "turns.json", w.log())

    def test_more_than_a_hundred_undo_steps(self):
        n = 105
        steps = [f"{2 + i}:edit=3.time={4 + i * 0.5}" for i in range(n)]
        steps += [f"{2 + n + i}:key=Ctrl+Z" for i in range(n + 1)]  # one more than there are
        w, r, _ = self.run_editor("hundred", ",".join(steps) + f",{2 * n + 5}:key=Ctrl+S", frames=2 * n + 20)
        self.assertEqual(r["undo"]["depth"], 0, w.log())
        self.assertEqual(r["undo"]["undone"], n)
        self.assertFalse(r["unsaved_edits"])
        with open(os.path.join(w.dir, "keys.json")) as f:
            self.assertEqual(f.read(), clip(4))


if __name__ == "__main__":
    QS, COMPARE, WORKDIR, COVERAGE = (os.path.abspath(a) for a in sys.argv[1:5])
    os.makedirs(WORKDIR, exist_ok=True)
    unittest.main(argv=[sys.argv[0], "-v", *sys.argv[5:]])
