// Which samples a blended draw gets (engine/cubemapblend.h): the rules against hand-built samples
// whose influences are boxes and spheres worked out on paper.
#include "engine/cubemapblend.h"

#include <gtest/gtest.h>

#include <vector>

#include "stdshaders/envmapblend.h"

namespace p9 {
namespace {

// An ICubemapTexture that is only its parameters.
class ParamsCubemap final : public ICubemapTexture {
 public:
  explicit ParamsCubemap(const CubemapParallaxParams& p) : params_(p) {}
  const CubemapParallaxParams& GetParallaxParams() const override { return params_; }
  void SetParallaxParams(const CubemapParallaxParams& p) override { params_ = p; }
  glm::vec3 GetSampleOrigin() const override { return params_.origin; }
  ParallaxMode GetParallaxMode() const override { return params_.mode; }
  bool AppliesTo(std::uint32_t geometry) const override { return (params_.apply_to & geometry) != 0; }
  bool IsPointInPriorityVolume(const glm::vec3&) const override { return false; }
  bool MayApplyAt(const glm::vec3&) const override { return true; }
  ITexture* GetTexture() override { return nullptr; }

 private:
  CubemapParallaxParams params_;
};

// An aabb sample over the box [lo, hi] with blend distance 16.
CubemapParallaxParams Room(glm::vec3 lo, glm::vec3 hi, ParallaxMode mode = ParallaxMode::kAabb) {
  CubemapParallaxParams p;
  p.origin = 0.5f * (lo + hi);
  p.mode = mode;
  p.aabb_min = lo, p.aabb_max = hi;
  p.blend_distance = 16;
  p.geometry_count = 6;
  return p;
}

struct Rooms {
  std::vector<ParamsCubemap> cubemaps;
  std::vector<const ICubemapTexture*> candidates;
  explicit Rooms(const std::vector<CubemapParallaxParams>& params) {
    cubemaps.reserve(params.size());
    for (const auto& p : params) cubemaps.emplace_back(p);
    for (const auto& c : cubemaps) candidates.push_back(&c);
  }
  std::vector<int> Choose(int base, glm::vec3 lo, glm::vec3 hi, int k, bool ps30 = true) const {
    return ChooseBlendSamples(base, lo, hi, CUBEMAP_APPLY_BRUSHES, candidates, k, ps30).samples;
  }
};

TEST(CubemapBlend, ADrawGetsTheSamplesWhoseGrownVolumesMeetItsBounds) {
  // Three 100-unit rooms in a row along x; a draw inside the middle one.
  const Rooms rooms({Room({0, 0, 0}, {100, 100, 100}), Room({100, 0, 0}, {200, 100, 100}), Room({200, 0, 0}, {300, 100, 100})});
  // Grown by 16: room 0 reaches x = 116, room 2 starts at x = 184.
  EXPECT_EQ(rooms.Choose(1, {120, 10, 0}, {180, 90, 0}, 4), (std::vector<int>{1}));
  EXPECT_EQ(rooms.Choose(1, {110, 10, 0}, {180, 90, 0}, 4), (std::vector<int>{0, 1}));
  EXPECT_EQ(rooms.Choose(1, {110, 10, 0}, {190, 90, 0}, 4), (std::vector<int>{0, 1, 2}));
}

TEST(CubemapBlend, PriorityThenTheSmallerInfluenceOrdersTheSlots) {
  auto big = Room({-100, -100, -100}, {200, 200, 200}), small = Room({0, 0, 0}, {100, 100, 100});
  EXPECT_EQ(Rooms({big, small}).Choose(0, {10, 10, 10}, {20, 20, 20}, 2), (std::vector<int>{1, 0})) << "smaller first";
  big.priority = 1;
  EXPECT_EQ(Rooms({big, small}).Choose(1, {10, 10, 10}, {20, 20, 20}, 2), (std::vector<int>{0, 1})) << "priority over size";
}

TEST(CubemapBlend, TheDrawsOwnSampleStaysWhenSlotsRunOut) {
  std::vector<CubemapParallaxParams> nested;
  for (float i = 0; i < 5; ++i) nested.push_back(Room(glm::vec3(-10.0f * i), glm::vec3(100 + 10.0f * i)));
  const Rooms rooms(nested);  // all meet; smallest first: 0, 1, 2, 3, 4
  EXPECT_EQ(rooms.Choose(4, {40, 40, 40}, {50, 50, 50}, 2), (std::vector<int>{0, 4}));
  EXPECT_EQ(rooms.Choose(4, {40, 40, 40}, {50, 50, 50}, 4), (std::vector<int>{0, 1, 2, 4}));
  EXPECT_EQ(rooms.Choose(4, {40, 40, 40}, {50, 50, 50}, 4, false), (std::vector<int>{0, 4})) << "ps_2_b holds two";
}

TEST(CubemapBlend, ProfilesLimitConvexAndConcaveSlots) {
  const auto box = Room({0, 0, 0}, {100, 100, 100});
  const auto convex = Room({-10, -10, -10}, {110, 110, 110}, ParallaxMode::kConvex);
  const auto concave = Room({-20, -20, -20}, {120, 120, 120}, ParallaxMode::kConcave);
  const Rooms rooms({box, convex, concave});
  EXPECT_EQ(rooms.Choose(0, {40, 40, 40}, {50, 50, 50}, 4, false), (std::vector<int>{0})) << "ps_2_b has no geometry modes";
  EXPECT_EQ(rooms.Choose(0, {40, 40, 40}, {50, 50, 50}, 4, true), (std::vector<int>{0, 1})) << "one convex/concave slot at most";
  EXPECT_TRUE(BlendNeedsPs30(0, {40, 40, 40}, {50, 50, 50}, CUBEMAP_APPLY_BRUSHES, rooms.candidates, 2));
  auto large = convex;
  large.geometry_count = kMaxBlendPlanes + 1;
  EXPECT_FALSE(FitsBlendLoops(large)) << "over the blend loop bound";
  EXPECT_EQ(Rooms({box, large}).Choose(0, {40, 40, 40}, {50, 50, 50}, 4), (std::vector<int>{0}));
}

TEST(CubemapBlend, SphereInfluencesMeetBoxesByTheirDistance) {
  CubemapParallaxParams p;
  p.origin = {0, 0, 0};
  p.influence = PriorityVolume::kSphere;
  p.influence_radius = 100;
  EXPECT_TRUE(InfluenceMeetsBox(p, {60, 60, 0}, {70, 70, 10}));    // nearest corner 84.9 away
  EXPECT_FALSE(InfluenceMeetsBox(p, {75, 75, 0}, {80, 80, 10}));   // 106.1 away
  EXPECT_TRUE(InfluenceMeetsBox(CubemapParallaxParams{}, {1e6f, 0, 0}, {2e6f, 1, 1})) << "no volume: everywhere";
}

}  // namespace
}  // namespace p9
