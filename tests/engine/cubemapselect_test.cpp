#include "engine/cubemapselect.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include <glm/geometric.hpp>

namespace p9 {
namespace {

// An ICubemapTexture whose priority volume either is a flag (the point is or is not inside) or,
// with a positive radius, a sphere round the sample origin as CCubemapTexture's kSphere.
class FakeCubemap final : public ICubemapTexture {
 public:
  struct Candidate {
    glm::vec3 origin{0.0f};
    std::uint32_t apply_to = CUBEMAP_APPLY_ALL;
    int priority = 0;
    bool inside = false;  // used when radius is 0
    float radius = 0;
    bool require_inside = false;
  };
  explicit FakeCubemap(const Candidate& s) : inside_(s.inside) {
    params_.origin = s.origin;
    params_.apply_to = s.apply_to;
    params_.priority = s.priority;
    params_.influence = s.radius > 0 ? PriorityVolume::kSphere : PriorityVolume::kNone;
    params_.influence_radius = s.radius;
    params_.require_inside = s.require_inside;
  }
  const CubemapParallaxParams& GetParallaxParams() const override { return params_; }
  void SetParallaxParams(const CubemapParallaxParams& params) override { params_ = params; }
  glm::vec3 GetSampleOrigin() const override { return params_.origin; }
  ParallaxMode GetParallaxMode() const override { return params_.mode; }
  bool AppliesTo(std::uint32_t geometry) const override { return (params_.apply_to & geometry) != 0; }
  bool IsPointInPriorityVolume(const glm::vec3& point) const override {
    if (params_.influence == PriorityVolume::kSphere) return glm::distance(point, params_.origin) <= params_.influence_radius;
    return inside_;
  }
  bool MayApplyAt(const glm::vec3& point) const override { return !params_.require_inside || IsPointInPriorityVolume(point); }
  ITexture* GetTexture() override { return nullptr; }

 private:
  CubemapParallaxParams params_;
  bool inside_;
};

using Candidate = FakeCubemap::Candidate;
constexpr std::uint32_t kStatic = CUBEMAP_APPLY_STATIC_PROPS;

int Select(const std::vector<Candidate>& setups, std::uint32_t geometry = kStatic, glm::vec3 point = glm::vec3(0.0f)) {
  std::vector<FakeCubemap> cubemaps;
  cubemaps.reserve(setups.size());
  for (const Candidate& s : setups) cubemaps.emplace_back(s);
  std::vector<const ICubemapTexture*> candidates;
  for (const FakeCubemap& c : cubemaps) candidates.push_back(&c);
  return SelectCubemap(point, geometry, candidates);
}

Candidate At(float x) {
  Candidate s;
  s.origin = {x, 0, 0};
  return s;
}
Candidate With(Candidate s, void (*change)(Candidate&)) {
  change(s);
  return s;
}

// ---- each rule ---------------------------------------------------------------------------------

TEST(CubemapSelect, NoCandidatesGiveMinusOne) {
  EXPECT_EQ(Select({}), -1);
  EXPECT_EQ(SelectCubemap(glm::vec3(0.0f), kStatic, std::vector<const ICubemapTexture*>{nullptr, nullptr}), -1);
}

TEST(CubemapSelect, TheNearestSampleWinsAsInSource) {
  EXPECT_EQ(Select({At(100), At(-30), At(50)}), 1);
  EXPECT_EQ(Select({At(100), At(-30), At(50)}, kStatic, {90, 0, 0}), 0);
}

TEST(CubemapSelect, EqualDistancesGoToTheLowestIndex) {
  EXPECT_EQ(Select({At(50), At(-50)}), 0);
  EXPECT_EQ(Select({At(80), At(50), At(-50)}), 1);
}

TEST(CubemapSelect, CandidatesThatDoNotApplyToTheGeometryAreOut) {
  const Candidate brushes_only = With(At(10), [](Candidate& s) { s.apply_to = CUBEMAP_APPLY_BRUSHES; });
  const Candidate props_only = With(At(20), [](Candidate& s) { s.apply_to = CUBEMAP_APPLY_STATIC_PROPS | CUBEMAP_APPLY_DYNAMIC_PROPS; });
  const Candidate dynamic_only = With(At(30), [](Candidate& s) { s.apply_to = CUBEMAP_APPLY_DYNAMIC_PROPS; });
  EXPECT_EQ(Select({brushes_only, props_only, dynamic_only}, CUBEMAP_APPLY_BRUSHES), 0);
  EXPECT_EQ(Select({brushes_only, props_only, dynamic_only}, CUBEMAP_APPLY_STATIC_PROPS), 1);
  EXPECT_EQ(Select({brushes_only, dynamic_only}, CUBEMAP_APPLY_DYNAMIC_PROPS), 1);
  EXPECT_EQ(Select({brushes_only, dynamic_only}, CUBEMAP_APPLY_STATIC_PROPS), -1);
  EXPECT_EQ(Select({With(At(1), [](Candidate& s) { s.apply_to = 0; })}, CUBEMAP_APPLY_STATIC_PROPS), -1);
}

TEST(CubemapSelect, RequireInsideCandidatesAreOutOutsideTheirVolume) {
  const Candidate near_required = With(At(10), [](Candidate& s) { s.require_inside = true; });
  EXPECT_EQ(Select({near_required, At(100)}), 1);
  EXPECT_EQ(Select({near_required}), -1);
  const Candidate inside_required = With(At(10), [](Candidate& s) {
    s.require_inside = true;
    s.inside = true;
  });
  EXPECT_EQ(Select({At(5), inside_required}), 1) << "allowed inside, and inside it overrides the nearer one";
}

TEST(CubemapSelect, APriorityVolumeContainingThePointOverridesNearerSamples) {
  const Candidate far_inside = With(At(500), [](Candidate& s) { s.inside = true; });
  EXPECT_EQ(Select({At(1), far_inside}), 1);
  EXPECT_EQ(Select({far_inside, At(1)}), 0);
}

TEST(CubemapSelect, AmongContainingVolumesHigherPriorityWinsThenTheNearest) {
  const auto inside = [](float x, int priority) {
    Candidate s = At(x);
    s.inside = true;
    s.priority = priority;
    return s;
  };
  EXPECT_EQ(Select({inside(10, 0), inside(300, 2), inside(200, 1)}), 1);
  EXPECT_EQ(Select({inside(300, 1), inside(200, 1), inside(10, 0)}), 1) << "equal priority: nearest";
  EXPECT_EQ(Select({inside(-200, 1), inside(200, 1)}), 0) << "equal priority and distance: lowest index";
  EXPECT_EQ(Select({inside(100, -5), At(1)}), 0) << "a negative priority inside still beats outside";
}

TEST(CubemapSelect, PriorityIsIgnoredOutsideThePriorityVolume) {
  const Candidate far_high = With(At(300), [](Candidate& s) { s.priority = 10; });
  EXPECT_EQ(Select({far_high, At(100)}), 1);
}

TEST(CubemapSelect, SpherePriorityVolumesAlongACorridor) {
  // Two samples 512 apart, the second with a 200-unit sphere influence and require-inside: a
  // model walking from one to the other switches when it enters the sphere, not at the midpoint.
  const Candidate first = At(0);
  Candidate second = At(512);
  second.radius = 200;
  second.require_inside = true;
  second.apply_to = CUBEMAP_APPLY_DYNAMIC_PROPS;
  EXPECT_EQ(Select({first, second}, CUBEMAP_APPLY_DYNAMIC_PROPS, {300, 0, 0}), 0) << "nearer to 512 but outside its sphere";
  EXPECT_EQ(Select({first, second}, CUBEMAP_APPLY_DYNAMIC_PROPS, {312, 0, 0}), 1) << "on the sphere";
  EXPECT_EQ(Select({first, second}, CUBEMAP_APPLY_STATIC_PROPS, {500, 0, 0}), 0) << "the sphere does not apply to static props";
  second.require_inside = false;
  EXPECT_EQ(Select({first, second}, CUBEMAP_APPLY_DYNAMIC_PROPS, {300, 0, 0}), 1) << "without require-inside the nearest";
}

// ---- every combination ---------------------------------------------------------------------------

// Per candidate: applies (1 bit), inside (1), require_inside (1), priority (0..2), distance (10, 20).
constexpr int kStates = 2 * 2 * 2 * 3 * 2;

Candidate Decode(int state) {
  Candidate s;
  s.apply_to = (state & 1) ? kStatic : CUBEMAP_APPLY_BRUSHES;
  s.inside = (state & 2) != 0;
  s.require_inside = (state & 4) != 0;
  s.priority = (state / 8) % 3;
  s.origin = {(state / 24) % 2 ? 20.0f : 10.0f, 0, 0};
  return s;
}

std::string Describe(const std::vector<Candidate>& setups) {
  std::string out;
  for (const Candidate& s : setups)
    out += "[applies " + std::to_string(s.apply_to == kStatic) + " inside " + std::to_string(s.inside) + " require " +
           std::to_string(s.require_inside) + " priority " + std::to_string(s.priority) + " at " + std::to_string(s.origin.x) + "] ";
  return out;
}

// The rules restated as filters: keep the usable candidates; if any is inside keep only those and
// the highest priority among them; keep the nearest; the first remaining wins.
int Expected(const std::vector<Candidate>& setups) {
  std::vector<int> kept;
  for (int i = 0; i < static_cast<int>(setups.size()); ++i) {
    const Candidate& s = setups[static_cast<std::size_t>(i)];
    if (s.apply_to == kStatic && (!s.require_inside || s.inside)) kept.push_back(i);
  }
  const auto at = [&](int i) -> const Candidate& { return setups[static_cast<std::size_t>(i)]; };
  if (std::any_of(kept.begin(), kept.end(), [&](int i) { return at(i).inside; })) {
    std::erase_if(kept, [&](int i) { return !at(i).inside; });
    int top = at(kept[0]).priority;
    for (const int i : kept) top = std::max(top, at(i).priority);
    std::erase_if(kept, [&](int i) { return at(i).priority != top; });
  }
  if (kept.empty()) return -1;
  float nearest = at(kept[0]).origin.x;
  for (const int i : kept) nearest = std::min(nearest, at(i).origin.x);
  std::erase_if(kept, [&](int i) { return at(i).origin.x != nearest; });
  return kept[0];
}

TEST(CubemapSelect, EveryCombinationOfTwoCandidates) {
  int checked = 0;
  for (int a = 0; a < kStates; ++a)
    for (int b = 0; b < kStates; ++b) {
      const std::vector<Candidate> setups = {Decode(a), Decode(b)};
      ASSERT_EQ(Select(setups), Expected(setups)) << Describe(setups);
      ++checked;
    }
  EXPECT_EQ(checked, kStates * kStates);
}

TEST(CubemapSelect, EveryCombinationOfThreeCandidates) {
  int results[4] = {0, 0, 0, 0};  // -1, 0, 1, 2
  for (int a = 0; a < kStates; ++a)
    for (int b = 0; b < kStates; ++b)
      for (int c = 0; c < kStates; ++c) {
        const std::vector<Candidate> setups = {Decode(a), Decode(b), Decode(c)};
        const int selected = Select(setups);
        ASSERT_EQ(selected, Expected(setups)) << Describe(setups);
        ++results[selected + 1];
      }
  // The table reaches every outcome, so no rule is vacuous.
  for (const int count : results) EXPECT_GT(count, 0);
}

TEST(CubemapSelect, TheWinnerDoesNotDependOnOrderExceptForTies) {
  // Distinct distances: permuting candidates permutes the answer.
  for (int a = 0; a < kStates; ++a)
    for (int b = 0; b < kStates; ++b) {
      Candidate first = Decode(a), second = Decode(b);
      first.origin.x = 10;
      second.origin.x = 20;
      const int forward = Select({first, second});
      const int backward = Select({second, first});
      ASSERT_EQ(forward < 0 ? -1 : 1 - forward, backward) << Describe({first, second});
    }
}

}  // namespace
}  // namespace p9
