// Source-style shader combos: `// STATIC:` / `// DYNAMIC:` / `// SKIP:` headers and the combo
// index exactly as Source's generated .inc files compute it (mixed radix in declaration order,
// dynamic combos first with multiplier 1, static combos scaled by the dynamic combo count, values
// not offset by their minimum).
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "shadercompile/diagnostic.h"
#include "shadercompile/profile.h"

namespace p9 {

struct ComboVar {
  std::string name;
  int min = 0;
  int max = 0;
  std::string default_expr;  // `[=expr]`: set by the index class's constructor; empty = must be set
  int line = 0;
  int count() const { return max - min + 1; }
};

// A parsed `// SKIP:` expression over `$NAME`s.
class SkipExpr {
 public:
  struct Node;
  SkipExpr();
  SkipExpr(std::shared_ptr<const Node> root, std::string text, int line);
  // Evaluates with `values` (name -> value); unknown names are 0, as in Source's preprocessor.
  std::int64_t Evaluate(const std::map<std::string, int>& values) const;
  const std::string& text() const { return text_; }
  int line() const { return line_; }

 private:
  std::shared_ptr<const Node> root_;
  std::string text_;
  int line_ = 0;
};

// Parses `expr` (operators $NAME, integers, ! * / + - < > <= >= == != && || and parentheses).
// Returns nullopt and sets `error` on a syntax error.
[[nodiscard]] std::optional<SkipExpr> ParseSkipExpr(const std::string& expr, int line, std::string* error);

struct ComboHeader {
  std::vector<ComboVar> statics;   // declaration order
  std::vector<ComboVar> dynamics;  // declaration order
  std::vector<SkipExpr> skips;
  std::optional<Profile> declared_profile;  // `// PROFILE: ps_3_0`

  std::int64_t DynamicCount() const;  // product of dynamic ranges
  std::int64_t StaticCount() const;
  std::int64_t TotalCount() const { return DynamicCount() * StaticCount(); }
  // Multipliers as in Source's .inc: dynamic start at 1, static start at DynamicCount().
  std::vector<std::int64_t> DynamicMultipliers() const;
  std::vector<std::int64_t> StaticMultipliers() const;
};

// Parses the combo header of `source` for `profile`: lines tagged `[ps20b]`, `[vs30]`... apply only
// to that profile, `[XBOX]` lines never, `[PC]` always. Diagnostics use Rule::kGlslang-free codes
// P9050.. (see docs/validator.md). `profile` may be empty before the declared profile is known.
ComboHeader ParseComboHeader(const std::string& source, const std::string& file, std::optional<Profile> profile,
                             std::vector<ShaderDiagnostic>* diagnostics);

// One combination of values, in declaration order (statics, dynamics).
struct Combo {
  std::vector<int> static_values;
  std::vector<int> dynamic_values;
  std::int64_t static_index = 0;   // Σ static multiplier × value (what _Static_Index::GetIndex returns)
  std::int64_t dynamic_index = 0;  // Σ dynamic multiplier × value
  std::int64_t index() const { return static_index + dynamic_index; }
};

// Every combo in enumeration order (dynamic varies fastest), with skipped ones removed.
std::vector<Combo> EnumerateCombos(const ComboHeader& header);
bool IsSkipped(const ComboHeader& header, const Combo& combo);

// -D NAME=VALUE defines for a combo (every static and dynamic variable).
std::vector<std::pair<std::string, std::string>> ComboDefines(const ComboHeader& header, const Combo& combo);

// "FLASHLIGHT=1 NUM_LIGHTS=2", for diagnostics.
std::string DescribeCombo(const ComboHeader& header, const Combo& combo);

// C++ header with `<shader>_Static_Index` / `<shader>_Dynamic_Index`: range-checked setters and a
// GetIndex() that aborts, naming the variable, when a combo without default was never set.
std::string GenerateIndexHeader(const std::string& shader_name, const ComboHeader& header);

}  // namespace p9
