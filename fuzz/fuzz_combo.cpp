// Combo headers and SKIP expressions (shadercompile): ParseComboHeader for a profile chosen by the
// first byte, the counts and multipliers, enumeration when the combo count is small, and the
// generated index class.
#include <cstddef>
#include <cstdint>

#include "fuzz_util.h"
#include "shadercompile/combo.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace p9;
  if (size == 0) return 0;
  const Profile profiles[] = {Profile::kVs20, Profile::kVs30, Profile::kPs20, Profile::kPs2b, Profile::kPs30};
  std::optional<Profile> profile;
  if (data[0] % 6 != 5) profile = profiles[data[0] % 6];
  const std::string source(fuzz::AsText(data + 1, size - 1));

  std::vector<ShaderDiagnostic> diagnostics;
  const ComboHeader header = ParseComboHeader(source, "fuzz.glsl", profile, &diagnostics);
  for (const ShaderDiagnostic& d : diagnostics) P9_FUZZ_CHECK(!d.message.empty());
  (void)header.DynamicMultipliers();
  (void)header.StaticMultipliers();
  const std::int64_t total = header.TotalCount();
  if (diagnostics.empty() && total > 0 && total <= 4096) {
    // Values are not offset by their minimum (as in Source's .inc), so only ranges from 0 give
    // indices in [0, total).
    bool from_zero = true;
    for (const auto* vars : {&header.statics, &header.dynamics})
      for (const ComboVar& var : *vars) from_zero = from_zero && var.min == 0;
    for (const Combo& combo : EnumerateCombos(header)) {
      (void)ComboDefines(header, combo);
      (void)DescribeCombo(header, combo);
      if (from_zero) P9_FUZZ_CHECK(combo.index() >= 0 && combo.index() < total);
    }
    (void)GenerateIndexHeader("fuzz", header);
  }

  // Each line on its own as a SKIP expression, evaluated with small values.
  std::size_t start = 0;
  while (start <= source.size()) {
    std::size_t end = source.find('\n', start);
    if (end == std::string::npos) end = source.size();
    std::string error;
    if (const std::optional<SkipExpr> expr = ParseSkipExpr(source.substr(start, end - start), 1, &error)) {
      (void)expr->Evaluate({{"A", 1}, {"B", 0}, {"C", -1}, {"BIG", 2147483647}});
    }
    start = end + 1;
  }
  return 0;
}
