// Luna's QuatDemo scene as plain data (meshes, materials, render items, lights, camera). No Vulkan.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "assets/mesh.h"
#include "assets/skinned_model.h"

namespace qs::render {

// Textures by name; the renderer loads assets/textures/<name>.png or makes a stand-in.
// "white" is a built-in 1x1 white texture (the skull is untextured in the book).
struct Material {
  std::string name;
  glm::vec4 albedo{1.0f};
  glm::vec3 fresnel_r0{0.01f};
  float roughness = 0.5f;
  std::uint32_t texture = 0;  // index into Scene::textures
  glm::mat4 transform{1.0f};  // uv transform applied after the object's
};

struct RenderItem {
  std::uint32_t mesh = 0;
  std::uint32_t material = 0;
  // An animated item's placement in its own model space, under the animation's matrix (identity for
  // the skull; a skinned stand-in's fit into the skull's box): world = FrameInput's matrix x world.
  glm::mat4 world{1.0f};
  glm::mat4 tex_transform{1.0f};
  bool animated = false;  // the skull: world comes from the animation every frame
};

struct DirectionalLight {
  glm::vec3 strength{0.0f};
  glm::vec3 direction{0.0f, -1.0f, 0.0f};  // the direction light travels
};

struct Camera {
  glm::vec3 eye{0.0f, 2.0f, -15.0f};
  glm::vec3 look{0.0f, 0.0f, 1.0f};  // unit forward
  glm::vec3 up{0.0f, 1.0f, 0.0f};
  float fov_y = 0.25f * 3.14159265358979323846f;  // 45 degrees, radians
  float near_z = 1.0f, far_z = 1000.0f;
};

// How the vertex shader skins a skinned mesh (issue 22, docs/skinning.md): linear blend of the palette
// matrices, or dual quaternions (Kavan et al. 2007) with anim/skinning.h's LBS fallback for scaled joints.
enum class SkinMode { kLbs, kDqs };

// A skinned mesh: meshes[mesh] is the bind pose, deformed each frame by FrameInput::palette (the skin's
// joint matrices, world x inverse bind, in the mesh's own space) before the item's world matrix places it.
struct SceneSkin {
  std::uint32_t mesh = 0;
  assets::Influences influences;  // one per vertex of meshes[mesh]; joints index the palette
  std::uint32_t joints = 0;       // the palette's size: every influence's joint is below it
};

struct Scene {
  std::vector<assets::Mesh> meshes;
  std::vector<std::string> textures;
  std::vector<Material> materials;
  std::vector<RenderItem> items;
  glm::vec4 ambient{0.0f};
  std::array<DirectionalLight, 3> lights{};
  Camera camera;
  glm::vec4 clear_color{0.0f};
  std::optional<SceneSkin> skin;  // none: every mesh is rigid
};

// The QuatDemo scene: grid, box, 10 columns with spheres, and `skull` (its world matrix comes from the
// animation; the item is marked animated).
Scene make_quat_demo_scene(assets::Mesh skull);

// The book's conventions kept exactly: a left-handed look-at and perspective (D3D's XMMatrix*LH), as GLM
// column-vector matrices, so world +x is on the right of the image. Vulkan's clip-space y points down,
// so the projection negates y; with that mirror a front face (CCW around its outward normal) appears
// clockwise in framebuffer coordinates: pipelines use VK_FRONT_FACE_CLOCKWISE.
glm::mat4 view_matrix(const Camera& c);
glm::mat4 projection_matrix(const Camera& c, float aspect);

}  // namespace qs::render
