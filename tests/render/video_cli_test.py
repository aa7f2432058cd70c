#!/usr/bin/env python3
"""`render --out loop.mp4 / .webm / .gif` and `render --contact-sheet` at the command line, on lavapipe.

What a player sees is checked with Debian's ffmpeg (never the code under test): ffprobe reports the codec,
pixel format, size, frame count and rate, and the first and last frames decoded by ffmpeg match PNG
renders of the same times.

Tolerance: mean absolute error per channel (MAE) and PSNR of the decoded frame against the PNG render,
over frames 330-376, where the skull is close and moving (the clip's busiest part). H.264 (CRF 20) and
VP9 (CRF 32) in yuv420p halve the chroma resolution, which at 96x72 costs most on the skull's edges and
the floor's texture: measured PSNR 32-36 dB, MAE 2.3-4.0. The bounds, PSNR >= 28 dB and MAE <= 6, leave
room for other encoder builds, while a wrong frame (the other end of the range, 0.4-0.8 s apart)
measures ~17 dB and fails. The GIF (255 colours for the whole clip, dithered) measures ~46 dB, MAE 0.7:
bounds 38 dB and 2. With --compare (class CompareMedia: slerp and euler, one cell above the other) every
frame is the grid; its H.264 frames measure 31-32 dB, MAE 3.7-4.0 against the PNG compare renders of
the same times, within the same bounds, while the plain frame of the same time measures ~8 dB against
them and the grid of another time (330 against 376) ~25 dB.

usage: video_cli_test.py QUATSKULL [unittest args]
"""
import json
import math
import os
import re
import resource
import shutil
import signal
import subprocess
import sys
import tempfile
import unittest

QS = None
W, H = 96, 72


def run(*args, **kw):
    return subprocess.run([QS, "render", *args], stdin=subprocess.DEVNULL, capture_output=True, text=True,
                          timeout=240, **kw)


def probe(path):
    """ffprobe's view of the first video stream, frames counted by decoding."""
    p = subprocess.run(["ffprobe", "-v", "error", "-count_frames", "-select_streams", "v:0", "-show_entries",
                        "stream=codec_name,pix_fmt,width,height,r_frame_rate,avg_frame_rate,nb_read_frames:"
                        "format=duration", "-of", "json", path], capture_output=True, text=True, check=True)
    j = json.loads(p.stdout)
    return j["streams"][0], j["format"]


def decode_rgb(path):
    """Every frame of an image or video file as RGB24 bytes, decoded by ffmpeg."""
    p = subprocess.run(["ffmpeg", "-v", "error", "-i", path, "-f", "rawvideo", "-pix_fmt", "rgb24", "-"],
                       capture_output=True, check=True)
    size = W * H * 3
    data = p.stdout
    if len(data) % size:
        raise AssertionError(f"{path}: {len(data)} bytes of RGB is not a whole number of {W}x{H} frames")
    return [data[i:i + size] for i in range(0, len(data), size)]


def compare(got, want):
    """(mean absolute error per channel, PSNR in dB) of two RGB24 frames."""
    se = ae = 0
    for a, b in zip(got, want):
        d = a - b
        ae += abs(d)
        se += d * d
    n = len(want)
    return ae / n, (99.0 if se == 0 else 10 * math.log10(255 * 255 * n / se))


def top_level_boxes(path):
    with open(path, "rb") as f:
        data = f.read()
    boxes, pos = [], 0
    while pos + 8 <= len(data):
        size = int.from_bytes(data[pos:pos + 4], "big")
        boxes.append(data[pos + 4:pos + 8].decode("latin-1"))
        if size < 8:
            break
        pos += size
    return boxes


class Video(unittest.TestCase):
    """One render per format at 96x72 against PNG renders of the same frames."""

    @classmethod
    def setUpClass(cls):
        cls.dir = tempfile.mkdtemp(prefix="qs_video_")
        cls.refs = os.path.join(cls.dir, "refs")
        p = run("--frames", "330:378:1", "--size", f"{W}x{H}", "--out", cls.refs)
        if p.returncode != 0:
            raise AssertionError(p.stderr)

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.dir)

    def ref(self, frame):
        """The PNG render of frame number `frame` as RGB24."""
        return decode_rgb(os.path.join(self.refs, f"frame_{frame:04d}.png"))[0]

    def encode(self, name, frames, *extra):
        out = os.path.join(self.dir, name)
        p = run("--frames", frames, "--size", f"{W}x{H}", "--out", out, *extra)
        self.assertEqual(p.returncode, 0, p.stderr)
        self.assertEqual([n for n in os.listdir(self.dir) if n.startswith(".")], [])  # no temporary left
        return out, p.stderr

    def assert_ends_match(self, out, first, last, max_mae, min_psnr):
        frames = decode_rgb(out)
        for got, frame in ((frames[0], first), (frames[-1], last)):
            mae, psnr = compare(got, self.ref(frame))
            print(f"{out}: frame {frame}: MAE {mae:.2f}, PSNR {psnr:.1f} dB", file=sys.stderr)
            self.assertLessEqual(mae, max_mae, f"{out}: frame {frame}: MAE {mae:.2f}, PSNR {psnr:.1f} dB")
            self.assertGreaterEqual(psnr, min_psnr, f"{out}: frame {frame}: MAE {mae:.2f}, PSNR {psnr:.1f} dB")
        # The other end of the clip does not pass: the bounds tell frames apart.
        _, wrong = compare(frames[-1], self.ref(first))
        print(f"{out}: wrong {wrong:.1f} dB", file=sys.stderr)
        self.assertLess(wrong, min_psnr, f"{out}: the last frame looks like frame {first} ({wrong:.1f} dB)")
        return frames

    def test_mp4_is_h264_yuv420p_60fps_moov_first(self):
        out, err = self.encode("loop.mp4", "330:354:1", "--validate")
        s, _ = probe(out)
        self.assertEqual((s["codec_name"], s["pix_fmt"], s["width"], s["height"]), ("h264", "yuv420p", W, H))
        self.assertEqual(s["nb_read_frames"], "24")
        self.assertEqual(s["avg_frame_rate"], "60/1")
        boxes = top_level_boxes(out)
        self.assertLess(boxes.index("moov"), boxes.index("mdat"), boxes)  # faststart: plays while loading
        self.assert_ends_match(out, 330, 353, 6.0, 28.0)
        self.assertRegex(err, r"(?m)^wrote 24 frames \(96x72, H\.264, 60 fps\) to " + re.escape(out) +
                         r" \([0-9.]+ [KM]iB\) in [0-9]+\.[0-9] s\nvalidation: 0 messages$")
        self.assertIn("rendered 12/24 frames (50 %)", err)  # progress as for PNG sequences

    def test_webm_is_vp9_and_plays_in_real_time(self):
        # Every 2nd frame of a 60 fps clock: 30 fps, so the 24 frames last 0.8 s as in the demo.
        out, _ = self.encode("loop.webm", "330:378:2")
        s, _ = probe(out)
        self.assertEqual((s["codec_name"], s["pix_fmt"], s["width"], s["height"]), ("vp9", "yuv420p", W, H))
        self.assertEqual(s["nb_read_frames"], "24")
        self.assertEqual(s["r_frame_rate"], "30/1")
        self.assert_ends_match(out, 330, 376, 6.0, 28.0)

    def test_gif_has_every_frame_and_its_delays(self):
        out, _ = self.encode("loop.gif", "330:378:2")
        s, fmt = probe(out)
        self.assertEqual((s["codec_name"], s["width"], s["height"]), ("gif", W, H))
        self.assertEqual(s["nb_read_frames"], "24")
        # 30 fps in whole hundredths of a second: frame i starts at round(i * 10 / 3) cs, 24 frames 0.8 s.
        self.assertAlmostEqual(float(fmt["duration"]), 0.80, delta=0.011)
        self.assertEqual(len(self.assert_ends_match(out, 330, 376, 2.0, 38.0)), 24)


class Refusals(unittest.TestCase):
    def test_unknown_extension_names_it_and_the_supported_ones(self):
        with tempfile.TemporaryDirectory() as d:
            p = run("--frames", "0:4:1", "--size", "64x48", "--out", os.path.join(d, "loop.mkv"))
            self.assertEqual(p.returncode, 2, p.stderr)
            self.assertIn(".mkv is not a format render writes", p.stderr)
            for ext in (".mp4", ".webm", ".gif", "frame_NNNN.png"):
                self.assertIn(ext, p.stderr)
            self.assertEqual(os.listdir(d), [])

    def test_video_without_frames_and_odd_sizes(self):
        with tempfile.TemporaryDirectory() as d:
            p = run("--time", "1", "--out", os.path.join(d, "one.mp4"))
            self.assertEqual(p.returncode, 2, p.stderr)
            self.assertIn("add --frames", p.stderr)
            p = run("--frames", "0:4:1", "--size", "97x72", "--out", os.path.join(d, "odd.mp4"))
            self.assertEqual(p.returncode, 2, p.stderr)
            self.assertIn("even width and height", p.stderr)
            self.assertIn("--size 98x72", p.stderr)
            # A GIF has no chroma subsampling: odd sizes are fine. At 60 fps its delays are 2 cs (50 fps).
            p = run("--frames", "0:3:1", "--size", "33x25", "--out", os.path.join(d, "odd.gif"))
            self.assertEqual(p.returncode, 0, p.stderr)
            self.assertIn("this GIF plays at 50 fps", p.stderr)
            self.assertRegex(p.stderr, r"wrote 3 frames \(33x25, GIF, 50 fps\)")
            s, fmt = probe(os.path.join(d, "odd.gif"))
            self.assertEqual((s["width"], s["height"], s["nb_read_frames"]), (33, 25, "3"))
            self.assertAlmostEqual(float(fmt["duration"]), 0.06, delta=0.001)
            self.assertEqual(sorted(os.listdir(d)), ["odd.gif"])

    def test_failed_write_leaves_no_file_and_no_temporary(self):
        """A disk that fills up mid-write (RLIMIT_FSIZE, which binds root too): exit 1, nothing left."""
        def small_files():
            signal.signal(signal.SIGXFSZ, signal.SIG_IGN)  # write() fails with EFBIG instead
            resource.setrlimit(resource.RLIMIT_FSIZE, (4096, 4096))
        with tempfile.TemporaryDirectory() as d:
            out = os.path.join(d, "loop.mp4")
            p = run("--frames", "0:24:1", "--size", f"{W}x{H}", "--out", out, preexec_fn=small_files)
            self.assertEqual(p.returncode, 1, p.stderr)
            self.assertIn(out + ": cannot write: File too large", p.stderr)
            self.assertEqual(os.listdir(d), [])

    def test_unwritable_folder(self):
        if os.geteuid() == 0:
            self.skipTest("root writes into read-only folders (the RLIMIT_FSIZE test covers root)")
        with tempfile.TemporaryDirectory() as d:
            os.chmod(d, 0o555)
            try:
                p = run("--frames", "0:4:1", "--size", "64x48", "--out", os.path.join(d, "loop.webm"))
                self.assertEqual(p.returncode, 1, p.stderr)
                self.assertIn(f"the folder {d} is not writable", p.stderr)  # checked before any frame
                self.assertEqual(os.listdir(d), [])
            finally:
                os.chmod(d, 0o755)


class ContactSheet(unittest.TestCase):
    def test_cells_are_the_frames_and_the_grid_is_as_asked(self):
        with tempfile.TemporaryDirectory() as d:
            sheet, refs = os.path.join(d, "sheet.png"), os.path.join(d, "refs")
            p = run("--frames", "0:480:60", "--size", f"{W}x{H}", "--contact-sheet", sheet, "--columns", "4")
            self.assertEqual(p.returncode, 0, p.stderr)
            m = re.search(r"wrote a contact sheet of 8 frames \(4 x 2, ([0-9]+)x([0-9]+) px\) to ", p.stderr)
            self.assertIsNotNone(m, p.stderr)
            self.assertEqual(int(m.group(1)), 4 * W + 5 * 4)  # 4 px margins at text scale 1
            s, _ = probe(sheet)
            self.assertEqual((s["width"], s["height"]), (int(m.group(1)), int(m.group(2))))
            label = (s["height"] - 3 * 4 - 2 * H) // 2
            self.assertTrue(13 <= label - 4 <= 16, label)  # ImGui's 13 px font and its padding
            p = run("--frames", "0:480:420", "--size", f"{W}x{H}", "--out", refs)
            self.assertEqual(p.returncode, 0, p.stderr)
            rgb = subprocess.run(["ffmpeg", "-v", "error", "-i", sheet, "-f", "rawvideo", "-pix_fmt", "rgb24", "-"],
                                 capture_output=True, check=True).stdout
            sw = s["width"]

            def cell(col, row):
                x0, y0 = 4 + col * (W + 4), 4 + row * (H + label + 4)
                return b"".join(rgb[((y0 + y) * sw + x0) * 3:((y0 + y) * sw + x0 + W) * 3] for y in range(H))
            # Bit-identical to the PNG renders: lavapipe renders the same bytes every run.
            self.assertEqual(cell(0, 0), decode_rgb(os.path.join(refs, "frame_0000.png"))[0])
            self.assertEqual(cell(3, 1), decode_rgb(os.path.join(refs, "frame_0420.png"))[0])
            self.assertNotEqual(cell(1, 0), cell(0, 0))

    def test_option_errors(self):
        with tempfile.TemporaryDirectory() as d:
            sheet = os.path.join(d, "sheet.png")
            for args, why in ((["--frames", "0:8:1", "--contact-sheet", sheet, "--columns", "0"], "--columns"),
                              (["--frames", "0:8:1", "--contact-sheet", sheet, "--columns", "2.5"], "--columns"),
                              (["--frames", "0:8:1", "--columns", "2", "--out", d], "--contact-sheet"),
                              (["--contact-sheet", sheet], "--frames"),
                              (["--frames", "0:8:1", "--contact-sheet", os.path.join(d, "s.jpg")], "PNG"),
                              (["--frames", "0:480:1", "--contact-sheet", sheet], "over the limit")):
                p = run(*args)
                self.assertEqual(p.returncode, 2, (args, p.stderr))
                self.assertIn(why, p.stderr, args)
            self.assertEqual(os.listdir(d), [])


class CompareMedia(unittest.TestCase):
    """--compare with a video or a contact sheet: every frame is the compare grid, the same picture as the
    PNG compare render of that time (PSNR/MAE bounds for H.264 as in Video; the sheet's cells exact), and
    not the ordinary frame."""

    METHODS = "slerp,euler"

    @classmethod
    def setUpClass(cls):
        cls.dir = tempfile.mkdtemp(prefix="qs_video_compare_")
        cls.refs, cls.plain = os.path.join(cls.dir, "refs"), os.path.join(cls.dir, "plain")
        for out, extra in ((cls.refs, ["--compare", cls.METHODS]), (cls.plain, [])):
            p = run("--frames", "330:378:46", "--size", f"{W}x{H}", "--out", out, *extra)
            if p.returncode != 0:
                raise AssertionError(p.stderr)

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.dir)

    def png(self, folder, frame):
        return decode_rgb(os.path.join(folder, f"frame_{frame:04d}.png"))[0]

    def test_mp4_frames_are_the_grid(self):
        out = os.path.join(self.dir, "lab.mp4")
        p = run("--compare", self.METHODS, "--frames", "330:378:2", "--size", f"{W}x{H}", "--out", out, "--validate")
        self.assertEqual(p.returncode, 0, p.stderr)
        self.assertRegex(p.stderr, r"(?m)^wrote 24 frames \(96x72, H\.264, 30 fps\) to " + re.escape(out) +
                         r" \([0-9.]+ [KM]iB\) in [0-9]+\.[0-9] s\nvalidation: 0 messages$")
        s, _ = probe(out)
        self.assertEqual((s["codec_name"], s["width"], s["height"], s["nb_read_frames"]), ("h264", W, H, "24"))
        frames = decode_rgb(out)
        right = {}
        for got, frame in ((frames[0], 330), (frames[-1], 376)):
            mae, psnr = compare(got, self.png(self.refs, frame))
            right[frame] = psnr
            print(f"{out}: frame {frame}: MAE {mae:.2f}, PSNR {psnr:.1f} dB", file=sys.stderr)
            self.assertLessEqual(mae, 6.0, f"frame {frame}: MAE {mae:.2f}, PSNR {psnr:.1f} dB")
            self.assertGreaterEqual(psnr, 28.0, f"frame {frame}: MAE {mae:.2f}, PSNR {psnr:.1f} dB")
            # The ordinary frame of that time is another picture: the bounds tell the grid from it.
            _, plain = compare(got, self.png(self.plain, frame))
            print(f"{out}: frame {frame} against the plain render: {plain:.1f} dB", file=sys.stderr)
            self.assertLess(plain, 28.0, f"frame {frame} looks like the plain render ({plain:.1f} dB)")
        # Each cell is half the frame's height, so the skull covers a quarter of the pixels it covers in
        # Video and the grid of another time measures ~25 dB, not ~17, too close to 28 dB to tell apart
        # by the bound: the last frame must be at least 3 dB further from frame 330's grid than from its
        # own (measured: 25 vs 31 dB).
        _, wrong = compare(frames[-1], self.png(self.refs, 330))
        print(f"{out}: frame 376 against frame 330's grid: {wrong:.1f} dB", file=sys.stderr)
        self.assertLess(wrong, right[376] - 3.0, f"the last frame looks like frame 330 ({wrong:.1f} dB)")

    def test_contact_sheet_cells_are_the_grids(self):
        sheet = os.path.join(self.dir, "lab.png")
        p = run("--compare", self.METHODS, "--frames", "330:378:46", "--size", f"{W}x{H}", "--contact-sheet", sheet)
        self.assertEqual(p.returncode, 0, p.stderr)
        m = re.search(r"wrote a contact sheet of 2 frames \(2 x 1, ([0-9]+)x([0-9]+) px\) to ", p.stderr)
        self.assertIsNotNone(m, p.stderr)
        s, _ = probe(sheet)
        sw, sh = s["width"], s["height"]
        self.assertEqual((sw, sh), (int(m.group(1)), int(m.group(2))))
        self.assertEqual(sw, 2 * W + 3 * 4)  # 4 px margins at text scale 1, as in ContactSheet
        rgb = subprocess.run(["ffmpeg", "-v", "error", "-i", sheet, "-f", "rawvideo", "-pix_fmt", "rgb24", "-"],
                             capture_output=True, check=True).stdout

        def cell(col):
            x0 = 4 + col * (W + 4)
            return b"".join(rgb[((4 + y) * sw + x0) * 3:((4 + y) * sw + x0 + W) * 3] for y in range(H))
        # Bit-identical to the PNG compare renders (lavapipe renders the same bytes every run).
        self.assertEqual(cell(0), self.png(self.refs, 330))
        self.assertEqual(cell(1), self.png(self.refs, 376))
        self.assertNotEqual(cell(0), self.png(self.plain, 330))

    def test_too_small_for_the_cells_exits_2(self):
        with tempfile.TemporaryDirectory() as d:
            for out in (["--out", os.path.join(d, "lab.mp4")], ["--contact-sheet", os.path.join(d, "lab.png")]):
                p = run("--compare", "slerp,nlerp,lerp,euler,matrix,squad", "--frames", "0:4:1", "--size", "40x40",
                        *out)
                self.assertEqual(p.returncode, 2, (out, p.stderr))
                self.assertIn("too small for 6 compare cells", p.stderr, out)
            self.assertEqual(os.listdir(d), [])


if __name__ == "__main__":
    QS = sys.argv.pop(1)
    unittest.main()
