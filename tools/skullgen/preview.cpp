#include "preview.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>
#include <glm/vec3.hpp>

#include "assets/image.h"

namespace qs::skullgen {
namespace {

constexpr int kSize = 320;  // output pixels per view side
constexpr int kSuper = 2;   // supersampling factor per axis

struct View {
  float yaw_deg, pitch_deg;
  float zoom = 1.0f;
  glm::vec3 center{0.0f, 3.45f, 0.0f};  // the model point in the middle of the picture
};

// The book's default three lights (direction the light travels, strength) and ambient.
struct Light {
  glm::vec3 dir;
  float strength;
};
const std::array<Light, 3> kLights{{{{0.57735f, -0.57735f, 0.57735f}, 0.6f},
                                    {{-0.57735f, -0.57735f, 0.57735f}, 0.3f},
                                    {{0.0f, -0.707f, -0.707f}, 0.15f}}};
constexpr float kAmbient = 0.25f;

// Rotates the model (not the camera), like the demo does, so the lights stay fixed to the view.
glm::vec3 turn(glm::vec3 p, const View& v) {
  const float y = glm::radians(v.yaw_deg), x = glm::radians(v.pitch_deg);
  const glm::vec3 a(p.x * std::cos(y) + p.z * std::sin(y), p.y, -p.x * std::sin(y) + p.z * std::cos(y));
  return {a.x, a.y * std::cos(x) - a.z * std::sin(x), a.y * std::sin(x) + a.z * std::cos(x)};
}

qs::assets::Image render(const TriMesh& mesh, const View& view) {
  const int n = kSize * kSuper;
  const glm::vec3 center = view.center;
  const float scale = view.zoom * static_cast<float>(n) / 10.5f;  // pixels per model unit
  std::vector<glm::vec3> sp(mesh.positions.size()), sn(mesh.normals.size());
  for (std::size_t i = 0; i < sp.size(); ++i) {
    const glm::vec3 p = turn(mesh.positions[i] - center, view);
    // The camera looks along +z with +x to the right and +y up.
    sp[i] = {0.5f * n + p.x * scale, 0.5f * n - p.y * scale, p.z};
    sn[i] = turn(mesh.normals[i], view);
  }
  std::vector<float> depth(static_cast<std::size_t>(n) * n, std::numeric_limits<float>::max());
  std::vector<glm::vec3> color(depth.size(), glm::vec3(0.69f, 0.77f, 0.87f));
  for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
    const std::uint32_t ia = mesh.indices[t], ib = mesh.indices[t + 1], ic = mesh.indices[t + 2];
    const glm::vec3 a = sp[ia], b = sp[ib], c = sp[ic];
    const float area = (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
    if (area == 0.0f) continue;
    const int x0 = std::max(0, static_cast<int>(std::floor(std::min({a.x, b.x, c.x}))));
    const int x1 = std::min(n - 1, static_cast<int>(std::ceil(std::max({a.x, b.x, c.x}))));
    const int y0 = std::max(0, static_cast<int>(std::floor(std::min({a.y, b.y, c.y}))));
    const int y1 = std::min(n - 1, static_cast<int>(std::ceil(std::max({a.y, b.y, c.y}))));
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) {
        const float px = static_cast<float>(x) + 0.5f, py = static_cast<float>(y) + 0.5f;
        const float w0 = ((b.x - px) * (c.y - py) - (b.y - py) * (c.x - px)) / area;
        const float w1 = ((c.x - px) * (a.y - py) - (c.y - py) * (a.x - px)) / area;
        const float w2 = 1.0f - w0 - w1;
        if (w0 < 0.0f || w1 < 0.0f || w2 < 0.0f) continue;
        const float z = w0 * a.z + w1 * b.z + w2 * c.z;
        const std::size_t pix = static_cast<std::size_t>(y) * n + x;
        if (z >= depth[pix]) continue;
        depth[pix] = z;
        const glm::vec3 nrm = glm::normalize(w0 * sn[ia] + w1 * sn[ib] + w2 * sn[ic]);
        float light = kAmbient;
        for (const Light& l : kLights) light += l.strength * std::max(0.0f, -glm::dot(nrm, l.dir));
        color[pix] = glm::vec3(std::min(light, 1.0f)) * glm::vec3(0.95f, 0.93f, 0.88f);
      }
  }
  qs::assets::Image img;
  img.width = img.height = kSize;
  img.rgba.resize(static_cast<std::size_t>(kSize) * kSize * 4);
  for (int y = 0; y < kSize; ++y)
    for (int x = 0; x < kSize; ++x) {
      glm::vec3 sum(0.0f);
      for (int sy = 0; sy < kSuper; ++sy)
        for (int sx = 0; sx < kSuper; ++sx)
          sum += color[static_cast<std::size_t>(y * kSuper + sy) * n + (x * kSuper + sx)];
      sum /= static_cast<float>(kSuper * kSuper);
      std::uint8_t* px = &img.rgba[(static_cast<std::size_t>(y) * kSize + x) * 4];
      for (int c = 0; c < 3; ++c) px[c] = static_cast<std::uint8_t>(std::lround(255.0f * sum[c]));
      px[3] = 255;
    }
  return img;
}

}  // namespace

void write_previews(const TriMesh& mesh, const std::filesystem::path& dir) {
  std::filesystem::create_directories(dir);
  // Yaw turns the face (which looks toward -z, i.e. at the camera) to the viewer's left.
  const qs::assets::Image front = render(mesh, {0.0f, 0.0f});
  const qs::assets::Image side = render(mesh, {90.0f, 0.0f});
  const qs::assets::Image three = render(mesh, {35.0f, -10.0f});
  qs::assets::save_png(dir / "front.png", front);
  qs::assets::save_png(dir / "side.png", side);
  qs::assets::save_png(dir / "three_quarter.png", three);
  qs::assets::save_png(dir / "top.png", render(mesh, {0.0f, -80.0f}));
  qs::assets::save_png(dir / "back.png", render(mesh, {180.0f, 0.0f}));
  qs::assets::save_png(dir / "face.png", render(mesh, {0.0f, 0.0f, 2.0f, {0.0f, 2.6f, 0.0f}}));
  qs::assets::save_png(dir / "below.png", render(mesh, {0.0f, 70.0f}));
  qs::assets::Image sheet;
  sheet.width = 3 * kSize;
  sheet.height = kSize;
  sheet.rgba.resize(static_cast<std::size_t>(sheet.width) * sheet.height * 4);
  const qs::assets::Image* parts[3] = {&front, &side, &three};
  for (int k = 0; k < 3; ++k)
    for (int y = 0; y < kSize; ++y)
      std::copy_n(
          &parts[k]->rgba[static_cast<std::size_t>(y) * kSize * 4], kSize * 4,
          &sheet.rgba[(static_cast<std::size_t>(y) * sheet.width + static_cast<std::size_t>(k) * kSize) * 4]);
  qs::assets::save_png(dir / "views.png", sheet);
}

}  // namespace qs::skullgen
