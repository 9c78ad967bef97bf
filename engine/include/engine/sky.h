// The 2D skybox: worldspawn's "skyname" names six materials, skybox/<name>{rt,lf,bk,ft,up,dn},
// drawn around the eye before anything else (Source: R_LoadNamedSkys and R_DrawSkyBox in the
// engine's gl_warp.cpp; docs/entities.md "Sky").
#pragma once

#include <array>
#include <memory>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "materialsystem/imaterialsystem.h"
#include "tier1/diagnostic.h"
#include "vmf/vmf.h"

namespace p9 {

// One face: the world direction of its centre, and the world directions of its texture's +u
// (column 0 -> last) and of "up" in the image (the last row -> row 0). gl_warp.cpp's st_to_vec and
// skytexorder give these (noclip.website's SkyboxRenderer builds the same planes): rt is +X, lf -X,
// bk +Y, ft -Y, up +Z, dn -Z; each side face is upright seen from inside, and up/dn have their image
// top toward -X and +X, i.e. upright when looking up (down) while facing +X.
struct SkyFace {
  std::string_view suffix;
  glm::vec3 normal, u, up;
};
inline constexpr std::array<SkyFace, 6> kSkyFaces = {{
    {"rt", {1, 0, 0}, {0, -1, 0}, {0, 0, 1}},
    {"lf", {-1, 0, 0}, {0, 1, 0}, {0, 0, 1}},
    {"bk", {0, 1, 0}, {1, 0, 0}, {0, 0, 1}},
    {"ft", {0, -1, 0}, {-1, 0, 0}, {0, 0, 1}},
    {"up", {0, 0, 1}, {0, -1, 0}, {-1, 0, 0}},
    {"dn", {0, 0, -1}, {0, -1, 0}, {1, 0, 0}},
}};

struct SkyVertex {
  glm::vec3 position;  // on the cube of half-size 1 around the origin
  glm::vec2 uv;        // texture origin at the top-left
};
// A face's quad as MakeSkyVec makes it: (s, t) = (-1,-1), (-1,1), (1,1), (1,-1) at
// normal + s u + t up, uv ((s + 1) / 2, 1 - (t + 1) / 2); clockwise seen from the centre.
std::array<SkyVertex, 4> SkyFaceQuad(int face);

// Half the far plane's distance encoded in a view-projection (rows, world -> D3D clip, as
// camera.h's ViewProjection makes it): the size the sky cube is drawn at. Source uses
// zFar / sqrt(3), which puts the corners on the far plane; half keeps them inside it in float.
// 16384 (half of Camera's default far plane) when the rows are not such a projection.
float SkyDistance(const std::array<float, 16>& view_projection);

class SkyBox {
 public:
  // The sky of worldspawn's "skyname" (none: nullptr, silently). This renderer is HDR, so the
  // "<name>_hdr" faces are used when all six exist, else "<name>"'s. A missing face is one warning
  // naming its material, and nullptr: the sky is not drawn (black, the view's clear colour).
  [[nodiscard]] static std::unique_ptr<SkyBox> Load(const VmfMap& map, IMaterialSystem& materials, IShaderAPI& api, Diagnostics& diagnostics);
  ~SkyBox();
  SkyBox(const SkyBox&) = delete;
  SkyBox& operator=(const SkyBox&) = delete;

  const std::string& Name() const { return name_; }
  // Draws the six faces around view.eye_position (the view state must already be set). Appends
  // (material, shader) per device draw to `drawn` when given.
  void Draw(IMaterialSystem& materials, const MaterialViewState& view, std::vector<std::pair<std::string, std::string>>* drawn) const;

 private:
  SkyBox() = default;
  std::string name_;
  std::array<IMaterial*, 6> faces_{};
  std::array<MeshHandle, 6> meshes_{};
};

}  // namespace p9
