// qs_golden: runs golden-image cases through the real `quatskull render --validate` and compares the
// result with the reviewed golden for the current driver key. CTest runs `qs_golden run` (never
// writes goldens); the rebaseline_goldens target runs `qs_golden rebaseline` (writes them for the
// current driver key only). `montage` tiles PNGs into one (docs/strip.png).
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "assets/image.h"
#include "assets/load_mesh.h"
#include "assets/skull_txt.h"
#include "compare.h"

namespace fs = std::filesystem;
using namespace qs;

namespace {

struct Case {
  // model: "default", "skull.txt", a file in assets/models or a test file under tests/ (e.g.
  // tests/gltf/data/hier.glb, a node tree)
  std::string name, time, size, msaa, model;
  std::string compare;    // optional column "compare=LIST": render --compare LIST
  std::string skin;       // optional column "skin=lbs|dqs": render --skin; "skin=compare": --compare-skin
  std::string animation;  // optional column "animation=NAME": render --animation (a glTF model's)
};

std::vector<Case> read_cases(const fs::path& file) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error(file.string() + ": cannot open");
  std::vector<Case> out;
  std::string line;
  int n = 0;
  while (std::getline(in, line)) {
    ++n;
    if (line.empty() || line[0] == '#') continue;
    std::istringstream ls(line);
    Case c;
    if (!(ls >> c.name >> c.time >> c.size >> c.msaa >> c.model))
      throw std::runtime_error(file.string() + ":" + std::to_string(n) +
                               ": expected NAME TIME WxH MSAA MODEL [compare=METHOD,...] "
                               "[skin=lbs|dqs|compare] [animation=NAME]");
    std::string extra;
    while (ls >> extra && extra[0] != '#') {
      if (extra.rfind("compare=", 0) == 0)
        c.compare = extra.substr(8);
      else if (extra.rfind("skin=", 0) == 0)
        c.skin = extra.substr(5);
      else if (extra.rfind("animation=", 0) == 0)
        c.animation = extra.substr(10);
      else
        throw std::runtime_error(
            file.string() + ":" + std::to_string(n) + ": unknown column '" + extra +
            "' (expected compare=METHOD,..., skin=lbs|dqs|compare, animation=NAME or a # comment)");
    }
    out.push_back(c);
  }
  return out;
}

std::string quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

std::string driver_key(const std::string& exe) {
  FILE* p = popen((quote(exe) + " render --print-driver-key").c_str(), "r");
  if (!p) throw std::runtime_error("cannot run " + exe);
  char buf[256] = {};
  const bool got = std::fgets(buf, sizeof buf, p) != nullptr;
  const int rc = pclose(p);
  std::string key = got ? buf : "";
  while (!key.empty() && (key.back() == '\n' || key.back() == '\r')) key.pop_back();
  if (rc != 0 || key.empty())
    throw std::runtime_error("quatskull render --print-driver-key failed (exit " + std::to_string(rc) + ")");
  return key;
}

struct Paths {
  std::string exe;
  fs::path cases, goldens, out, skull;
  std::string validate = "sync";  // render --validate=<this>: sync, or best-practices
  std::string against;            // compare with this driver key's goldens (kCrossDriverTolerance)
};

// Renders one case with --validate into dir/actual.png; throws if quatskull fails (validation
// messages make it exit 1).
fs::path render_case(const Paths& p, const Case& c, const fs::path& dir) {
  fs::create_directories(dir);
  std::string model_arg;
  if (c.model == "skull.txt") {
    // A user-style skull.txt made from the project's skull (positions, normals, indices; no UVs).
    const fs::path txt = dir / "skull.txt";
    assets::write_skull_txt(txt, assets::load_mesh(p.skull));
    model_arg = " --model " + quote(txt.string());
  } else if (c.model.rfind("tests/", 0) == 0 && c.model.find("..") == std::string::npos) {
    // A test file of the project (the skull is at assets/models/skull.glb under its root).
    const fs::path model = p.skull.parent_path().parent_path().parent_path() / c.model;
    if (!fs::exists(model))
      throw std::runtime_error("case " + c.name + ": " + model.string() + " does not exist");
    model_arg = " --model " + quote(model.string());
  } else if (c.model != "default") {
    // Another bundled model, next to the skull (e.g. the skinning demonstration rig twist_rig.glb).
    const fs::path model = p.skull.parent_path() / c.model;
    if (c.model.find('/') != std::string::npos || !fs::exists(model))
      throw std::runtime_error("case " + c.name + ": model must be 'default', 'skull.txt' or a file in " +
                               p.skull.parent_path().string());
    model_arg = " --model " + quote(model.string());
  }
  if (c.skin == "compare")
    model_arg += " --compare-skin";
  else if (!c.skin.empty())
    model_arg += " --skin " + quote(c.skin);
  if (!c.animation.empty()) model_arg += " --animation " + quote(c.animation);
  const fs::path actual = dir / "actual.png";
  const std::string compare_arg = c.compare.empty() ? "" : " --compare " + quote(c.compare);
  const std::string cmd = quote(p.exe) + " render --validate=" + p.validate + " --time " + c.time +
                          " --size " + c.size + " --msaa " + c.msaa + model_arg + compare_arg + " --out " +
                          quote(actual.string());
  std::printf("$ %s\n", cmd.c_str());
  std::fflush(stdout);
  const int rc = std::system(cmd.c_str());
  if (rc != 0)
    throw std::runtime_error("case " + c.name + ": quatskull render failed (status " + std::to_string(rc) +
                             ")");
  return actual;
}

void write_report(const fs::path& dir, const Case& c, const std::string& key, const golden::Comparison& r) {
  std::ofstream j(dir / "results.json");
  j << "{\n  \"case\": \"" << c.name << "\",\n  \"driver_key\": \"" << key << "\",\n  \"time\": " << c.time
    << ",\n  \"size\": \"" << c.size << "\",\n  \"msaa\": " << c.msaa << ",\n  \"model\": \"" << c.model
    << "\",\n  \"compare\": \"" << c.compare << "\",\n  \"pass\": " << (r.pass ? "true" : "false")
    << ",\n  \"exact\": " << (r.exact ? "true" : "false")
    << ",\n  \"same_size\": " << (r.same_size ? "true" : "false") << ",\n  \"max_delta\": [" << r.max_delta[0]
    << ", " << r.max_delta[1] << ", " << r.max_delta[2] << ", " << r.max_delta[3]
    << "],\n  \"pixels\": " << r.pixels << ",\n  \"pixels_over_1\": " << r.pixels_over_one
    << ",\n  \"pixels_over_16\": " << r.pixels_over_16 << ",\n  \"mean_delta\": " << r.mean_delta
    << ",\n  \"expected_hash\": \"" << golden::hex(r.expected_hash) << "\",\n  \"actual_hash\": \""
    << golden::hex(r.actual_hash) << "\"\n}\n";
  if (r.pass) return;
  std::ofstream h(dir / "index.html");
  h << "<!doctype html><html><head><meta charset=utf-8><title>golden " << c.name << "</title>"
    << "<style>body{font-family:sans-serif}figure{display:inline-block;margin:4px}img{image-rendering:"
       "pixelated}"
    << "</style></head><body><h1>" << c.name << ": " << (r.pass ? "pass" : "FAIL") << "</h1><p>driver " << key
    << ", t = " << c.time << ", " << c.size << ", msaa " << c.msaa << ", model " << c.model
    << (c.compare.empty() ? "" : ", compare " + c.compare)
    << "<br>max |&Delta;| per channel (RGBA): " << r.max_delta[0] << " " << r.max_delta[1] << " "
    << r.max_delta[2] << " " << r.max_delta[3] << "; pixels off by more than 1: " << r.pixels_over_one
    << " of " << r.pixels << " (budget 0.1%)</p>"
    << "<figure><img src=expected.png><figcaption>expected</figcaption></figure>"
    << "<figure><img src=actual.png><figcaption>actual</figcaption></figure>"
    << "<figure><img src=diff.png><figcaption>diff (yellow 1, orange 2, red &gt;2)</figcaption></figure>"
    << "</body></html>\n";
}

int run_case(const Paths& p, const std::string& name) {
  Case c;
  bool found = false;
  for (const Case& k : read_cases(p.cases))
    if (k.name == name) c = k, found = true;
  if (!found) throw std::runtime_error(p.cases.string() + ": no case named " + name);
  const std::string key = p.against.empty() ? driver_key(p.exe) : p.against;
  const fs::path expected = p.goldens / key / (c.name + ".png");
  if (!fs::exists(expected)) {
    std::fprintf(stderr,
                 "FAIL %s: no golden for driver key '%s' (%s). Create them with\n"
                 "  cmake --build <build-dir> --target rebaseline_goldens\n"
                 "then look at every image in tests/golden/%s/ before committing it.\n",
                 c.name.c_str(), key.c_str(), expected.string().c_str(), key.c_str());
    return 1;
  }
  const fs::path dir = p.out / key / c.name;
  const fs::path actual_file = render_case(p, c, dir);
  const assets::Image want = assets::load_png(expected), got = assets::load_png(actual_file);
  const golden::Comparison r =
      golden::compare(want, got, p.against.empty() ? golden::Tolerance{} : golden::kCrossDriverTolerance);
  if (!r.pass) {
    assets::save_png(dir / "expected.png", want);
    if (r.same_size) assets::save_png(dir / "diff.png", golden::diff_image(want, got));
  }
  write_report(dir, c, key, r);
  std::printf("%s %s: %s (max delta %d/%d/%d/%d, %llu of %llu px off by >1, %llu by >16, mean %.3f)%s\n",
              r.pass ? "PASS" : "FAIL", c.name.c_str(),
              r.exact       ? "exact"
              : r.same_size ? "within tolerance"
                            : "size differs",
              r.max_delta[0], r.max_delta[1], r.max_delta[2], r.max_delta[3],
              static_cast<unsigned long long>(r.pixels_over_one), static_cast<unsigned long long>(r.pixels),
              static_cast<unsigned long long>(r.pixels_over_16), r.mean_delta,
              r.pass ? "" : ("\n  report: " + (dir / "index.html").string()).c_str());
  if (!r.pass && !r.exact && r.same_size)
    std::printf(p.against.empty() ? "  (the pass criterion is: all deltas <= 2 and <= 0.1%% of px > 1)\n"
                                  : "  (the cross-driver criterion is: <= 2%% of px > 16 and mean <= 2.0)\n");
  return r.pass ? 0 : 1;
}

int rebaseline(const Paths& p) {
  const std::string key = driver_key(p.exe);
  const fs::path dir = p.goldens / key;
  fs::create_directories(dir);
  std::ofstream manifest(dir / "manifest.txt");
  manifest << "# goldens for driver key " << key << ": case  fnv1a64(width, height, RGBA)\n";
  for (const Case& c : read_cases(p.cases)) {
    const fs::path actual = render_case(p, c, p.out / key / c.name);
    const assets::Image img = assets::load_png(actual);
    assets::save_png(dir / (c.name + ".png"), img);
    manifest << c.name << " " << golden::hex(golden::image_hash(img)) << "\n";
    std::printf("wrote %s\n", (dir / (c.name + ".png")).string().c_str());
  }
  std::printf("review every image in %s before committing it\n", dir.string().c_str());
  return 0;
}

int montage(const std::vector<std::string>& inputs, const std::string& out, unsigned columns) {
  std::vector<assets::Image> ims;
  for (const std::string& f : inputs) ims.push_back(assets::load_png(f));
  if (ims.empty()) throw std::runtime_error("montage: no inputs");
  const unsigned w = ims[0].width, h = ims[0].height, gap = 4;
  const unsigned cols = std::min<unsigned>(columns, static_cast<unsigned>(ims.size()));
  const unsigned rows = static_cast<unsigned>((ims.size() + cols - 1) / cols);
  assets::Image m{cols * w + (cols + 1) * gap, rows * h + (rows + 1) * gap, {}};
  m.rgba.assign(std::size_t(m.width) * m.height * 4, 255);
  for (std::size_t i = 0; i < ims.size(); ++i) {
    if (ims[i].width != w || ims[i].height != h)
      throw std::runtime_error("montage: " + inputs[i] + ": size differs");
    const unsigned x0 = gap + unsigned(i % cols) * (w + gap), y0 = gap + unsigned(i / cols) * (h + gap);
    for (unsigned y = 0; y < h; ++y)
      std::copy_n(&ims[i].rgba[std::size_t(y) * w * 4], w * 4,
                  &m.rgba[(std::size_t(y0 + y) * m.width + x0) * 4]);
  }
  assets::save_png(out, m);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"golden-image cases for quatskull render"};
  app.require_subcommand(1);
  Paths p;
  std::string name;
  auto add_paths = [&](CLI::App* s) {
    s->add_option("--quatskull", p.exe, "quatskull executable")->required();
    s->add_option("--cases", p.cases, "cases file")->required();
    s->add_option("--goldens", p.goldens, "golden root (tests/golden)")->required();
    s->add_option("--out", p.out, "output root under the build directory")->required();
    s->add_option("--skull", p.skull, "the project's skull (for skull.txt cases)")->required();
  };
  CLI::App* run = app.add_subcommand("run", "render one case and compare it with its golden");
  add_paths(run);
  run->add_option("--case", name, "case name")->required();
  run->add_option("--validate", p.validate, "render --validate=MODE: sync (default) or best-practices")
      ->check(CLI::IsMember({"sync", "best-practices"}));
  run->add_option("--against", p.against,
                  "compare with this driver key's goldens (e.g. lvp-mesa22.3.6-llvm15) within the "
                  "cross-driver tolerance (compare.h), for a render on another driver");
  CLI::App* reb = app.add_subcommand("rebaseline", "render every case and write goldens for this driver key");
  add_paths(reb);
  CLI::App* mon = app.add_subcommand("montage", "tile same-size PNGs into one");
  std::vector<std::string> inputs;
  std::string out;
  unsigned columns = 9;
  mon->add_option("inputs", inputs)->required();
  mon->add_option("--out", out)->required();
  mon->add_option("--columns", columns);
  CLI11_PARSE(app, argc, argv);
  try {
    if (run->parsed()) return run_case(p, name);
    if (reb->parsed()) return rebaseline(p);
    return montage(inputs, out, columns);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "qs_golden: %s\n", e.what());
    return 1;
  }
}
