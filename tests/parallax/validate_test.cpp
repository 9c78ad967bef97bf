// Each correction function fits the profile it is meant for (docs/parallax.md): sphere, aabb and
// obb ps_2_b (no loops: ps_2_x has no flow control), convex and concave ps_3_0 with their loop
// bounds. The slot estimates are printed for the docs.
#include <gtest/gtest.h>

#include <iostream>
#include <string>

#include "parallax_glsl.h"
#include "shadercompile/validator.h"

namespace p9 {
namespace {

// A pixel shader around one call: position and reflection interpolated, a cubemap lookup scaled
// by the fade, Mapbase's registers c21..c24 and a few more for the other modes.
std::string Wrapper(const std::string& call, bool geometry) {
  return std::string("#version 450\n") + (geometry ? "#define P9_PARALLAX_GEOMETRY\n" : "") +
         "#include \"common/parallax_correct.inc\"\n"
         "layout(location = 0) in vec3 v_world;\n"
         "layout(location = 1) in vec3 v_reflect;\n"
         "layout(std140, binding = 1) uniform PSConstants {\n"
         "  layout(offset = 336) vec4 c21; layout(offset = 352) vec4 c22; layout(offset = 368) vec4 c23;\n"
         "  layout(offset = 384) vec4 c24; layout(offset = 400) vec4 c25; layout(offset = 416) vec4 c26;\n"
         "};\n"
         "layout(binding = 0) uniform samplerCube Envmap;\n" +
         (geometry ? "layout(binding = 1) uniform sampler2D Geometry;\n" : "") +
         "layout(location = 0) out vec4 o;\n"
         "void main() {\n  vec4 d = " + call + ";\n  o = texture(Envmap, d.xyz) * d.w;\n}\n";
}

ValidationResult Validate(const std::string& name, Profile profile, const std::string& call, bool geometry,
                          std::vector<std::pair<std::string, std::string>> defines = {}) {
  ValidateOptions options;
  options.profile = profile;
  options.file_name = name;
  options.include_dirs = test::ParallaxIncludeDirs();
  options.defines = std::move(defines);
  ValidationResult result = ValidateShader(Wrapper(call, geometry), options);
  std::string text;
  for (const auto& d : result.diagnostics) text += FormatDiagnostic(d) + "\n";
  EXPECT_TRUE(result.ok()) << name << ":\n" << text;
  std::cout << name << " (" << ProfileName(profile) << "): " << DescribeEstimate(result.slots, profile) << "\n";
  return result;
}

TEST(ParallaxProfiles, BoxAndSphereModesFitPs20b) {
  Validate("none", Profile::kPs2b, "p9ParallaxNone(v_reflect)", false);
  Validate("sphere", Profile::kPs2b, "p9ParallaxSphere(v_world, v_reflect, c21.xyz, c25.x, 8.0)", false);
  Validate("aabb", Profile::kPs2b, "p9ParallaxAabb(v_world, v_reflect, c21.xyz, c25.xyz, c26.xyz, 8.0)", false);
  Validate("obb", Profile::kPs2b, "p9ParallaxObb(v_world, v_reflect, c21.xyz, c22, c23, c24, 8.0)", false);
  const ValidationResult envmap = Validate("envmap (Mapbase registers)", Profile::kPs2b,
                                           "p9ParallaxEnvmap(v_world, v_reflect, c21, c22, c23, c24)", false);
  EXPECT_TRUE(envmap.slots.available);
  EXPECT_LT(envmap.slots.arithmetic, 64);  // leaves most of ps_2_b's 512 for the rest of the shader
}

TEST(ParallaxProfiles, GeometryModesAreOptInBecausePs20bRejectsTheirLoops) {
  // With P9_PARALLAX_GEOMETRY the (uncalled) convex/concave loops are in the source, and ps_2_b
  // has no run-time break: the validator rejects it, naming the include's lines.
  ValidateOptions options;
  options.profile = Profile::kPs2b;
  options.include_dirs = test::ParallaxIncludeDirs();
  const ValidationResult r = ValidateShader(Wrapper("p9ParallaxObb(v_world, v_reflect, c21.xyz, c22, c23, c24, 8.0)", true), options);
  ASSERT_FALSE(r.ok());
  for (const auto& d : r.diagnostics) EXPECT_NE(d.file.find("common/parallax_correct.inc"), std::string::npos) << FormatDiagnostic(d);
}

TEST(ParallaxProfiles, GeometryModesFitPs30WithTheirLoopBounds) {
  const std::string convex = "p9ParallaxConvex(v_world, v_reflect, c21.xyz, Geometry, c25.xy, int(c25.z), 8.0)";
  const std::string concave = "p9ParallaxConcave(v_world, v_reflect, c21.xyz, Geometry, c25.xy, int(c25.z), int(c25.w), 8.0)";
  for (const char* planes : {"6", "32", "255"}) {
    const ValidationResult r = Validate(std::string("convex, P9_MAX_PLANES ") + planes, Profile::kPs30, convex, true, {{"P9_MAX_PLANES", planes}});
    for (const LoopReport& loop : r.loops) EXPECT_FALSE(loop.unrolled) << "line " << loop.line;  // stays a ps_3_0 loop
  }
  for (const char* triangles : {"12", "64", "255", "768"}) {
    const ValidationResult r = Validate(std::string("concave, P9_MAX_TRIANGLES ") + triangles, Profile::kPs30, concave, true,
                                        {{"P9_MAX_TRIANGLES", triangles}});
    for (const LoopReport& loop : r.loops) EXPECT_LE(loop.trip_count.value_or(0), 255) << "line " << loop.line;
  }
}

TEST(ParallaxProfiles, TheLargestConcaveRowFitsWithItsLargestHull) {
  // kMaxParallaxTriangles triangles clamped with a hull of kMaxConcaveHullPlanes planes (the
  // bounds stdshaders allows together) stay under ps_3_0's executed budget; a 255-plane hull does not.
  ValidateOptions options;
  options.profile = Profile::kPs30;
  options.include_dirs = test::ParallaxIncludeDirs();
  const std::string call = "p9ParallaxConcave(v_world, v_reflect, c21.xyz, Geometry, c25.xy, int(c25.z), int(c25.w), 8.0)";
  options.defines = {{"P9_MAX_TRIANGLES", "768"}, {"P9_MAX_PLANES", "64"}};
  const ValidationResult fits = ValidateShader(Wrapper(call, true), options);
  EXPECT_TRUE(fits.ok()) << DescribeEstimate(fits.slots, Profile::kPs30);
  std::cout << "concave, 768 triangles, 64-plane hull (ps_3_0): " << DescribeEstimate(fits.slots, Profile::kPs30) << "\n";
  options.defines = {{"P9_MAX_TRIANGLES", "768"}, {"P9_MAX_PLANES", "255"}};
  EXPECT_FALSE(ValidateShader(Wrapper(call, true), options).ok());
}

TEST(ParallaxProfiles, TheLargestConcaveBoundBreaksTheExecutedBudget) {
  // 1365 triangles (texturepack's row limit) x ~70 instructions exceeds ps_3_0's 65,535 executed
  // instructions: the bound must come from the scene, never the worst case.
  ValidateOptions options;
  options.profile = Profile::kPs30;
  options.include_dirs = test::ParallaxIncludeDirs();
  options.defines = {{"P9_MAX_TRIANGLES", "1365"}};
  const ValidationResult r =
      ValidateShader(Wrapper("p9ParallaxConcave(v_world, v_reflect, c21.xyz, Geometry, c25.xy, int(c25.z), int(c25.w), 8.0)", true), options);
  EXPECT_FALSE(r.ok());
  std::cout << "concave, P9_MAX_TRIANGLES 1365 (ps_3_0): " << DescribeEstimate(r.slots, Profile::kPs30) << "\n";
}

TEST(ParallaxProfiles, ConvexDoesNotFitPs20b) {
  ValidateOptions options;
  options.profile = Profile::kPs2b;
  options.include_dirs = test::ParallaxIncludeDirs();
  const ValidationResult r = ValidateShader(
      Wrapper("p9ParallaxConvex(v_world, v_reflect, c21.xyz, Geometry, c25.xy, int(c25.z), 8.0)", true), options);
  EXPECT_FALSE(r.ok());  // a run-time break in a loop: no flow control on ps_2_x
}

}  // namespace
}  // namespace p9
