#include "app/core/skin_player.h"

#include <algorithm>
#include <utility>

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <glm/matrix.hpp>

#include <glm/ext/matrix_transform.hpp>

#include "anim/playback.h"

namespace qs::app {

glm::mat4 fit_into_box(const assets::Bounds& model, const assets::Bounds& target) {
  const glm::vec3 ms = model.max - model.min, ts = target.max - target.min;
  const float longest = std::max({ms.x, ms.y, ms.z});
  const float scale = longest > 0.0f ? std::max({ts.x, ts.y, ts.z}) / longest : 1.0f;
  const glm::vec3 mc = 0.5f * (model.min + model.max), tc = 0.5f * (target.min + target.max);
  // T(target centre) · S(scale) · T(−model centre)
  return glm::translate(glm::scale(glm::translate(glm::mat4(1.0f), tc), glm::vec3(scale)), -mc);
}

glm::mat4 book_placement(const assets::Bounds& model, const assets::Bounds& target) {
  // fit_into_box(model, target) · M · T(mc) · M · T(−mc) with M = diag(−1, 1, 1): mirrored about the
  // box centre mc, then fitted (M keeps the box's size and centre).
  const glm::vec3 mc = 0.5f * (model.min + model.max);
  const glm::mat4 about_centre =
      glm::translate(glm::scale(glm::translate(glm::mat4(1.0f), mc), glm::vec3(-1.0f, 1.0f, 1.0f)), -mc);
  return fit_into_box(model, target) * about_centre;
}

bool wind_for_world(const glm::mat4& world, assets::Mesh& mesh) {
  if (!(glm::determinant(glm::mat3(world)) < 0.0f) || mesh.normals.size() != mesh.positions.size())
    return false;
  double along = 0.0;  // Σ cross(b − a, c − a) · (na + nb + nc): > 0 when wound as mesh.h says
  std::vector<std::uint32_t>& ix = mesh.indices;
  for (std::size_t t = 0; t + 2 < ix.size(); t += 3) {
    const glm::vec3 a = mesh.positions[ix[t]], b = mesh.positions[ix[t + 1]], c = mesh.positions[ix[t + 2]];
    const glm::vec3 n = mesh.normals[ix[t]] + mesh.normals[ix[t + 1]] + mesh.normals[ix[t + 2]];
    along += double(glm::dot(glm::cross(b - a, c - a), n));
  }
  if (!(along > 0.0)) return false;
  for (std::size_t t = 0; t + 2 < ix.size(); t += 3) std::swap(ix[t + 1], ix[t + 2]);
  return true;
}

SkinPlayer::SkinPlayer(const assets::SkinnedModel& model)
    : skeleton_(model.skeleton),
      skin_(model.skin),
      animation_(model.animations.empty() ? anim::SkeletalAnimation{} : model.animations.front()),
      locals_(skeleton_.size()),
      world_(skeleton_.size()),
      palette_(skin_.size()),
      cursors_(skeleton_.size(), std::array<std::size_t, 3>{}) {}

std::span<const glm::mat4> SkinPlayer::palette(float t) {
  const float start = animation_.start_time(), end = animation_.end_time();
  const float local = end > start ? anim::wrap_time(t, start, end, true) : start;
  anim::sample_locals(skeleton_, animation_, local, locals_, cursors_);
  anim::compose_world(skeleton_, locals_, world_);
  anim::skin_palette(skin_, world_, palette_);
  return palette_;
}

render::Scene make_skinned_scene(const assets::SkinnedModel& model, const assets::Bounds& skull) {
  render::Scene s = render::make_quat_demo_scene(model.mesh);
  for (render::RenderItem& it : s.items) {
    if (!it.animated) continue;
    it.world = model.book_placement ? book_placement(model.mesh.bounds, skull)
                                    : fit_into_box(model.mesh.bounds, skull);
    wind_for_world(it.world, s.meshes[it.mesh]);
    s.skin = render::SceneSkin{it.mesh, model.influences, static_cast<std::uint32_t>(model.skin.size())};
  }
  return s;
}

}  // namespace qs::app
