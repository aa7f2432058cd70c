// Hostile model and image files (issue 11): each is written here, and each must give a clear error or
// load, quickly, without a crash, a hang or an absurd allocation.
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>

#include <gtest/gtest.h>

#include "assets/gltf_loader.h"
#include "assets/gltf_scan.h"
#include "assets/image.h"
#include "assets/load_mesh.h"
#include "assets/obj_loader.h"
#include "support/errors.h"
#include "support/files.h"
#include "support/gltf_builder.h"
#include "support/mesh_shapes.h"

namespace qs::assets {
namespace {

namespace fs = std::filesystem;
using test::GltfBuilder;

const std::vector<float> kPos = {0, 0, 0, 1, 0, 0, 0, 1, 0};

constexpr auto error_of = &test::error_of<LoadError>;

// One triangle with POSITION only; `node_extra` goes into the node, `top_extra` into the document.
std::string triangle_rest(const std::string& node_extra = "", const std::string& top_extra = "") {
  return "\"meshes\":[{\"primitives\":[{\"attributes\":{\"POSITION\":0}}]}],\"nodes\":[{\"mesh\":0" +
         node_extra + "}],\"scenes\":[{\"nodes\":[0]}],\"scene\":0" + top_extra;
}
GltfBuilder triangle() {
  GltfBuilder g;
  g.accessor(g.view(kPos), 5126, 3, "VEC3", ",\"min\":[0,0,0],\"max\":[1,1,0]");
  return g;
}

TEST(HostileGltf, FifteenThousandNestedArraysInExtras) {
  test::ScratchDir dir("deep");
  const std::string deep = ",\"extras\":" + std::string(15000, '[') + std::string(15000, ']');
  const GltfBuilder g = triangle();
  const fs::path gltf = dir.write("deep.gltf", g.json(triangle_rest(deep)));
  const fs::path glb = dir.write("deep.glb", g.glb(triangle_rest(deep)));
  EXPECT_LT(fs::file_size(gltf), 40000u);
  // The node sits at depth 3 (document, "nodes", the node), so the 62nd bracket of extras is level 65.
  const std::size_t column = g.json(triangle_rest(deep)).find("\"extras\":") + 9 + 61 + 1;
  EXPECT_EQ(
      error_of([&] { load_gltf(gltf); }),
      gltf.string() + ": JSON nested deeper than 64 levels (line 1, column " + std::to_string(column) + ")");
  EXPECT_NE(error_of([&] { load_mesh(glb); }).find("JSON nested deeper than 64 levels"), std::string::npos);
  // Brackets inside strings do not count, and 64 levels are fine.
  const std::string strings = ",\"extras\":{\"s\":\"" + std::string(20000, '[') + "\"}";
  EXPECT_EQ(load_gltf(dir.write("strings.gltf", g.json(triangle_rest(strings)))).positions.size(), 3u);
  const std::string ok = ",\"extras\":" + std::string(60, '[') + std::string(60, ']');
  EXPECT_EQ(load_gltf(dir.write("ok.gltf", g.json(triangle_rest(ok)))).positions.size(), 3u);
}

TEST(HostileGltf, OutlineScanUnderstandsStringsAndFindsTheVersion) {
  const JsonOutline a = scan_json_outline(R"({"x":"\"[[[","asset":{"generator":"[{","version":"1.0"}})");
  EXPECT_FALSE(a.too_deep_at);
  EXPECT_EQ(a.asset_version, "1.0");
  const JsonOutline b = scan_json_outline(R"({"nodes":[{"version":"9"}],"asset":{"x":{"version":"no"}}})");
  EXPECT_EQ(b.asset_version, "");
  const JsonOutline c = scan_json_outline("{\n\"a\":" + std::string(70, '['));
  ASSERT_TRUE(c.too_deep_at);
  EXPECT_EQ(*c.too_deep_at, (std::pair<std::size_t, std::size_t>{2, 5 + 63}));
}

TEST(HostileGltf, BuffersOnlyFromRegularFilesInsideTheModelsFolder) {
  test::ScratchDir dir("uris");
  fs::create_directories(dir.path() / "model" / "sub");
  const GltfBuilder g = triangle();
  dir.write("outside.bin", g.bin);
  dir.write("model/sub/inside.bin", g.bin);
  ASSERT_EQ(::mkfifo((dir.path() / "model" / "pipe.bin").c_str(), 0600), 0);
  fs::create_symlink("../outside.bin", dir.path() / "model" / "escape.bin");
  fs::create_symlink("sub/inside.bin", dir.path() / "model" / "link.bin");
  auto model = [&](const std::string& file, const std::string& uri) {
    return dir.write("model/" + file, g.json(triangle_rest(), uri));
  };
  EXPECT_EQ(load_gltf(model("sub.gltf", "sub/inside.bin")).positions.size(), 3u);
  EXPECT_EQ(load_gltf(model("link.gltf", "link.bin")).positions.size(), 3u);
  EXPECT_EQ(load_gltf(model("data.gltf", "data")).positions.size(), 3u);  // data: URI
  struct Case {
    const char* file;
    std::string uri;
    const char* fragment;
  };
  const Case refused[] = {
      {"up.gltf", "../outside.bin", "refused: outside the model's folder"},
      {"escape.gltf", "escape.bin", "refused: outside the model's folder"},
      {"zero.gltf", "../../../../../../../../dev/zero", "refused: outside the model's folder"},
      {"abs.gltf", (dir.path() / "outside.bin").string(), "outside.bin"},  // tinygltf prefixes the folder
      {"pipe.gltf", "pipe.bin", "is not a regular file"},                  // hung forever before
      {"dir.gltf", "sub", "is a directory"},
  };
  for (const Case& c : refused) {
    const fs::path p = model(c.file, c.uri);
    const std::string what = error_of([&] { load_gltf(p); });
    EXPECT_EQ(what.rfind(p.string() + ": ", 0), 0u) << what;
    EXPECT_NE(what.find(c.fragment), std::string::npos) << c.file << ": " << what;
  }
  // A buffer file over the size limit is refused before anything is read (sparse: costs no disk).
  {
    std::ofstream(dir.path() / "model" / "huge.bin") << "x";
    fs::resize_file(dir.path() / "model" / "huge.bin", kMaxModelFileBytes + 1);
    const fs::path p = model("huge.gltf", "huge.bin");
    const std::string what = error_of([&] { load_gltf(p); });
    EXPECT_NE(what.find("huge.bin : is larger than the 1 GiB limit"), std::string::npos) << what;
  }
  // A folder the caller allows explicitly.
  const fs::path up = model("up2.gltf", "../outside.bin");
  const fs::path allowed[] = {dir.path()};
  EXPECT_EQ(load_gltf(up, allowed).positions.size(), 3u);
  // Devices refused even from an allowed folder.
  const fs::path dev_roots[] = {"/dev"};
  const std::string what =
      error_of([&] { load_gltf(model("dev.gltf", "../../../../../../../../../dev/zero"), dev_roots); });
  EXPECT_NE(what.find("is not a regular file"), std::string::npos) << what;
}

TEST(HostileGltf, GlbChunksMustFitTheContainer) {
  test::ScratchDir dir("glb");
  GltfBuilder g = triangle();
  const std::string good = g.glb(triangle_rest());
  EXPECT_EQ(load_gltf(dir.write("good.glb", good)).positions.size(), 3u);
  auto with_u32 = [&](std::size_t at, std::uint32_t v) {
    std::string s = good;
    std::memcpy(s.data() + at, &v, 4);
    return s;
  };
  std::uint32_t json_len;
  std::memcpy(&json_len, good.data() + 12, 4);
  const std::size_t bin_header = 20 + json_len;
  struct Case {
    const char* file;
    std::string bytes;
    const char* message;
  };
  const Case cases[] = {
      // tinygltf 2.7 checks the BIN chunk without its 8-byte header and reads 8 bytes past the end.
      {"bin_overrun.glb", with_u32(bin_header, std::uint32_t(good.size() - bin_header)),
       "GLB chunk 1 claims 44 bytes, more than the container holds"},
      {"json_overrun.glb", with_u32(12, 0xFFFFFFF0u), "GLB chunk 0 claims 4294967280 bytes"},
      {"length.glb", with_u32(8, std::uint32_t(good.size() + 1)), "truncated?"},
      {"tiny_length.glb", with_u32(8, 12), "too few for any chunk"},
      {"v1.glb", with_u32(4, 1), "GLB version 1 (glTF 1.0) is not supported; only glTF 2.0 is"},
      {"v3.glb", with_u32(4, 3), "GLB version 3 is not supported"},
      {"not_json.glb", with_u32(16, 0x004E4942u), "the first GLB chunk is not JSON"},
  };
  for (const Case& c : cases) {
    const fs::path p = dir.write(c.file, c.bytes);
    const std::string what = error_of([&] { load_gltf(p); });
    EXPECT_EQ(what.rfind(p.string() + ": ", 0), 0u) << what;
    EXPECT_NE(what.find(c.message), std::string::npos) << c.file << ": " << what;
  }
}

TEST(HostileGltf, UnsupportedVersionsAndCompressionAreNamed) {
  test::ScratchDir dir("unsupported");
  // A glTF 1.0 file: meshes and nodes are objects keyed by id.
  const fs::path v1 =
      dir.write("duck.gltf", R"({"asset":{"version":"1.0"},"scene":"s","scenes":{"s":{"nodes":["n"]}},)"
                             R"("nodes":{"n":{"meshes":["m"]}},"meshes":{"m":{"primitives":[]}}})");
  EXPECT_EQ(error_of([&] { load_gltf(v1); }),
            v1.string() +
                ": glTF version 1.0 is not supported; only glTF 2.0 is (convert 1.0 files, e.g. with "
                "gltf-pipeline)");
  GltfBuilder g = triangle();
  const fs::path draco = dir.write(
      "draco.gltf", g.json(triangle_rest("",
                                         ",\"extensionsUsed\":[\"KHR_draco_mesh_compression\"],"
                                         "\"extensionsRequired\":[\"KHR_draco_mesh_compression\"]")));
  EXPECT_EQ(error_of([&] { load_gltf(draco); }),
            draco.string() +
                ": requires KHR_draco_mesh_compression (Draco mesh compression), which is not supported");
}

// Runs f in a child process as an unprivileged user (when we are root, permissions do not stop us).
int as_nobody(const std::function<int()>& f) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    if (::geteuid() == 0 && (::setgid(65534) != 0 || ::setuid(65534) != 0)) ::_exit(99);
    ::_exit(f());
  }
  int status = 0;
  ::waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 98;
}

TEST(HostileGltf, UnreadableGlbSaysCannotRead) {
  test::ScratchDir dir("unreadable");
  ::chmod(dir.path().c_str(), 0755);
  const fs::path p = dir.write("locked.glb", triangle().glb(triangle_rest()));
  ::chmod(p.c_str(), 0);
  const int code = as_nobody([&] {
    const std::string what = error_of([&] { load_gltf(p); });
    return what == p.string() + ": cannot read: Permission denied" ? 0 : 1;
  });
  EXPECT_EQ(code, 0);
}

TEST(HostileObj, MtllibIsNeverOpened) {
  test::ScratchDir dir("mtllib");
  ASSERT_EQ(::mkfifo((dir.path() / "m.mtl").c_str(), 0600), 0);
  const std::string tri = "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
  // Each of these hung or grew memory without bound when tinyobjloader followed mtllib.
  for (const std::string lib : {"../../../../../../../../dev/zero", "/dev/urandom", "m.mtl"}) {
    const fs::path p = dir.write("a.obj", "mtllib " + lib + "\nusemtl x\n" + tri);
    EXPECT_EQ(load_obj(p).positions.size(), 3u) << lib;
  }
}

TEST(HostileObj, StatementsWeDoNotUseAreSkipped) {
  const std::string tri = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";
  // vw: tinyobjloader converts the joint id 1e308 to int (undefined behaviour, a UBSan report).
  EXPECT_EQ(parse_obj(tri + "vw 0 1e308 1\nf 1 2 3\n", "vw.obj").positions.size(), 3u);
  // t: every tag line costs three 8192-entry arrays; l and p are not triangles.
  EXPECT_EQ(parse_obj(tri + "t crease 8192/8192/8192\nl 1 2\np 1\nf 1 2 3\n", "t.obj").indices.size(), 3u);
  // Line numbers in tinyobjloader's messages still count the skipped lines.
  const std::string what = error_of([&] { parse_obj("mtllib x\n#\nv 0 0 0\nf 1 2 3\n", "few.obj"); });
  EXPECT_NE(what.find("few.obj: "), std::string::npos) << what;
}

TEST(HostileObj, BadNormalsAreRecomputedNotRefused) {
  const std::string text = "v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\nvn 0 0 0\nvn 1e999 0 1\nf 1//1 2//2 3//3\n";
  const Mesh m = parse_obj(text, "spider.obj");
  ASSERT_EQ(m.warnings.size(), 1u);
  EXPECT_NE(m.warnings[0].find("spider.obj: 2 of 3 vertex normals are invalid"), std::string::npos)
      << m.warnings[0];
  for (const glm::vec3& n : m.normals) EXPECT_EQ(n, glm::vec3(0, 0, 1));
}

TEST(HostileGltf, BadNormalsAreRecomputedNotRefused) {
  test::ScratchDir dir("badnormals");
  GltfBuilder g = triangle();
  g.accessor(g.view(std::vector<float>{0, 0, 1, 0, 0, 0, 0, 0, 1}), 5126, 3, "VEC3");
  const Mesh m = load_gltf(dir.write(
      "box.gltf", g.json("\"meshes\":[{\"primitives\":[{\"attributes\":{\"POSITION\":0,\"NORMAL\":1}}]}],"
                         "\"nodes\":[{\"mesh\":0}],\"scenes\":[{\"nodes\":[0]}]")));
  ASSERT_EQ(m.warnings.size(), 1u);
  EXPECT_EQ(m.normals[1], glm::vec3(0, 0, 1));
}

// A minimal PNG: signature, IHDR (with its CRC), nothing else.
std::string png_header(std::uint32_t w, std::uint32_t h, std::uint8_t depth, std::uint8_t color) {
  auto be32 = [](std::uint32_t v) {
    return std::string{char(v >> 24), char(v >> 16), char(v >> 8), char(v)};
  };
  std::string ihdr = "IHDR" + be32(w) + be32(h) + std::string{char(depth), char(color), 0, 0, 0};
  std::uint32_t crc = 0xFFFFFFFFu;
  for (unsigned char c : ihdr) {
    crc ^= c;
    for (int k = 0; k < 8; ++k) crc = (crc >> 1) ^ (0xEDB88320u & (0u - (crc & 1u)));
  }
  return "\x89PNG\r\n\x1a\n" + be32(13) + ihdr + be32(~crc);
}

TEST(HostilePng, HeaderClaimingMorePixelsThanTheFileHoldsIsRefusedBeforeAllocating) {
  // 69 bytes claiming 16384x16384 RGBA: this allocated 1 GiB before the decoder found no data.
  std::string png = png_header(16384, 16384, 8, 6);
  png += std::string(69 - png.size(), '\0');
  ASSERT_EQ(png.size(), 69u);
  EXPECT_EQ(error_of([&] { decode_png(png, "big.png"); }),
            "big.png: 16384x16384 is larger than the 64-megapixel limit");
  const std::string mid = png_header(4000, 4000, 8, 6) + std::string(30, '\0');
  EXPECT_EQ(
      error_of([&] { decode_png(mid, "mid.png"); }),
      "mid.png: header claims 4000x4000, more than the file's 63 bytes can hold (truncated or corrupt PNG)");
  // A header that fits its file still gets to the decoder, which then finds the data missing.
  const std::string small = png_header(4, 4, 8, 6);
  const std::string what = error_of([&] { decode_png(small, "small.png"); });
  EXPECT_EQ(what.rfind("small.png: ", 0), 0u) << what;
  EXPECT_EQ(what.find("can hold"), std::string::npos) << what;
}

TEST(HostilePng, NotARegularFile) {
  test::ScratchDir dir("png");
  ASSERT_EQ(::mkfifo((dir.path() / "p.png").c_str(), 0600), 0);
  EXPECT_EQ(error_of([&] { load_png(dir.path() / "p.png"); }),
            (dir.path() / "p.png").string() + ": is not a regular file");
}

}  // namespace
}  // namespace qs::assets
