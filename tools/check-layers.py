#!/usr/bin/env python3
"""Checks that the layers of src/ point one way: base <- math <- anim <- io/assets <- media/gpu <- render
<- app (src/CMakeLists.txt). Reads every #include in src/<layer>/ and fails on an include of a layer
above it or beside it (io and assets, media and gpu know nothing of each other), and on a third-party
header the layer must not use (animation code never includes Vulkan, media no Vulkan or GLFW, render no
codec). Inside app: core <- window <- cli (the executable). Run by CTest as lint.layers; prints each violation as
FILE:LINE: what, and exits 1 if there is any.

usage: check-layers.py [SRC_DIR]   (default: the src/ next to this script's tools/)
       check-layers.py --self-test  (plants one violation of each kind in a scratch tree: each must be
                                    reported, and the clean files must not be)
"""
import pathlib
import re
import sys
import tempfile

# Rank of each layer: a file may include its own layer and lower ranks only.
RANK = {"base": 0, "math": 1, "anim": 2, "io": 3, "assets": 3, "media": 4, "gpu": 4, "render": 5, "app": 6}
# Inside app: core is shared by the front ends; the executable (cli) runs the window as a sub-command.
APP_RANK = {"core": 0, "window": 1, "cli": 2}

VULKAN = ("vulkan/", "volk.h")
GLFW = ("GLFW/",)
CODECS = ("libavcodec/", "libavformat/", "libavutil/", "libswscale/", "libdeflate.h", "spng.h", "zlib.h")
UI = ("imgui", "CLI/", "CLI11")
JSON = ("nlohmann/", "io/json.h")
# render hands frames to a media::FrameSink its caller supplies: it names no encoder.
ENCODERS = tuple(f"media/{n}.h" for n in
                 ("png_encode", "png_writer", "run_deflate", "video_encode", "video_file", "gif_palette",
                  "contact_sheet", "frame_worker"))
# Third-party (or project) headers each layer must not include, by prefix of the include path.
FORBIDDEN = {
    "base": VULKAN + GLFW + CODECS + UI,
    "math": VULKAN + GLFW + CODECS + UI,
    "anim": VULKAN + GLFW + CODECS + UI,
    "io": VULKAN + GLFW + CODECS + UI,
    "assets": VULKAN + GLFW + UI,
    # Pixels in, files out: ImGui only for its built-in font (text_stamp), no window, no GPU, no CLI.
    "media": VULKAN + GLFW + ("CLI/", "CLI11"),
    # Vulkan code never encodes files nor parses JSON; the window's GLFW and UI stay in app.
    "gpu": GLFW + CODECS + UI + JSON,
    "render": GLFW + CODECS + UI + JSON + ENCODERS,
    "app": (),
}

INCLUDE = re.compile(r'^\s*#\s*include\s*[<"]([^">]+)[">]')


def check_file(path, layer, sub):
    problems = []
    for n, line in enumerate(path.read_text(encoding="utf-8", errors="replace").splitlines(), 1):
        m = INCLUDE.match(line)
        if not m:
            continue
        inc = m.group(1)
        head = inc.split("/", 1)[0]
        if "/" in inc and head in RANK and head != layer and RANK[head] >= RANK[layer]:
            problems.append(f"{path}:{n}: {layer} includes {inc}: {head} is not below {layer}")
        if layer == "app" and head == "app" and sub in APP_RANK:
            parts = inc.split("/")
            other = parts[1] if len(parts) > 2 else None
            if other in APP_RANK and other != sub and APP_RANK[other] >= APP_RANK[sub]:
                problems.append(f"{path}:{n}: app/{sub} includes {inc}: app/{other} is not below app/{sub}")
        for bad in FORBIDDEN[layer]:
            if inc.startswith(bad):
                problems.append(f"{path}:{n}: {layer} includes {inc}, which {layer} must not use")
    return problems


def check_tree(src):
    problems = []
    seen = 0
    for layer in RANK:
        for path in sorted((src / layer).rglob("*")):
            if path.suffix not in (".h", ".hpp", ".cpp", ".cc"):
                continue
            rel = path.relative_to(src / layer).parts
            sub = rel[0] if len(rel) > 1 else ""
            problems += check_file(path, layer, sub)
            seen += 1
    unknown = sorted(p.name for p in src.iterdir() if p.is_dir() and p.name not in RANK)
    for name in unknown:
        problems.append(f"{src / name}: a folder that is no layer (add it to RANK in {pathlib.Path(__file__).name})")
    if seen == 0:
        problems.append(f"{src}: no sources found")
    return seen, problems


# (file under src/, its text, what the report must say; "" for a file that must pass).
PLANTED = [
    ("base/ok.h", '#include <vector>\n#include "base/read_file.h"\n', ""),
    ("media/ok.cpp", '#include "assets/image.h"\n#include <libavcodec/avcodec.h>\n#include <imgui.h>\n', ""),
    ("render/ok.cpp", '#include "media/frame_sink.h"\n#include "gpu/vk.h"\n#include <vulkan/vulkan.h>\n', ""),
    ("app/window/ok.cpp", '#include "app/core/paths.h"\n#include <GLFW/glfw3.h>\n', ""),
    ("anim/up.cpp", '#include "render/renderer.h"\n', "anim includes render/renderer.h: render is not below anim"),
    ("media/side.h", '#include "gpu/vk.h"\n', "media includes gpu/vk.h: gpu is not below media"),
    ("media/vk.cpp", "#include <vulkan/vulkan.h>\n", "media includes vulkan/vulkan.h"),
    ("media/glfw.cpp", "#include <GLFW/glfw3.h>\n", "media includes GLFW/glfw3.h"),
    ("math/vk.h", '#  include "vulkan/vulkan_core.h"\n', "math includes vulkan/vulkan_core.h"),
    ("render/av.cpp", "extern \"C\" {\n#include <libavformat/avformat.h>\n}\n", "render includes libavformat/"),
    ("render/deflate.cpp", "#include <libdeflate.h>\n", "render includes libdeflate.h"),
    ("render/z.cpp", "#include <zlib.h>\n", "render includes zlib.h"),
    ("render/spng.cpp", "#include <spng.h>\n", "render includes spng.h"),
    ("render/enc.cpp", '#include "media/png_encode.h"\n', "render includes media/png_encode.h"),
    ("gpu/json.cpp", '#include "io/json.h"\n', "gpu includes io/json.h"),
    ("app/core/cli.cpp", '#include "app/cli/render_media.h"\n', "app/core includes app/cli/render_media.h"),
]


def self_test():
    with tempfile.TemporaryDirectory() as d:
        src = pathlib.Path(d)
        for layer in RANK:
            (src / layer).mkdir()
        for name, text, _ in PLANTED:
            (src / name).parent.mkdir(parents=True, exist_ok=True)
            (src / name).write_text(text)
        _, problems = check_tree(src)
        failures = []
        for name, _, want in PLANTED:
            mine = [p for p in problems if p.startswith(str(src / name) + ":")]
            if want and not any(want in p for p in mine):
                failures.append(f"{name}: not reported ({want!r})")
            if not want and mine:
                failures.append(f"{name}: reported though clean: {mine}")
    for f in failures:
        print("self-test:", f)
    print(f"check-layers self-test: {len(PLANTED)} files, {len(failures)} failure(s)")
    return 1 if failures else 0


def main():
    if sys.argv[1:] == ["--self-test"]:
        return self_test()
    src = pathlib.Path(sys.argv[1]) if len(sys.argv) > 1 else pathlib.Path(__file__).resolve().parent.parent / "src"
    seen, problems = check_tree(src)
    for p in problems:
        print(p)
    print(f"check-layers: {seen} files, {len(problems)} problem(s)")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
