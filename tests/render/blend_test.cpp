// Per-pixel blending (--blend K, docs/blending.md) on the bundled two_rooms scene, checked against
// truths that share nothing with the shaders: the weights against the documented formula
// evaluated from the room geometry by hand (the cubemaps are replaced by flat colours, so the
// parallax correction and the cube lookup drop out), the trace against the map's samples, and the
// blend combos in the archive against the engine's rule for which sets it may ask for.
#include <gtest/gtest.h>

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>

#include <algorithm>
#include <cmath>

#include "render_fixture.h"
#include "shadercompile/archive.h"
#include "stdshaders/envmapblend.h"
#include "stdshaders_blend_ps20b.inc"
#include "stdshaders_blend_ps30.inc"

namespace p9 {
namespace {

// Fills a built cube EXR with one colour, keeping its layout and attributes.
void FillCube(const std::filesystem::path& exr, float r, float g, float b) {
  OIIO::ImageBuf image(exr.string());
  ASSERT_TRUE(image.read(0, 0, true)) << image.geterror();
  const float colour[4] = {r, g, b, 1.0f};
  ASSERT_TRUE(OIIO::ImageBufAlgo::fill(image, colour));
  ASSERT_TRUE(image.write(exr.string())) << image.geterror();
}

double Clamp01(double v) { return std::clamp(v, 0.0, 1.0); }

// Inside distance of p in the box [lo, hi] (negative outside on that axis).
double Inside(const glm::dvec3& p, const glm::dvec3& lo, const glm::dvec3& hi) {
  const glm::dvec3 d = glm::min(p - lo, hi - p);
  return std::min({d.x, d.y, d.z});
}

// Distance from p to the box [lo, hi] (0 inside): how far outside a projection volume p lies, as
// the aabb correction measures it for its fade.
double Outside(const glm::dvec3& p, const glm::dvec3& lo, const glm::dvec3& hi) { return glm::length(p - glm::clamp(p, lo, hi)); }

// The two rooms' volumes (scenes/README.md), each grown by the 96-unit blend distance.
constexpr double kBlend = 96;
const glm::dvec3 kRoomALo(0, 0, 0), kRoomAHi(512, 512, 256);
const glm::dvec3 kHallLo(528, 64, 0), kHallHi(1168, 448, 192);

TEST(Blend, FloorWeightsFollowTheDocumentedFormulaAcrossTheDoorway) {
  auto renderer = test::OpenScene("two_rooms");
  ASSERT_NE(renderer, nullptr);
  Scene& scene = renderer->GetScene();
  const auto& samples = scene.Compiled().cubemaps;
  ASSERT_EQ(samples.size(), 2u);
  for (const LoadedCubemap& c : samples) {  // the square room's sample red, the hall's green
    const bool hall = c.vpd.origin.x > 600;
    FillCube(renderer->CompiledDir() / "cubemaps" / (c.vpd.name + ".exr"), hall ? 0.0f : 1.0f, hall ? 1.0f : 0.0f, 0.0f);
  }
  Diagnostics d;
  scene.ReloadCubemaps(d);
  ASSERT_FALSE(d.HasErrors()) << d.ToString();
  scene.SetBlend(2);
  // Straight down over the doorway from the square room: its floor near the door, and the hall's
  // floor through the door.
  Camera camera{{470, 256, 230}, {89.9, 0, 0}};
  camera.width = 96, camera.height = 96;
  const Image position = renderer->Render(camera, std::nullopt, false, nullptr, RenderOutput::kWorldPosition).image;
  const Image reflection = renderer->Render(camera, std::nullopt, false, nullptr, RenderOutput::kReflection).image;
  int floor = 0, ramp = 0, hall = 0;
  for (int y = 0; y < camera.height; ++y)
    for (int x = 0; x < camera.width; ++x) {
      const float* p = position.At(x, y);
      if (p[3] < 0.5f || std::abs(p[2]) > 0.05f) continue;  // the floor only (the walls do not reflect)
      const glm::dvec3 q(p[0], p[1], p[2]);
      // The hall's grown box is the smaller, so it blends first, in the exact pass (influence times
      // exactness, the edge fade: 1 inside the room's box, 0 at 8 units outside) and then in the influence pass;
      // the rest goes to the floor's own sample (the hall's), faded over 8 units outside its box.
      const double f_hall = Clamp01(Inside(q, kHallLo - kBlend, kHallHi + kBlend) / kBlend);
      const double f_room = Clamp01(Inside(q, kRoomALo - kBlend, kRoomAHi + kBlend) / kBlend);
      const double e_hall = f_hall * Clamp01(1 - Outside(q, kHallLo, kHallHi) / 8);
      const double e_room = f_room * Clamp01(1 - Outside(q, kRoomALo, kRoomAHi) / 8);
      const double left = (1 - e_hall) * (1 - e_room);
      const double w_hall = e_hall + left * f_hall, w_room = e_room * (1 - e_hall) + left * (1 - f_hall) * f_room;
      const double rest = left * (1 - f_hall) * (1 - f_room);
      const double fade = Clamp01(1 - Outside(q, kHallLo, kHallHi) / 8);
      const double red = w_room, green = w_hall + rest * fade;
      // Weights sum to 1 (by the formula; the device's share of each is checked below).
      EXPECT_NEAR(w_hall + w_room + rest, 1.0, 1e-12);
      ++floor;
      ramp += red > 0.1 && red < 0.9;
      hall += q.x > kHallLo.x;
      ASSERT_NEAR(reflection.At(x, y)[0], red, 0.01) << "at (" << q.x << ", " << q.y << ")";
      ASSERT_NEAR(reflection.At(x, y)[1], green, 0.01) << "at (" << q.x << ", " << q.y << ")";
    }
  EXPECT_GT(floor, 2000);
  // The exact pass keeps each room's box to its own sample: the ramp is the doorway (16 units).
  EXPECT_GT(ramp, 30) << "the view covers the band where the hall's sample fades in";
  EXPECT_GT(hall, 100) << "the view sees the hall's floor through the doorway";
}

// split_rooms (each room its own floor): every floor pixel inside the square room's box, where its
// own aabb correction is exact, shades at K = 2 bit for bit as at K = 1 (the picture; see below),
// also in the 80 units by the doorway that the hall's grown influence reaches (the hall blends
// first, so influence alone would give it half there); pixels in the doorway do blend.
TEST(Blend, APixelDeepInsideOneExactVolumeIsBitIdenticalToK1) {
  auto renderer = test::OpenScene("split_rooms");
  ASSERT_NE(renderer, nullptr);
  Scene& scene = renderer->GetScene();
  Camera camera{{300, 256, 200}, {60, 0, 0}};  // looking down towards the doorway (x = 512..528)
  camera.width = 160, camera.height = 120;
  const Image position = renderer->Render(camera, std::nullopt, false, nullptr, RenderOutput::kWorldPosition).image;
  const Image origin = renderer->Render(camera, std::nullopt, false, nullptr, RenderOutput::kSampleOrigin).image;
  std::vector<Image> colour, reflection;
  for (int k : {1, 2}) {
    scene.SetBlend(k);
    colour.push_back(renderer->Render(camera, std::nullopt, false).image);
    reflection.push_back(renderer->Render(camera, std::nullopt, false, nullptr, RenderOutput::kReflection).image);
  }
  int deep = 0, near_door = 0, identical = 0, door = 0, door_blended = 0;
  for (int y = 0; y < camera.height; ++y)
    for (int x = 0; x < camera.width; ++x) {
      const float* p = position.At(x, y);
      if (p[3] < 0.5f || std::abs(p[2]) > 0.05f) continue;  // floor pixels only
      const bool colour_same = std::equal(colour[0].At(x, y), colour[0].At(x, y) + 4, colour[1].At(x, y));
      const bool changed = !colour_same || !std::equal(reflection[0].At(x, y), reflection[0].At(x, y) + 4, reflection[1].At(x, y));
      float largest = 0;  // the reflection output's largest relative change
      for (int c = 0; c < 3; ++c)
        largest = std::max(largest, std::abs(reflection[1].At(x, y)[c] - reflection[0].At(x, y)[c]) / std::max(reflection[0].At(x, y)[c], 1e-6f));
      // The hall's grown influence starts at x = 528 - 96 = 432. Only the faces the compile gave
      // the square room's sample (256 256 128) at K = 1: others are not exact at K = 1.
      const bool own = glm::length(glm::vec3(origin.At(x, y)[0], origin.At(x, y)[1], origin.At(x, y)[2]) - glm::vec3(256, 256, 128)) < 0.5f;
      if (p[0] < 511.5f && own) {
        ++deep;
        near_door += p[0] > 432;
        identical += !changed;
        // The picture bit for bit. The float reflection output (the weights there are exactly 1
        // and 0) differs in the last bit at a few pixels of the row beside the north jamb:
        // llvmpipe's code for the blended shader's cube lookup rounds differently there.
        EXPECT_TRUE(colour_same) << "K = 2 moved the pixel at (" << p[0] << ", " << p[1] << ")";
        EXPECT_LT(largest, 1e-6f) << "K = 2 moved the reflection at (" << p[0] << ", " << p[1] << ")";
      } else if (p[0] > 512 && p[0] < 528) {
        ++door;
        door_blended += changed;
      }
    }
  EXPECT_GT(deep, 3000);
  EXPECT_GT(identical, deep - deep / 50) << "pixels bit for bit in colour and reflection";
  EXPECT_GT(near_door, 50) << "the view covers the square room's floor where the hall's influence reaches";
  EXPECT_GT(door, 20);
  EXPECT_GT(door_blended, door / 2) << "the doorway, outside both volumes, blends";
}

TEST(Blend, TheTraceListsEverySampleOfABlendedDraw) {
  auto renderer = test::OpenScene("two_rooms");
  ASSERT_NE(renderer, nullptr);
  renderer->GetScene().SetBlend(2);
  const RenderedView view = renderer->Render(test::SceneCamera(*renderer, "two_rooms_camera"), std::nullopt, true);
  ASSERT_EQ(view.trace.size(), view.draws.size());
  int blended = 0;
  for (std::size_t i = 0; i < view.draws.size(); ++i) {
    const SceneDraw& draw = view.draws[i];
    if (draw.material.find("floor_mirror") == std::string::npos) continue;  // the sphere blends too, with its own set
    ++blended;
    EXPECT_EQ(view.trace[i].pixel_shader, "stdshaders_blend_ps20b") << "two aabb samples fit ps_2_b";
    // Blended, the world still reads its lightmap (the page at s1), as it does unblended.
    bool page = false;
    for (const TracedTexture& t : view.trace[i].textures) page = page || (t.sampler == 1 && t.name.find("/lightmap") != std::string::npos);
    EXPECT_TRUE(page) << "the blended floor binds the lightmap page at s1";
    ASSERT_EQ(draw.blend.size(), 2u);
    for (const SceneBlendSlot& slot : draw.blend) {
      const LoadedCubemap* sample = nullptr;
      for (const LoadedCubemap& c : renderer->GetScene().Compiled().cubemaps)
        if (slot.sample == c.texture->GetName()) sample = &c;
      ASSERT_NE(sample, nullptr) << slot.sample;
      // Its origin register holds the sample's origin, its sampler the sample's cube.
      const TracedConstant* origin = nullptr;
      for (const TracedConstant& c : view.trace[i].constants)
        if (c.stage == "ps" && c.reg == slot.pixel_register) origin = &c;
      ASSERT_NE(origin, nullptr);
      EXPECT_FLOAT_EQ(origin->value[0], static_cast<float>(sample->vpd.origin.x));
      EXPECT_FLOAT_EQ(origin->value[2], static_cast<float>(sample->vpd.origin.z));
      bool bound = false;
      for (const TracedTexture& t : view.trace[i].textures) bound = bound || (t.sampler == slot.sampler && t.name == slot.sample);
      EXPECT_TRUE(bound) << slot.sample << " on s" << slot.sampler;
      EXPECT_EQ(slot.base, sample->vpd.origin.x > 600) << "the floor's own sample is the hall's (nearest its centre)";
      EXPECT_EQ(slot.place, sample->vpd.origin.x > 600 ? 0 : 1) << "the hall's grown box is the smaller: it blends first";
      EXPECT_FLOAT_EQ(slot.blend_distance, 96.0f);
    }
  }
  EXPECT_EQ(blended, 1) << "the floor is one draw";
}

// The engine asks for a set of modes only when BlendComboFits says so, and the archive must then
// hold that combo: the rule and the SKIP lines (which the validator's estimates set) must agree.
TEST(Blend, EverySetTheEngineMayAskForHasAValidatedCombo) {
  for (const bool ps30 : {false, true}) {
    const std::string name = ps30 ? "stdshaders_blend_ps30" : "stdshaders_blend_ps20b";
    std::string error;
    const auto archive = ComboArchive::ReadFile((test::BinaryDir() / "lib" / "p9_stdshaders" / (name + ".p9ca")).string(), &error);
    ASSERT_TRUE(archive.has_value()) << error;
    int fits = 0, present = 0;
    const int modes = ps30 ? 6 : 4, capacity = ps30 ? kMaxBlendSamples : kMaxBlendSamplesPs20b;
    std::vector<int> set;
    // Every sorted set of 1..capacity modes out of all six (ps_2_b's rule must refuse convex/concave).
    std::function<void(int)> walk = [&](int from) {
      if (!set.empty()) {
        const bool fit = BlendComboFits(set, ps30);
        bool in_range = true;
        for (int m : set) in_range = in_range && m < modes;
        // Both LIGHTMAP combos (the world's blended draws read the lightmap, props light per pixel).
        bool has = in_range && (ps30 || set.size() <= 2);
        for (const int lightmap : {0, 1}) {
          std::int64_t index = -1;
          if (in_range && ps30) {
            stdshaders_blend_ps30_Dynamic_Index i;
            auto at = [&](std::size_t k) { return k < set.size() ? set[k] : 6; };
            i.SetMODE0(at(0)), i.SetMODE1(at(1)), i.SetMODE2(at(2)), i.SetMODE3(at(3)), i.SetLIGHTMAP(lightmap);
            index = i.GetIndex();
          } else if (in_range && set.size() <= 2) {
            stdshaders_blend_ps20b_Dynamic_Index i;
            i.SetMODE0(set[0]), i.SetMODE1(set.size() > 1 ? set[1] : 4), i.SetLIGHTMAP(lightmap);
            index = i.GetIndex();
          }
          has = has && index >= 0 && !archive->Find(index).empty();
        }
        fits += fit, present += has;
        EXPECT_EQ(fit, has) << name << ": modes " << ::testing::PrintToString(set);
      }
      if (static_cast<int>(set.size()) == capacity) return;
      for (int m = from; m < 6; ++m) {
        set.push_back(m);
        walk(m);
        set.pop_back();
      }
    };
    walk(0);
    EXPECT_EQ(fits, present);
    EXPECT_EQ(fits, ps30 ? 89 : 14) << name;
  }
}

}  // namespace
}  // namespace p9
