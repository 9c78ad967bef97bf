// The 2D skybox: worldspawn's "skyname" names six materials, skybox/<name>{rt,lf,bk,ft,up,dn},
// drawn around the eye before anything else (Source: R_LoadNamedSkys and R_DrawSkyBox in the
// engine's gl_warp.cpp; docs/entities.md "Sky").
#pragma once

#include <array>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "bspfile/bspfaces.h"
#include "engine/bsplighting.h"
#include "engine/bspmap.h"
#include "engine/mapsource.h"
#include "materialsystem/imaterialsystem.h"
#include "tier1/diagnostic.h"
#include "vbsp/worldmesh.h"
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

// Face `face`'s material, skybox/<name><suffix>, as R_LoadNamedSkys names it.
inline std::string SkyFaceMaterial(std::string_view name, int face) {
  return "skybox/" + std::string(name) + std::string(kSkyFaces[static_cast<std::size_t>(face)].suffix);
}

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

// ---- the 3D skybox (sky_camera; docs/entities.md "3D skybox") -------------------------------
// Source's CSkyboxView draws the map's skybox room from eye_s = origin + eye / scale with the
// main view's angles. A room point p then shows where the world point scale (p - origin) would,
// seen from the eye: that is the transform the room is drawn with here (SkyboxToWorld).
struct SkyCamera {
  glm::dvec3 origin{0.0};
  double scale = 16;  // the entity's "scale", 16 when missing or 0
  DrawOwner owner;
};
// The first sky_camera (nullopt when none; a bad "origin" or "scale" is a warning and nullopt).
[[nodiscard]] std::optional<SkyCamera> FindSkyCamera(const VmfMap& map, Diagnostics& diagnostics);

// The world faces of the 3D skybox: those LUMP_LEAFFACES lists for every leaf in the area of the
// leaf that contains `point` (the engine draws the sky view from there; areas are separated by
// areaportals and the skybox room is an area of its own). Ascending, once each. Empty with
// `problem` set when the point is outside the tree or in a solid leaf, or an index is bad.
[[nodiscard]] std::vector<int> SkyboxAreaFaces(const BspFile& file, const glm::vec3& point, std::string& problem);

// The skybox room as drawn geometry: the drawn faces among `area_faces`, batched by material, with
// each triangle's coordinates in the map's own lightmap page when `page` is given.
struct Skybox3D {
  SkyCamera camera;
  WorldMesh mesh;
  std::vector<std::array<glm::vec2, 3>> lightmap_uvs;  // per triangle; empty: the room is lit per pixel
};
Skybox3D BuildSkybox3D(const SkyCamera& camera, const std::vector<BspDrawFace>& faces, const std::vector<int>& area_faces,
                       const BspLightmapPage* page);

// Whether the sky can show anywhere: Source draws the sky only when a sky surface is in view
// (R_DrawSkyBox runs for a view whose visible surfaces include one); parallax9 has no visibility,
// so it draws the sky when the map has such a face at all. A BSP face whose texinfo has SURF_SKY
// or SURF_SKY2D; a VMF side of tools/toolsskybox or tools/toolsskybox2d (what vbsp flags so).
bool BspHasSkyFaces(const BspFile& file);
bool VmfHasSkyFaces(const VmfMap& map);

// What a compiled map says about its sky (a VMF's is read from its sides by SkyBox::Load).
struct SkySource {
  bool sky_faces = false;
  std::shared_ptr<const Skybox3D> room;  // null: no 3D skybox
};

// A compiled map's sky: BspHasSkyFaces, and the 3D skybox (FindSkyCamera, SkyboxAreaFaces,
// BuildSkybox3D, its triangles reading `page`, the world's lightmap page, when the map has one),
// null without a sky_camera or without sky faces. Problems are one warning naming the map and the
// sky_camera, and no room. LoadBspMapSource calls it with the page it built.
[[nodiscard]] std::shared_ptr<const SkySource> LoadSkySource(const BspMap& map, const VmfMap& entities, const BspLightmapPage* page,
                                                             Diagnostics& diagnostics);

// scale * (p - origin) as matrix3x4_t rows (InstanceContext::model_to_world).
std::array<float, 12> SkyboxToWorld(const glm::dvec3& origin, double scale);
// `rows` (a ViewProjection) with its far plane `scale` times as far: the sky room is drawn
// `scale` times larger, and Source's sky view keeps the far plane in room units.
std::array<float, 16> SkyboxViewProjection(const std::array<float, 16>& rows, double scale);

class SkyBox {
 public:
  // The sky of worldspawn's "skyname" and the 3D skybox room of `source` (a BSP's, LoadSkySource;
  // null for a VMF, whose sky faces are read from its sides and whose sky_camera is one warning:
  // a VMF has no leaves or areas). Nothing is loaded, and nullptr returned, when the map has no
  // sky face (the sky cannot show). The faces are
  // skybox/<name><suffix> as R_LoadNamedSkys loads them (their HDR textures are the Sky shader's
  // business). A missing face is one warning naming its material, and the 2D sky is not drawn
  // (black, the view's clear colour; Source would try sky_urb01 instead).
  // nullptr when there is neither sky.
  [[nodiscard]] static std::unique_ptr<SkyBox> Load(const VmfMap& map, std::shared_ptr<const SkySource> source, IMaterialSystem& materials,
                                                    IShaderAPI& api, Diagnostics& diagnostics);
  ~SkyBox();
  SkyBox(const SkyBox&) = delete;
  SkyBox& operator=(const SkyBox&) = delete;

  const std::string& Name() const { return name_; }
  bool HasRoom() const { return room_ != nullptr; }
  // Draws the six faces around view.eye_position (depth neither tested nor written), then the 3D
  // skybox room (SkyboxToWorld, SkyboxViewProjection, the world's `instance` for its lighting)
  // and clears depth, as Source clears it between the sky view and the world; the view state is
  // `view` again after. Appends (material, shader, owner) per device draw to `drawn` when given.
  struct Drawn {
    std::string material, shader;
    DrawOwner owner;
  };
  void Draw(const MaterialViewState& view, const InstanceContext& instance, std::vector<Drawn>* drawn) const;

 private:
  SkyBox(IMaterialSystem& materials, IShaderAPI& api) : materials_(materials), api_(api) {}
  void UploadFaces();
  void UploadRoom(std::shared_ptr<const Skybox3D> room);
  void DrawRoom(const MaterialViewState& view, const InstanceContext& instance, std::vector<Drawn>* drawn) const;
  IMaterialSystem& materials_;
  IShaderAPI& api_;
  std::string name_;  // empty: no 2D sky
  DrawOwner world_;
  std::array<IMaterial*, 6> faces_{};
  std::array<MeshHandle, 6> meshes_{};
  std::shared_ptr<const Skybox3D> room_;
  std::vector<std::pair<IMaterial*, MeshHandle>> room_batches_;
};

}  // namespace p9
