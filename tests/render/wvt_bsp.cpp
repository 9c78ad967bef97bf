#include "wvt_bsp.h"

#include "../bspfile/bsp_builders.h"

namespace p9::test {

std::vector<std::byte> WvtDisplacementBsp(float alpha_step) {
  BspBuilder b;
  const int texinfo = b.AddTexinfo("test/blend", 2, 2, {0, 1.0f / 32, 0, 0}, {0, 0, -1.0f / 32, 0});
  // Clockwise seen from the front (-x: right is -y): bottom left, top left, top right, bottom right.
  const int face = b.AddFace({{64, 64, -64}, {64, 64, 64}, {64, -64, 64}, {64, -64, -64}}, {1, 0, 0}, 64, 1, texinfo);
  BspDispInfo disp;
  disp.start_position = {64, 64, 64};
  disp.power = 2;
  disp.map_face = static_cast<std::uint16_t>(face);
  b.file.dispinfo.push_back(disp);
  b.file.faces[static_cast<std::size_t>(face)].dispinfo = 0;
  for (int r = 0; r < 5; ++r)
    for (int c = 0; c < 5; ++c) b.file.disp_verts.push_back({{-1, 0, 0}, 0.0f, alpha_step * static_cast<float>(r + c)});
  b.file.disp_tris.resize(32);
  b.file.entities.push_back({{{"classname", "worldspawn"}}});
  return WriteBsp(b.Finish());
}

}  // namespace p9::test
