#include "vbsp/vpd.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace p9 {
namespace {

std::filesystem::path TempDir(const char* name) {
  const auto dir = std::filesystem::temp_directory_path() / ("p9_vpd_test_" + std::string(name) + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

VpdData Sample() {
  VpdData d;
  d.name = CubemapName({-12.7, 64, 48.9});
  d.origin = {-12.7, 64, 48.9};
  d.size = 64;
  d.mode = ParallaxMode::kObb;
  d.auto_mode = false;
  d.obb_rows = {glm::dvec4(0.00390625, 0, 0, 0.5), glm::dvec4(0, 0.0078125, 0, 0.5), glm::dvec4(0, 0, 0.0104166, 0)};
  d.aabb_min = {-128, -64, 0};
  d.aabb_max = {128, 64, 96};
  d.geometry_row = 3;
  d.apply_to = 5;
  d.priority = 2;
  d.influence = InfluenceKind::kVolume;
  d.require_inside = true;
  d.volume_name = "room";
  return d;
}

TEST(Vpd, NamesFollowBuildcubemaps) {
  EXPECT_EQ(CubemapName({-12.7, 64, 48.9}), "c-12_64_48");
  EXPECT_EQ(CubemapName({0, 0, 0}), "c0_0_0");
}

TEST(Vpd, RoundTripsThroughKeyValues2) {
  const auto dir = TempDir("roundtrip");
  const VpdData written = Sample();
  ASSERT_EQ(WriteVpd(dir / "c.vpd", written), "");
  std::ifstream in(dir / "c.vpd");
  std::string first_line;
  std::getline(in, first_line);
  EXPECT_EQ(first_line, "<!-- dmx encoding keyvalues2 1 format vpd 1 -->");
  Diagnostics d;
  const auto read = ReadVpd(dir / "c.vpd", d);
  ASSERT_TRUE(read.has_value()) << d.ToString();
  EXPECT_EQ(read->name, written.name);
  EXPECT_EQ(read->mode, written.mode);
  EXPECT_EQ(read->auto_mode, written.auto_mode);
  EXPECT_EQ(read->geometry_row, 3);
  EXPECT_EQ(read->apply_to, 5);
  EXPECT_EQ(read->influence, InfluenceKind::kVolume);
  EXPECT_TRUE(read->require_inside);
  EXPECT_EQ(read->volume_name, "room");
  for (int r = 0; r < 3; ++r)
    for (int k = 0; k < 4; ++k)  // DMX vectors are float32
      EXPECT_NEAR(read->obb_rows[static_cast<std::size_t>(r)][k], written.obb_rows[static_cast<std::size_t>(r)][k], 1e-7);
  EXPECT_NEAR(read->origin.x, -12.7, 1e-5);
  std::filesystem::remove_all(dir);
}

TEST(Vpd, RewritingLeavesNoTemporaryFilesAndMalformedFilesAreReported) {
  const auto dir = TempDir("rewrite");
  ASSERT_EQ(WriteVpd(dir / "c.vpd", Sample()), "");
  VpdData other = Sample();
  other.priority = 9;
  ASSERT_EQ(WriteVpd(dir / "c.vpd", other), "");
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir), std::filesystem::directory_iterator{}), 1);
  Diagnostics ok;
  EXPECT_EQ(ReadVpd(dir / "c.vpd", ok)->priority, 9);

  std::ofstream(dir / "bad.vpd") << "<!-- dmx encoding keyvalues2 1 format vpd 1 -->\n\"DmeCubemapParallaxData\" { \"id\" \"elementid\" \"x\" \"size\" \"string\" \"big\" }\n";
  Diagnostics d;
  EXPECT_FALSE(ReadVpd(dir / "bad.vpd", d).has_value());
  EXPECT_NE(d.ToString().find("bad.vpd"), std::string::npos);
  EXPECT_NE(d.ToString().find("\"size\" is missing or not a int"), std::string::npos) << d.ToString();
  Diagnostics missing;
  EXPECT_FALSE(ReadVpd(dir / "none.vpd", missing).has_value());
  EXPECT_TRUE(missing.HasErrors());
  // A write into a folder that cannot exist fails with a message and writes nothing.
  EXPECT_NE(WriteVpd(dir / "c.vpd" / "x.vpd", Sample()), "");
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace p9
