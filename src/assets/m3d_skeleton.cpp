// .m3d bone offsets, bone hierarchy and animation clips (m3d_loader.h states the rules).
#include <algorithm>
#include <charconv>
#include <cmath>
#include <string>

#include <glm/matrix.hpp>

#include "anim/clip.h"
#include "assets/m3d_tokens.h"
#include "base/format_number.h"

namespace qs::assets::m3d {
namespace {

// The least text a BoneOffset ("BoneOffset0" and 16 one-digit numbers), a ParentIndexOfBone line, a
// bone's block in a clip ("Bone0 #Keyframes: 1 {" ... "}") and a keyframe line can be.
constexpr std::size_t kMinOffsetBytes = 44;
constexpr std::size_t kMinParentBytes = 22;
constexpr std::size_t kMinBoneClipBytes = 24;
constexpr std::size_t kMinKeyBytes = 46;
// What one bone's block of a clip costs in memory besides its keys (an anim::Clip and its track
// vectors: 927 bytes measured with one key), and the most all blocks together may take: 6x the file, or
// 1 MiB for a small file. Blocks are refused beyond that before any is read, so a header asking for
// many clips of many one-key bones cannot take more than about 8x its file (measured: docs/skinning.md).
constexpr std::size_t kBoneClipMemoryBytes = 1024;
constexpr std::size_t kMinClipAllowanceBytes = std::size_t(1) << 20;

glm::mat4 read_offset(Tokens& tok, std::size_t k) {
  const std::string label = "BoneOffset" + std::to_string(k);
  tok.expect(label, "(bone offsets in bone order)");
  glm::mat4 m;
  // Row r, column c of the book's row-vector matrix is element (c, r) of the column-vector one, which
  // GLM stores at m[r][c]: the file's order is GLM's storage order of the transpose.
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) m[r][c] = tok.number(label + " row " + std::to_string(r));
  const float det = glm::determinant(m);
  if (!std::isfinite(det) || !(std::fabs(det) > 1e-12f))
    tok.fail(label + ": the matrix is not invertible (determinant " + base::shortest(det) +
             "); expected a bone's inverse bind transform");
  return m;
}

int read_parent(Tokens& tok, std::size_t k) {
  const std::string label = "ParentIndexOfBone" + std::to_string(k) + ":";
  tok.expect(label, "(the bone hierarchy in bone order)");
  const std::int64_t p = tok.integer(label);
  if (k == 0 && p != -1) tok.fail(label + " " + std::to_string(p) + ": bone 0 is the root, expected -1");
  if (k > 0 && (p < 0 || p >= static_cast<std::int64_t>(k)))
    tok.fail(label + " " + std::to_string(p) + ": expected a parent index in 0.." + std::to_string(k - 1) +
             " (each parent precedes its child; only bone 0 is a root)");
  return static_cast<int>(p);
}

anim::Keyframe read_key(Tokens& tok, const std::string& where) {
  anim::Keyframe k;
  tok.expect("Time:", where);
  k.time = tok.number(where + " Time");
  tok.expect("Pos:", where);
  for (int i = 0; i < 3; ++i) k.translation[i] = tok.number(where + " Pos");
  tok.expect("Scale:", where);
  for (int i = 0; i < 3; ++i) k.scale[i] = tok.number(where + " Scale");
  tok.expect("Quat:", where);
  k.rotation.x = tok.number(where + " Quat");
  k.rotation.y = tok.number(where + " Quat");
  k.rotation.z = tok.number(where + " Quat");
  k.rotation.w = tok.number(where + " Quat");
  return k;
}

// The line of key i when `what` starts "keyframes[i]" (Clip::build names the key so), else `fallback`.
std::size_t key_line(const std::string& what, const std::vector<std::size_t>& lines, std::size_t fallback) {
  const std::string prefix = "keyframes[";
  if (what.rfind(prefix, 0) != 0) return fallback;
  std::size_t i = 0;
  const char* begin = what.data() + prefix.size();
  const auto [end, ec] = std::from_chars(begin, what.data() + what.size(), i);
  return ec == std::errc() && end != begin && i < lines.size() ? lines[i] : fallback;
}

anim::Clip read_bone_clip(Tokens& tok, const std::string& clip, std::size_t b) {
  const std::string bone = "Bone" + std::to_string(b);
  const std::string where = "in AnimationClip " + clip + " " + bone;
  tok.expect(bone, "(clip " + clip + ": one block per bone, in bone order)");
  tok.expect("#Keyframes:", "after " + bone);
  const std::uint64_t n = tok.count(bone + " #Keyframes");
  if (n == 0)
    tok.fail(bone + " #Keyframes: 0: expected at least one key (the book's sampler reads the first)");
  tok.check_fits(n, kMinKeyBytes, bone + " #Keyframes");
  tok.expect("{", "to open " + bone + "'s keys");
  std::vector<anim::Keyframe> keys;
  std::vector<std::size_t> lines;  // each key's line, for a refusal of Clip::build that names a key
  keys.reserve(n);
  lines.reserve(n);
  for (std::uint64_t i = 0; i < n; ++i) {
    keys.push_back(read_key(tok, where));
    lines.push_back(tok.line());
  }
  tok.expect("}", "after " + std::to_string(n) + " keys of " + bone + " (more keys than #Keyframes says?)");
  try {
    return anim::Clip::build(std::move(keys), /*loop=*/true);  // the demo loops its clip
  } catch (const anim::ClipError& e) {
    tok.fail_at(key_line(e.what(), lines, tok.line()),
                "AnimationClip " + clip + " " + bone + ": " + e.what());
  }
}

}  // namespace

Bones read_bones(Tokens& tok, std::size_t count) {
  Bones b;
  tok.section("BoneOffsets");
  tok.check_fits(count, kMinOffsetBytes + kMinParentBytes, "#Bones");
  b.offsets.reserve(count);
  for (std::size_t k = 0; k < count; ++k) b.offsets.push_back(read_offset(tok, k));
  tok.section("BoneHierarchy");
  b.parents.reserve(count);
  for (std::size_t k = 0; k < count; ++k) b.parents.push_back(read_parent(tok, k));
  return b;
}

std::vector<anim::SkeletalAnimation> read_clips(Tokens& tok, std::uint64_t clips, std::size_t bones) {
  if (clips == 0 && tok.peek().empty()) return {};  // no clips: the section may be left out
  tok.section("AnimationClips");
  tok.check_fits(clips, 20 + bones * (kMinBoneClipBytes + kMinKeyBytes), "#AnimationClips");
  const std::size_t allowance = std::max(6 * tok.size(), kMinClipAllowanceBytes);
  if (clips * bones > allowance / kBoneClipMemoryBytes)
    tok.fail("#AnimationClips " + std::to_string(clips) + " of " + std::to_string(bones) +
             " bones: " + std::to_string(clips * bones) +
             " bone blocks would take more memory than a file of " + std::to_string(tok.size()) +
             " bytes may (at most " + std::to_string(allowance / kBoneClipMemoryBytes) +
             " blocks: about 1 KiB each, within 6x the file)");
  std::vector<anim::SkeletalAnimation> out;
  out.reserve(clips);
  for (std::uint64_t c = 0; c < clips; ++c) {
    tok.expect("AnimationClip", "(clip " + std::to_string(c) + " of " + std::to_string(clips) + ")");
    anim::SkeletalAnimation a;
    a.name = std::string(tok.next());
    if (a.name.empty() || a.name == "{") tok.fail("expected a clip name after 'AnimationClip'");
    tok.expect("{", "to open AnimationClip " + a.name);
    a.joints.reserve(bones);
    for (std::size_t b = 0; b < bones; ++b) a.joints.push_back(read_bone_clip(tok, a.name, b));
    tok.expect("}", "to close AnimationClip " + a.name + " after its " + std::to_string(bones) + " bones");
    out.push_back(std::move(a));
  }
  return out;
}

}  // namespace qs::assets::m3d
