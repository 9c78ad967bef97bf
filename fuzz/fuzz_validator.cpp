// The DX9 validator (shadercompile): ValidateShader on GLSL text, for a profile chosen by the
// first byte, with the defines of its first combo (glslang's front end, the AST rules, reflection and, when bit 3 is set, the SPIR-V
// slot estimate).
#include <cstddef>
#include <cstdint>

#include "fuzz_util.h"
#include "shadercompile/combo.h"
#include "shadercompile/validator.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace p9;
  if (size == 0 || size > 64 * 1024) return 0;
  const Profile profiles[] = {Profile::kVs20, Profile::kVs30, Profile::kPs20, Profile::kPs2b, Profile::kPs30};
  ValidateOptions options;
  options.profile = profiles[(data[0] & 7) % 5];
  options.estimate_slots = (data[0] & 8) != 0;
  options.file_name = "fuzz.glsl";
  const std::string source(fuzz::AsText(data + 1, size - 1));
  // The first combo's -D defines, so shaders written with combo headers preprocess as they would
  // in the build step.
  const ComboHeader header = ParseComboHeader(source, options.file_name, options.profile, nullptr);
  if (header.TotalCount() > 0 && header.TotalCount() <= 4096) {
    const std::vector<Combo> combos = EnumerateCombos(header);
    if (!combos.empty()) options.defines = ComboDefines(header, combos.front());
  }
  const ValidationResult result = ValidateShader(source, options);
  for (const ShaderDiagnostic& d : result.diagnostics) P9_FUZZ_CHECK(!d.message.empty());
  if (result.ok()) (void)DescribeEstimate(result.slots, options.profile);
  return 0;
}
