// The reference on the box room's mirror floor: aabb is the exact correction for that room, so its
// raster reflection must match the reference up to cube resolution; none must be far off. And on
// two_rooms, where a draw's sample cannot see much of what it reflects.
#include "reference_fixture.h"

namespace p9 {
namespace {

TEST(Reference, BoxRoomMirrorFloor) {
  auto renderer = test::OpenScene("box_room", 64);
  ASSERT_NE(renderer, nullptr);
  const Camera camera = test::SceneCamera(*renderer, "view_main");
  const ReferenceView reference = ReferenceReflection(*renderer, camera);
  ASSERT_EQ(reference.error, "");
  // The floor fills a good part of the view; the room is sealed, every ray hits a wall, and every
  // pixel's sample origin is the room's one sample.
  EXPECT_GT(reference.reflective_pixels, test::kWidth * test::kHeight / 5);
  EXPECT_EQ(reference.escaped_rays, 0);
  EXPECT_EQ(reference.unmatched_origin, 0);
  EXPECT_EQ(reference.reassigned, 0);  // one sample in a convex room sees every hit

  const Image aabb = renderer->Render(camera, ParallaxMode::kAabb, false, nullptr, RenderOutput::kReflection).image;
  const Image none = renderer->Render(camera, ParallaxMode::kNone, false, nullptr, RenderOutput::kReflection).image;
  // Mask and raster agree on which pixels reflect.
  int disagree = 0;
  for (int y = 0; y < camera.height; ++y)
    for (int x = 0; x < camera.width; ++x) disagree += (aabb.At(x, y)[3] > 0.5f) != (reference.mask.At(x, y)[0] > 0.5f);
  EXPECT_EQ(disagree, 0);
  const ReflectionError exact = CompareReflection(aabb, reference.reflection, reference.mask);
  const ReflectionError off = CompareReflection(none, reference.reflection, reference.mask);
  EXPECT_EQ(exact.pixels, reference.reflective_pixels);
  EXPECT_LT(exact.rmse, 0.05) << "aabb psnr " << exact.psnr_db;
  EXPECT_GT(exact.psnr_db, 26.0);
  EXPECT_GT(off.rmse, 2.5 * exact.rmse) << "none psnr " << off.psnr_db << ", aabb psnr " << exact.psnr_db;
  EXPECT_GT(exact.psnr_db - off.psnr_db, 8.0);
}

// two_rooms' floor is one face, which K = 1 draws with the hall's sample; most of what the square
// room's floor reflects cannot be seen from the hall's origin, so the reference shades those hits
// from the square room's sample, which sees them. So the reference is the same whichever sample
// the raster chose: traced with K = 2's choice (each room's floor its own sample) it agrees.
TEST(Reference, TwoRoomsHitsTheOwnSampleCannotSee) {
  auto renderer = test::OpenScene("two_rooms", 16);
  ASSERT_NE(renderer, nullptr);
  const Camera camera = test::SceneCamera(*renderer, "two_rooms_camera");
  ReferenceTracer tracer(*renderer);
  ASSERT_EQ(tracer.Error(), "");
  renderer->GetScene().SetBlend(1);
  const ReferenceView one = tracer.Trace(camera);
  renderer->GetScene().SetBlend(2);
  const ReferenceView two = tracer.Trace(camera);
  renderer->GetScene().SetBlend(1);
  EXPECT_GT(one.reassigned, one.reflective_pixels / 3) << one.reflective_pixels;
  EXPECT_LT(two.reassigned, one.reassigned / 2) << one.reassigned;
  EXPECT_LT(one.unseen_hits, one.reflective_pixels / 100);
  const ReflectionError between = CompareReflection(one.reflection, two.reflection, one.mask);
  EXPECT_GT(between.psnr_db, 30.0) << "reassigned " << one.reassigned << " at K = 1, " << two.reassigned << " at K = 2";
}

TEST(Reference, CompareReflectionCountsOnlyMaskedPixels) {
  Image a(4, 2), b(4, 2), mask(4, 2);
  // One masked pixel off by 0.5 in one channel; an unmasked pixel off by 1 must not count.
  std::fill_n(mask.At(1, 0), 4, 1.0f);
  std::fill_n(mask.At(2, 1), 4, 1.0f);
  a.At(1, 0)[0] = 0.5f;
  a.At(3, 1)[1] = 1.0f;
  const ReflectionError e = CompareReflection(a, b, mask);
  EXPECT_EQ(e.pixels, 2);
  EXPECT_NEAR(e.max_error, 0.5, 1e-6);
  // RMS over 2 pixels x 3 channels: sqrt(0.25 / 6).
  EXPECT_NEAR(e.rmse, std::sqrt(0.25 / 6), 1e-6);
  EXPECT_NEAR(e.psnr_db, 20 * std::log10(1 / std::sqrt(0.25 / 6)), 1e-4);
  EXPECT_EQ(CompareReflection(b, b, mask).psnr_db, 200.0);
}

}  // namespace
}  // namespace p9
