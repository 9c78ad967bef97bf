#include "shadercompile/combo.h"

#include <regex>
#include <charconv>
#include <limits>
#include <set>
#include <sstream>
#include <string_view>

namespace p9 {
namespace {

// Tags after a declaration: `[ps20b]`, `[PC]`, `[=default]`.
struct Tags {
  std::vector<std::string> profiles;
  bool excluded = false;  // [XBOX], [X360], [PS3]: other platforms
  std::string default_expr;
};

Tags ParseTags(std::string rest, std::string* remainder) {
  static const std::regex kTag(R"(\[\s*([^\]]*?)\s*\])");
  Tags tags;
  std::smatch match;
  std::string kept;
  while (std::regex_search(rest, match, kTag)) {
    kept += match.prefix().str();
    const std::string tag = match[1];
    if (!tag.empty() && tag[0] == '=') tags.default_expr = std::regex_replace(tag.substr(1), std::regex(R"(^\s+|\s+$)"), "");
    else if (ParseProfile(tag)) tags.profiles.push_back(tag);
    else if (tag == "XBOX" || tag == "X360" || tag == "PS3" || tag == "ps2x") tags.excluded = tag != "ps2x";
    rest = match.suffix();
  }
  if (remainder) *remainder = kept + rest;
  return tags;
}

bool Applies(const Tags& tags, std::optional<Profile> profile) {
  if (tags.excluded) return false;
  if (tags.profiles.empty() || !profile) return true;
  for (const std::string& tag : tags.profiles) {
    if (ParseProfile(tag) == profile) return true;
  }
  return false;
}

void Report(std::vector<ShaderDiagnostic>* out, const std::string& file, int line, Rule rule, std::string message,
            ShaderSeverity severity = ShaderSeverity::kError) {
  if (out) out->push_back({file, line, 1, severity, rule, std::move(message)});
}

// A combo bound as written ("-?\d+"), or nullopt when it does not fit in an int.
std::optional<int> ParseBound(const std::string& text) {
  int value = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec != std::errc() || end != text.data() + text.size()) return std::nullopt;
  return value;
}

// `// STATIC`, `// DYNAMIC`, `// SKIP` or `// PROFILE` after optional blanks: the only lines the
// header regexes below can match (checked without a regex, so other lines cost nothing).
bool IsComboLine(std::string_view line) {
  std::size_t i = line.find_first_not_of(" \t\r\f\v");
  if (i == std::string_view::npos || line.compare(i, 2, "//") != 0) return false;
  i = line.find_first_not_of(" \t\r\f\v", i + 2);
  if (i == std::string_view::npos) return false;
  for (std::string_view word : {"STATIC", "DYNAMIC", "SKIP", "PROFILE"}) {
    if (line.compare(i, word.size(), word) == 0) return true;
  }
  return false;
}

// Far longer than any real header line, short enough for the regex matcher's recursion.
constexpr std::size_t kMaxComboLineLength = 4096;

// Source's generated index classes return the combo index as an int.
constexpr std::int64_t kMaxComboCount = std::numeric_limits<std::int32_t>::max();

std::int64_t Product(const std::vector<ComboVar>& vars) {
  std::int64_t product = 1;
  for (const ComboVar& var : vars) product *= var.count();
  return product;
}

std::vector<std::int64_t> Multipliers(const std::vector<ComboVar>& vars, std::int64_t first) {
  std::vector<std::int64_t> multipliers;
  for (const ComboVar& var : vars) {
    multipliers.push_back(first);
    first *= var.count();
  }
  return multipliers;
}

}  // namespace

std::int64_t ComboHeader::DynamicCount() const { return Product(dynamics); }
std::int64_t ComboHeader::StaticCount() const { return Product(statics); }
std::vector<std::int64_t> ComboHeader::DynamicMultipliers() const { return Multipliers(dynamics, 1); }
std::vector<std::int64_t> ComboHeader::StaticMultipliers() const { return Multipliers(statics, DynamicCount()); }

ComboHeader ParseComboHeader(const std::string& source, const std::string& file, std::optional<Profile> profile,
                             std::vector<ShaderDiagnostic>* diagnostics) {
  static const std::regex kVar(R"(^\s*//\s*(STATIC|DYNAMIC)\s*:\s*\"([A-Za-z_][A-Za-z0-9_]*)\"\s*\"\s*(-?\d+)\s*\.\.\s*(-?\d+)\s*\"(.*)$)");
  static const std::regex kSkip(R"(^\s*//\s*SKIP\s*:(.*)$)");
  static const std::regex kProfile(R"(^\s*//\s*PROFILE\s*:\s*(\S+)\s*$)");
  static const std::regex kNoColon(R"(^\s*//\s*(STATIC|DYNAMIC|SKIP)\b\s*[^:\s])");
  ComboHeader header;
  std::set<std::string> names;
  std::istringstream in(source);
  std::string line;
  std::smatch m;
  std::vector<std::pair<std::string, int>> skip_texts;
  for (int number = 1; std::getline(in, line); ++number) {
    if (!IsComboLine(line)) continue;
    // libstdc++'s regex matcher recurses per character: bound the line before matching.
    if (line.size() > kMaxComboLineLength) {
      Report(diagnostics, file, number, Rule::kComboSyntax,
             "combo line is longer than " + std::to_string(kMaxComboLineLength) + " characters (" + std::to_string(line.size()) + "); the line is ignored");
      continue;
    }
    if (std::regex_match(line, m, kProfile)) {
      header.declared_profile = ParseProfile(m[1].str());
      if (!header.declared_profile) Report(diagnostics, file, number, Rule::kComboSyntax, "unknown profile '" + m[1].str() + "'");
      if (!profile) profile = header.declared_profile;
    } else if (std::regex_match(line, m, kVar)) {
      const Tags tags = ParseTags(m[5], nullptr);
      if (!Applies(tags, profile)) continue;
      const std::optional<int> min = ParseBound(m[3]), max = ParseBound(m[4]);
      if (!min || !max) {
        Report(diagnostics, file, number, Rule::kComboRange, "range \"" + m[3].str() + ".." + m[4].str() + "\" does not fit in an int");
        continue;
      }
      ComboVar var{m[2], *min, *max, tags.default_expr, number};
      if (var.max < var.min) {
        Report(diagnostics, file, number, Rule::kComboRange, "range \"" + m[3].str() + ".." + m[4].str() + "\" is empty");
        continue;
      }
      // Every count and product below stays within int64 once the total is capped here.
      const std::int64_t count = std::int64_t{var.max} - var.min + 1;
      const std::int64_t total = Product(header.statics) * Product(header.dynamics);
      if (count > kMaxComboCount / total) {
        Report(diagnostics, file, number, Rule::kComboRange,
               "combo '" + var.name + "' makes more than " + std::to_string(kMaxComboCount) + " combos");
        continue;
      }
      if (!names.insert(var.name).second) {
        Report(diagnostics, file, number, Rule::kComboRange, "combo '" + var.name + "' is declared twice for this profile");
        continue;
      }
      (m[1] == "STATIC" ? header.statics : header.dynamics).push_back(var);
    } else if (std::regex_match(line, m, kSkip)) {
      std::string expr;
      const Tags tags = ParseTags(m[1], &expr);
      if (Applies(tags, profile)) skip_texts.emplace_back(expr, number);
    } else if (std::regex_search(line, m, kNoColon)) {
      Report(diagnostics, file, number, Rule::kComboSyntax,
             "'" + m[1].str() + "' needs a colon (\"// " + m[1].str() + ": ...\"); the line is ignored", ShaderSeverity::kWarning);
    }
  }
  // SKIP may name combos declared after it, so parse skips once all names are known.
  for (const auto& [text, number] : skip_texts) {
    std::string error;
    auto expr = ParseSkipExpr(text, number, &error);
    if (!expr) {
      Report(diagnostics, file, number, Rule::kComboSyntax, "SKIP: " + error);
      continue;
    }
    static const std::regex kName(R"(\$([A-Za-z_][A-Za-z0-9_]*))");
    for (auto it = std::sregex_iterator(text.begin(), text.end(), kName); it != std::sregex_iterator(); ++it) {
      if (!names.count((*it)[1].str())) Report(diagnostics, file, number, Rule::kComboSyntax, "SKIP names unknown combo '$" + (*it)[1].str() + "'");
    }
    header.skips.push_back(*expr);
  }
  return header;
}

bool IsSkipped(const ComboHeader& header, const Combo& combo) {
  std::map<std::string, int> values;
  for (std::size_t i = 0; i < header.statics.size(); ++i) values[header.statics[i].name] = combo.static_values[i];
  for (std::size_t i = 0; i < header.dynamics.size(); ++i) values[header.dynamics[i].name] = combo.dynamic_values[i];
  for (const SkipExpr& skip : header.skips) {
    if (skip.Evaluate(values) != 0) return true;
  }
  return false;
}

std::vector<Combo> EnumerateCombos(const ComboHeader& header) {
  const auto dyn_mult = header.DynamicMultipliers();
  const auto static_mult = header.StaticMultipliers();
  std::vector<Combo> combos;
  const std::int64_t total = header.TotalCount();
  for (std::int64_t n = 0; n < total; ++n) {
    Combo combo;
    std::int64_t rest = n;
    auto digits = [&rest](const std::vector<ComboVar>& vars, const std::vector<std::int64_t>& mult,
                          std::vector<int>& values, std::int64_t& index) {
      for (std::size_t i = 0; i < vars.size(); ++i) {
        const int value = vars[i].min + static_cast<int>(rest % vars[i].count());
        rest /= vars[i].count();
        values.push_back(value);
        index += mult[i] * value;  // not offset by min: Source's .inc does the same
      }
    };
    digits(header.dynamics, dyn_mult, combo.dynamic_values, combo.dynamic_index);
    digits(header.statics, static_mult, combo.static_values, combo.static_index);
    if (!IsSkipped(header, combo)) combos.push_back(std::move(combo));
  }
  return combos;
}

std::vector<std::pair<std::string, std::string>> ComboDefines(const ComboHeader& header, const Combo& combo) {
  std::vector<std::pair<std::string, std::string>> defines;
  for (std::size_t i = 0; i < header.statics.size(); ++i)
    defines.emplace_back(header.statics[i].name, std::to_string(combo.static_values[i]));
  for (std::size_t i = 0; i < header.dynamics.size(); ++i)
    defines.emplace_back(header.dynamics[i].name, std::to_string(combo.dynamic_values[i]));
  return defines;
}

std::string DescribeCombo(const ComboHeader& header, const Combo& combo) {
  std::string text;
  for (const auto& [name, value] : ComboDefines(header, combo)) text += (text.empty() ? "" : " ") + name + "=" + value;
  return text.empty() ? "no combos" : text;
}

}  // namespace p9
