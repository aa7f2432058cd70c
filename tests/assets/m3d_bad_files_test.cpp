// The .m3d bad-file corpus: each case edits the project's three-bone file one way and expects a
// refusal that names the file, the line and what was expected — never a crash, a hang or a huge
// allocation (counts are checked against the bytes left before anything is reserved).
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "assets/m3d_loader.h"
#include "support/errors.h"

namespace qs::assets {
namespace {

std::string good() {
  std::ifstream in(std::string(QS_SOURCE_DIR) + "/tests/data/m3d/three_bone.m3d", std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string edit(std::string text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return at == std::string::npos ? text : text.replace(at, from.size(), to);
}

std::string refusal(const std::string& text) {
  return test::error_of<LoadError>([&] { parse_m3d(text, "bad.m3d"); });
}

struct Case {
  const char* name;
  std::string from, to;
  const char* expected;  // the whole message
};

TEST(M3dBadFiles, EachIsRefusedWithFileLineAndExpectation) {
  const Case cases[] = {
      {"parent not before child", "ParentIndexOfBone2: 1", "ParentIndexOfBone2: 2",
       "bad.m3d: line 62: ParentIndexOfBone2: 2: expected a parent index in 0..1 (each parent precedes "
       "its child; only bone 0 is a root)"},
      {"parent out of range", "ParentIndexOfBone1: 0", "ParentIndexOfBone1: 7",
       "bad.m3d: line 61: ParentIndexOfBone1: 7: expected a parent index in 0..0 (each parent precedes "
       "its child; only bone 0 is a root)"},
      {"second root", "ParentIndexOfBone1: 0", "ParentIndexOfBone1: -1",
       "bad.m3d: line 61: ParentIndexOfBone1: -1: expected a parent index in 0..0 (each parent "
       "precedes its child; only bone 0 is a root)"},
      {"root with a parent", "ParentIndexOfBone0: -1", "ParentIndexOfBone0: 0",
       "bad.m3d: line 60: ParentIndexOfBone0: 0: bone 0 is the root, expected -1"},
      {"a billion bones", "#Bones 3", "#Bones 1000000000",
       "bad.m3d: line 5: #Bones 1000000000: at most 1024 bones are supported"},
      {"vertex count lies", "#Vertices 4", "#Vertices 4000000",
       "bad.m3d: line 3: #Vertices 4000000 is more than the rest of the file can hold (1952 bytes, at "
       "least 60 per entry)"},
      {"fewer vertices than said", "#Vertices 4", "#Vertices 5",
       "bad.m3d: line 50: expected 'Position:' (vertex 4), found "
       "'***************Triangles****************'"},
      {"triangle count lies", "#Triangles 2", "#Triangles 3",
       "bad.m3d: line 54: expected a non-negative integer for triangle 2, found "
       "'***************BoneOffsets**************'"},
      {"NaN position", "Position: 1 1 0", "Position: nan 1 0",
       "bad.m3d: line 29: expected a finite number for Position: (vertex 1), found 'nan'"},
      {"negative weight", "BlendWeights: 0.5 0.5 0 0", "BlendWeights: -0.5 0.5 0 0",
       "bad.m3d: line 33: BlendWeights (vertex 1): weight -0.5 is negative; expected 0..1"},
      {"weights over 1", "BlendWeights: 0.5 0.5 0 0", "BlendWeights: 0.5 0.5 0.5 0",
       "bad.m3d: line 33: BlendWeights (vertex 1): w0 + w1 + w2 = 1.5 exceeds 1 (the fourth weight is 1 − w0 "
       "− w1 − w2)"},
      {"blend index outside the bones", "BlendIndices: 0 1 0 0", "BlendIndices: 0 9 0 0",
       "bad.m3d: line 34: BlendIndices (vertex 1): bone 9 has weight but #Bones is 3"},
      {"triangle index outside", "0 2 3\n", "0 2 4\n",
       "bad.m3d: line 52: triangle 1 uses vertex 4 but #Vertices is 4"},
      {"subset outside", "VertexCount: 4 FaceStart", "VertexCount: 5 FaceStart",
       "bad.m3d: line 19: subset 0: vertices 0 + 5 go past #Vertices 4"},
      {"singular offset", "BoneOffset1 1 0 0 0 0 1 0 0", "BoneOffset1 1 0 0 0 0 0 0 0",
       "bad.m3d: line 56: BoneOffset1: the matrix is not invertible (determinant 0); expected a bone's "
       "inverse bind transform"},
      {"misspelt label", "Tex-Coords: 1 1", "TexCoords: 1 1",
       "bad.m3d: line 32: expected 'Tex-Coords:' (vertex 1), found 'TexCoords:'"},
      {"keys not increasing", "Time: 1 Pos: 2 0 0", "Time: 0 Pos: 2 0 0",
       "bad.m3d: line 70: AnimationClip Take1 Bone0: keyframes[1].time: must be greater than "
       "keyframes[0].time (0 <= 0)"},
      {"key count lies", "Bone0 #Keyframes: 2", "Bone0 #Keyframes: 99999",
       "bad.m3d: line 67: Bone0 #Keyframes 99999 is more than the rest of the file can hold (641 "
       "bytes, at least 46 per entry)"},
      {"zero keys", "Bone0 #Keyframes: 2", "Bone0 #Keyframes: 0",
       "bad.m3d: line 67: Bone0 #Keyframes: 0: expected at least one key (the book's sampler reads the "
       "first)"},
      {"zero rotation", "Quat: 0 0 0.70710678 0.70710678", "Quat: 0 0 0 0",
       "bad.m3d: line 76: AnimationClip Take1 Bone1: keyframes[1].rotation: must be a non-zero finite "
       "quaternion"},
      {"zero scale", "Scale: 2 2 2", "Scale: 2 0 2",
       "bad.m3d: line 82: AnimationClip Take1 Bone2: keyframes[1].scale: every component must be "
       "finite and greater than 0"},
      {"clip count lies", "#AnimationClips 2", "#AnimationClips 3",
       "bad.m3d: line 64: #AnimationClips 3 is more than the rest of the file can hold (684 bytes, at "
       "least 230 per entry)"},
      {"wrong section", "***************BoneHierarchy*****************", "***BoneHierarchies***",
       "bad.m3d: line 59: expected the section line '***BoneHierarchy***', found "
       "'***BoneHierarchies***'"},
      {"trailing text", "AnimationClip Still", "AnimationClip Still",  // replaced below (appended)
       "bad.m3d: line 103: unexpected 'junk' after the last section"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    std::string text = edit(good(), c.from, c.to);
    if (std::string(c.name) == "trailing text") text += "junk\n";
    EXPECT_EQ(refusal(text), c.expected);
  }
}

TEST(M3dBadFiles, EveryTruncationIsRefusedCleanly) {
  const std::string text = good();
  for (std::size_t n = 0; n < text.size(); n += 7) {
    const std::string cut = text.substr(0, n);
    const std::string e = refusal(cut);
    EXPECT_EQ(e.rfind("bad.m3d: ", 0), 0u) << n << ": " << e;
  }
}

TEST(M3dBadFiles, MissingClipOrBoneIsRefused) {
  const std::string text = good();
  // The second clip left out: too few bytes left for two clips of three bones.
  EXPECT_EQ(
      refusal(text.substr(0, text.find("AnimationClip Still"))),
      "bad.m3d: line 64: #AnimationClips 2 is more than the rest of the file can hold (415 bytes, at least "
      "230 per entry)");
  // Its last bone left out (the sizes still fit): the reader finds the clip's end instead.
  const std::size_t bone2 = text.rfind("\tBone2");
  EXPECT_EQ(refusal(text.substr(0, bone2) + "}\n"),
            "bad.m3d: line 98: expected 'Bone2' (clip Still: one block per bone, in bone order), found '}'");
}

// Many clips of many one-key bones: each block costs ~1 KiB in memory for ~74 bytes of file, so the
// blocks are limited to 6x the file (1 MiB for a small one) before any is read.
TEST(M3dBadFiles, TooManyBoneBlocksForTheFileAreRefused) {
  const int bones = 1024, clips = 2;
  std::string t =
      "***m3d-File-Header***\n#Materials 0\n#Vertices 3\n#Triangles 1\n#Bones 1024\n#AnimationClips 2\n"
      "***Materials***\n***SubsetTable***\n***Vertices***\n";
  for (const char* p : {"0 0 0", "1 0 0", "0 1 0"})
    t += std::string("Position: ") + p + "\nTangent: 1 0 0 1\nNormal: 0 0 -1\nTex-Coords: 0 0\n" +
         "BlendWeights: 1 0 0 0\nBlendIndices: 0 0 0 0\n";
  t += "***Triangles***\n0 1 2\n***BoneOffsets***\n";
  for (int b = 0; b < bones; ++b)
    t += "BoneOffset" + std::to_string(b) + " 1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1\n";
  t += "***BoneHierarchy***\n";
  for (int b = 0; b < bones; ++b)
    t += "ParentIndexOfBone" + std::to_string(b) + ": " + std::to_string(b - 1) + "\n";
  t += "***AnimationClips***\n";
  for (int c = 0; c < clips; ++c) {
    t += "AnimationClip c" + std::to_string(c) + "\n{\n";
    for (int b = 0; b < bones; ++b)
      t += "Bone" + std::to_string(b) +
           " #Keyframes: 1\n{\nTime: 0 Pos: 0 0 0 Scale: 1 1 1 Quat: 0 0 0 1\n}\n";
    t += "}\n";
  }
  EXPECT_EQ(
      refusal(t),
      "bad.m3d: line 2080: #AnimationClips 2 of 1024 bones: 2048 bone blocks would take more "
      "memory than a file of " +
          std::to_string(t.size()) +
          " bytes may (at most 1296 blocks: about 1 KiB each, within 6x the file)");  // 6 · 221338 / 1024
  // One clip (1,024 blocks) is within the allowance.
  const std::size_t second = t.find("AnimationClip c1");
  std::string one = t.substr(0, second);
  one.replace(one.find("#AnimationClips 2"), 17, "#AnimationClips 1");
  EXPECT_EQ(parse_m3d(one, "ok.m3d").model.animations.size(), 1u);
}

TEST(M3dBadFiles, StaticFileWithClipsIsRefused) {
  std::string text = edit(good(), "#Bones 3", "#Bones 0");
  EXPECT_EQ(refusal(text), "bad.m3d: line 6: #AnimationClips 2 with #Bones 0: clips animate bones");
}

}  // namespace
}  // namespace qs::assets
