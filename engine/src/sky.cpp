#include "engine/sky.h"

#include <cmath>

#include <glm/geometric.hpp>

namespace p9 {
namespace {

constexpr VertexFormat_t kSkyFormat = VERTEX_POSITION | VERTEX_NORMAL | VERTEX_TEXCOORD_SIZE(0, 2);

// The six materials of `name`, or the first that is missing.
bool FindFaces(const std::string& name, IMaterialSystem& materials, std::array<IMaterial*, 6>& faces, std::string& missing) {
  for (std::size_t i = 0; i < faces.size(); ++i) {
    const std::string material = "skybox/" + name + std::string(kSkyFaces[i].suffix);
    faces[i] = materials.FindMaterial(material, TEXTURE_GROUP_SKYBOX, false);
    if (faces[i] == nullptr || faces[i]->IsErrorMaterial()) {
      missing = material;
      return false;
    }
  }
  return true;
}

}  // namespace

std::array<SkyVertex, 4> SkyFaceQuad(int face) {
  const SkyFace& f = kSkyFaces[static_cast<std::size_t>(face)];
  std::array<SkyVertex, 4> out;
  const float st[4][2] = {{-1, -1}, {-1, 1}, {1, 1}, {1, -1}};
  for (std::size_t k = 0; k < 4; ++k) {
    const float s = st[k][0], t = st[k][1];
    out[k] = {f.normal + s * f.u + t * f.up, {(s + 1) * 0.5f, 1 - (t + 1) * 0.5f}};
  }
  return out;
}

float SkyDistance(const std::array<float, 16>& m) {
  // Row 3 is (forward, -forward.eye): view depth z. Row 2 is a * row 3 + (0, 0, 0, c) with
  // a = f / (f - n) and c = -n f / (f - n), so n = -c / a and f = a n / (a - 1).
  const glm::vec3 r2(m[8], m[9], m[10]), r3(m[12], m[13], m[14]);
  const float l3 = glm::length(r3);
  constexpr float kDefault = 16384.0f;
  if (!(l3 > 0)) return kDefault;
  const float a = glm::length(r2) / l3, c = m[11] - a * m[15];
  const float n = -c / a, f = a * n / (a - 1);
  return std::isfinite(f) && f > n && n > 0 ? 0.5f * f : kDefault;
}

std::unique_ptr<SkyBox> SkyBox::Load(const VmfMap& map, IMaterialSystem& materials, IShaderAPI& api, Diagnostics& diagnostics) {
  const std::string name(map.world.GetOr("skyname", ""));
  if (name.empty()) return nullptr;
  std::unique_ptr<SkyBox> sky(new SkyBox);
  std::string missing;
  if (FindFaces(name + "_hdr", materials, sky->faces_, missing)) {
    sky->name_ = name + "_hdr";
  } else if (FindFaces(name, materials, sky->faces_, missing)) {
    sky->name_ = name;
  } else {
    diagnostics.Warning({map.file, 0, 0}, "worldspawn \"skyname\" " + QuoteForMessage(name) + ": material " + QuoteForMessage(missing) +
                                              " not found; the sky is not drawn");
    return nullptr;
  }
  for (std::size_t i = 0; i < 6; ++i) {
    sky->faces_[i]->IncrementReferenceCount();
    MeshDesc desc;
    desc.format = kSkyFormat;
    for (const SkyVertex& v : SkyFaceQuad(static_cast<int>(i))) {
      const glm::vec3 n = -kSkyFaces[i].normal;  // facing the eye
      desc.vertices.insert(desc.vertices.end(), {v.position.x, v.position.y, v.position.z, n.x, n.y, n.z, v.uv.x, v.uv.y});
    }
    desc.indices = {0, 1, 2, 0, 2, 3};
    sky->meshes_[i] = api.CreateMesh(desc);
  }
  return sky;
}

SkyBox::~SkyBox() {
  for (IMaterial* m : faces_)
    if (m != nullptr) m->DecrementReferenceCount();
}

void SkyBox::Draw(IMaterialSystem& materials, const MaterialViewState& view, std::vector<std::pair<std::string, std::string>>* drawn) const {
  // The unit cube scaled to SkyDistance and centred on the eye (MakeSkyVec adds CurrentViewOrigin).
  const float w = SkyDistance(view.view_projection);
  InstanceContext instance;
  instance.model_to_world = {w, 0, 0, view.eye_position[0], 0, w, 0, view.eye_position[1], 0, 0, w, view.eye_position[2]};
  for (std::size_t i = 0; i < 6; ++i) {
    materials.Bind(faces_[i]);
    const int passes = materials.DrawMesh(meshes_[i], kSkyFormat, &instance);
    if (drawn != nullptr)
      for (int p = 0; p < passes; ++p) drawn->emplace_back(faces_[i]->GetName(), faces_[i]->GetShaderName());
  }
}

}  // namespace p9
