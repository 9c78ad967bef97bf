// Cube faces come out oriented: a texel of the built cubemap, found for a direction by the D3D9/GL
// face table (implemented again here, independently of buildcubemaps), shows what a plain camera
// looking in that direction sees at its image centre.
#include "bitmap/imageio.h"
#include "render_fixture.h"

namespace p9 {
namespace {

// Face and texel for direction d by the cube face table (docs/architecture.md, Conventions).
void Lookup(const glm::dvec3& d, int size, int& face, int& x, int& y) {
  const glm::dvec3 a = glm::abs(d);
  double sc = 0, tc = 0, ma = 0;
  if (a.x >= a.y && a.x >= a.z) {
    face = d.x > 0 ? 0 : 1, ma = a.x, sc = d.x > 0 ? -d.z : d.z, tc = -d.y;
  } else if (a.y >= a.z) {
    face = d.y > 0 ? 2 : 3, ma = a.y, sc = d.x, tc = d.y > 0 ? d.z : -d.z;
  } else {
    face = d.z > 0 ? 4 : 5, ma = a.z, sc = d.z > 0 ? d.x : -d.x, tc = -d.y;
  }
  x = std::clamp(static_cast<int>((sc / ma + 1) * 0.5 * size), 0, size - 1);
  y = std::clamp(static_cast<int>((tc / ma + 1) * 0.5 * size), 0, size - 1);
}

// The direction through the centre of texel (x, y) of `face`, by the same table.
glm::dvec3 TexelDirection(int face, int x, int y, int size) {
  const double s = (2.0 * x + 1) / size - 1, t = (2.0 * y + 1) / size - 1;
  const glm::dvec3 forward[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  const glm::dvec3 right[6] = {{0, 0, -1}, {0, 0, 1}, {1, 0, 0}, {1, 0, 0}, {1, 0, 0}, {-1, 0, 0}};
  const glm::dvec3 down[6] = {{0, -1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}, {0, -1, 0}, {0, -1, 0}};
  return forward[face] + s * right[face] + t * down[face];
}

// Camera angles (pitch, yaw) looking along d.
glm::dvec3 AnglesFor(const glm::dvec3& d) {
  const double yaw = std::atan2(d.y, d.x) * 180 / 3.14159265358979;
  const double pitch = -std::atan2(d.z, std::hypot(d.x, d.y)) * 180 / 3.14159265358979;
  return {pitch, yaw, 0};
}

TEST(CubemapFaces, EveryDirectionShowsWhatACameraLookingThereSees) {
  auto renderer = test::OpenScene("box_room");
  ASSERT_NE(renderer, nullptr);
  const LoadedCubemap& sample = renderer->GetScene().Compiled().cubemaps.at(0);
  Image strip;
  ASSERT_EQ(ReadImageFile((renderer->CompiledDir() / "cubemaps" / (sample.vpd.name + ".exr")).string(), strip), "");
  const int n = strip.width;
  ASSERT_EQ(strip.height, 6 * n);
  // Face centres and off-centre directions (the letters and stripes make each one distinct).
  const glm::dvec3 directions[] = {{1, 0, 0},     {-1, 0, 0},      {0, 1, 0},       {0, -1, 0},       {0.3, 0.2, 1},
                                   {0.2, 0.3, -1}, {1, 0.45, 0.3}, {-1, -0.4, 0.35}, {0.4, 1, -0.3},   {-0.35, -1, 0.4}};
  int compared = 0;
  for (const glm::dvec3& d : directions) {
    int face = 0, x = 0, y = 0;
    Lookup(d, n, face, x, y);
    const float* texel = strip.At(x, face * n + y);
    // A camera whose centre pixel looks through that texel's centre, with the face's pixel size
    // (so both pick the same texture mip levels).
    Camera camera;
    camera.origin = sample.vpd.origin;
    camera.angles = AnglesFor(TexelDirection(face, x, y, n));
    camera.width = camera.height = 33;
    camera.z_near = 1;
    camera.fov_x_degrees = 2 * std::atan(33.0 / n) * 180 / 3.14159265358979;
    const Image view = renderer->Render(camera, std::nullopt, false).image;
    const float* centre = view.At(16, 16);
    for (int c = 0; c < 3; ++c)
      EXPECT_NEAR(texel[c], centre[c], 0.04f) << "direction (" << d.x << " " << d.y << " " << d.z << ") face " << face << " texel " << x << ","
                                              << y << " channel " << c;
    ++compared;
  }
  EXPECT_EQ(compared, 10);
}

}  // namespace
}  // namespace p9
