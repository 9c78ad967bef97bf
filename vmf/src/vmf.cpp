#include "vmf/vmf.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "tier1/keyvalues.h"

namespace p9 {
namespace {

// Blocks vbsp does not compile (LoadMapFile skips them, and `hidden` wraps hidden objects).
bool IsSkippedBlock(std::string_view name) {
  for (const char* skipped : {"hidden", "editor", "visgroup", "visgroups", "cameras", "cordon", "cordons", "viewsettings",
                              "versioninfo", "group"})
    if (EqualsIgnoreCase(name, skipped)) return true;
  return false;
}

struct Context {
  const std::string& file;
  Diagnostics& diagnostics;
  int entity_id = 0;
  int solid_id = 0;
  int side_id = 0;

  void Error(const std::string& message) const {
    std::string where = "entity " + std::to_string(entity_id);
    if (solid_id) where += " solid " + std::to_string(solid_id);
    if (side_id) where += " side " + std::to_string(side_id);
    diagnostics.Error({file, 0, 0}, where + ": " + message);
  }
};

int ParseId(const KeyValues& block, const Context& context) {
  const KeyValues* id = block.FindKey("id");
  if (id == nullptr) return 0;
  const auto value = ParseFiniteNumber(id->GetValue());
  if (!value || *value != std::floor(*value) || std::fabs(*value) > 2147483647.0) {
    context.Error(block.GetName() + " id " + QuoteForMessage(id->GetValue()) + " is not an integer");
    return 0;
  }
  return static_cast<int>(*value);
}

// Splits "(a b c) (d e f) (g h i)" or "[a b c d] s" into numbers, ignoring brackets.
std::optional<std::vector<double>> Numbers(std::string_view text) {
  std::string cleaned(text);
  for (char& c : cleaned)
    if (c == '(' || c == ')' || c == '[' || c == ']') c = ' ';
  std::istringstream in(cleaned);
  std::vector<double> out;
  std::string token;
  while (in >> token) {
    const auto value = ParseFiniteNumber(token);
    if (!value) return std::nullopt;
    out.push_back(*value);
  }
  return out;
}

bool ParsePlane(const KeyValues& side, VmfSide& out, const Context& context) {
  const KeyValues* plane = side.FindKey("plane");
  if (plane == nullptr) {
    context.Error("side has no \"plane\"");
    return false;
  }
  const auto numbers = Numbers(plane->GetValue());
  if (!numbers || numbers->size() != 9) {
    context.Error("\"plane\" " + QuoteForMessage(plane->GetValue()) + " is not three points \"(x y z) (x y z) (x y z)\"");
    return false;
  }
  for (std::size_t p = 0; p < 3; ++p) out.points[p] = {(*numbers)[p * 3], (*numbers)[p * 3 + 1], (*numbers)[p * 3 + 2]};
  return true;
}

void ParseAxis(const KeyValues& side, const char* key, VmfTextureAxis& out, const Context& context) {
  const KeyValues* axis = side.FindKey(key);
  if (axis == nullptr) return;  // Hammer always writes them; vbsp tolerates their absence
  const auto numbers = Numbers(axis->GetValue());
  if (!numbers || numbers->size() != 5) {
    context.Error(std::string("\"") + key + "\" " + QuoteForMessage(axis->GetValue()) + " is not \"[x y z shift] scale\"");
    return;
  }
  out = {{(*numbers)[0], (*numbers)[1], (*numbers)[2]}, (*numbers)[3], (*numbers)[4]};
}

// Source's displacement sizes (MIN_MAP_DISP_POWER..MAX_MAP_DISP_POWER in bspfile.h).
constexpr int kMinDispPower = 2;
constexpr int kMaxDispPower = 4;

// One `dispinfo` number key; false (reported) when present but not a finite number.
bool DispNumber(const KeyValues& block, const char* key, double& out, const Context& context) {
  const KeyValues* kv = block.FindKey(key);
  if (kv == nullptr) return true;
  const auto value = ParseFiniteNumber(kv->GetValue());
  if (!value) {
    context.Error(std::string("dispinfo \"") + key + "\" " + QuoteForMessage(kv->GetValue()) +
                  " is not a number; the displacement is left out");
    return false;
  }
  out = *value;
  return true;
}

// The rows of one per-vertex block ("normals", "distances"...): each "rowN" (N < size) holds
// `size` values of `width` numbers. vbsp's loaders (LoadDispNormalsKeyCallback...) work the same
// way; rows the block leaves out stay zero. Other keys are ignored, as vbsp does.
bool DispRows(const KeyValues& dispinfo, const char* name, std::size_t size, std::size_t width, std::vector<double>& out,
              const Context& context) {
  out.assign(size * size * width, 0.0);
  const KeyValues* block = dispinfo.FindKey(name);
  if (block == nullptr) return true;
  const std::string what = std::string("dispinfo ") + name + " ";
  for (const KeyValues& row : block->SubKeys()) {
    const std::string& key = row.GetName();
    if (key.size() < 3 || !EqualsIgnoreCase(std::string_view(key).substr(0, 3), "row")) continue;
    const auto index = ParseFiniteNumber(std::string_view(key).substr(3));
    if (!index || *index != std::floor(*index) || *index < 0 || *index >= static_cast<double>(size)) {
      context.Error(what + "key " + QuoteForMessage(key) + " is not row0..row" + std::to_string(size - 1) +
                    "; the displacement is left out");
      return false;
    }
    const std::size_t expected = size * width;
    std::vector<double> numbers;
    std::istringstream tokens(row.GetValue());
    for (std::string token; tokens >> token;) {
      const auto value = ParseFiniteNumber(token);
      if (!value) {
        context.Error(what + key + " value " + QuoteForMessage(token) + " is not a finite number; the displacement is left out");
        return false;
      }
      numbers.push_back(*value);
    }
    if (numbers.size() != expected) {
      context.Error(what + key + " " + QuoteForMessage(row.GetValue()) + " has " + std::to_string(numbers.size()) +
                    " numbers, not " + std::to_string(expected) + (width == 3 ? " (" + std::to_string(size) + " triples)" : "") +
                    "; the displacement is left out");
      return false;
    }
    std::copy(numbers.begin(), numbers.end(), out.begin() + static_cast<std::ptrdiff_t>(static_cast<std::size_t>(*index) * expected));
  }
  return true;
}

std::vector<glm::dvec3> Triples(const std::vector<double>& numbers) {
  std::vector<glm::dvec3> out(numbers.size() / 3);
  for (std::size_t i = 0; i < out.size(); ++i) out[i] = {numbers[i * 3], numbers[i * 3 + 1], numbers[i * 3 + 2]};
  return out;
}

// vbsp's LoadDispInfoCallback: power, startposition, elevation, subdiv, flags and the per-vertex
// blocks. Anything malformed is reported and the displacement (only) is dropped.
std::optional<VmfDispInfo> ParseDispInfo(const KeyValues& block, const Context& context) {
  VmfDispInfo disp;
  const KeyValues* power = block.FindKey("power");
  const auto power_value = power ? ParseFiniteNumber(power->GetValue()) : std::nullopt;
  if (!power_value || *power_value != std::floor(*power_value) || *power_value < kMinDispPower ||
      *power_value > kMaxDispPower) {
    context.Error("dispinfo power " + (power ? QuoteForMessage(power->GetValue()) : std::string("(missing)")) +
                  " is not 2, 3 or 4; the displacement is left out");
    return std::nullopt;
  }
  disp.power = static_cast<int>(*power_value);
  if (const KeyValues* start = block.FindKey("startposition")) {
    const auto numbers = Numbers(start->GetValue());
    if (!numbers || numbers->size() != 3) {
      context.Error("dispinfo startposition " + QuoteForMessage(start->GetValue()) +
                    " is not \"[x y z]\"; the displacement is left out");
      return std::nullopt;
    }
    disp.start_position = {(*numbers)[0], (*numbers)[1], (*numbers)[2]};
  }
  double subdiv = 0, flags = 0;
  if (!DispNumber(block, "elevation", disp.elevation, context) || !DispNumber(block, "subdiv", subdiv, context) ||
      !DispNumber(block, "flags", flags, context))
    return std::nullopt;
  if (flags != std::floor(flags) || std::fabs(flags) > 2147483647.0) {
    context.Error("dispinfo flags " + QuoteForMessage(block.GetString("flags")) +
                  " is not an integer; the displacement is left out");
    return std::nullopt;
  }
  disp.subdiv = subdiv != 0;
  disp.flags = static_cast<int>(flags);
  const auto size = static_cast<std::size_t>(disp.VertsPerSide());
  std::vector<double> normals, offsets, offset_normals;
  if (!DispRows(block, "normals", size, 3, normals, context) || !DispRows(block, "distances", size, 1, disp.distances, context) ||
      !DispRows(block, "offsets", size, 3, offsets, context) ||
      !DispRows(block, "offset_normals", size, 3, offset_normals, context) ||
      !DispRows(block, "alphas", size, 1, disp.alphas, context))
    return std::nullopt;
  disp.normals = Triples(normals);
  disp.offsets = Triples(offsets);
  disp.offset_normals = Triples(offset_normals);
  return disp;
}

std::optional<VmfSide> ParseSide(const KeyValues& block, Context& context) {
  VmfSide side;
  side.id = ParseId(block, context);
  context.side_id = side.id;
  if (!ParsePlane(block, side, context)) return std::nullopt;
  side.material = block.GetString("material");
  ParseAxis(block, "uaxis", side.uaxis, context);
  ParseAxis(block, "vaxis", side.vaxis, context);
  side.rotation = block.GetFloat("rotation");
  side.lightmapscale = block.GetInt("lightmapscale", 16);
  side.smoothing_groups = block.GetInt("smoothing_groups");
  if (const KeyValues* dispinfo = block.FindKey("dispinfo"); dispinfo != nullptr && dispinfo->IsBlock()) {
    side.has_dispinfo = true;
    side.dispinfo = ParseDispInfo(*dispinfo, context);
  } else if (dispinfo != nullptr) {
    side.has_dispinfo = true;
    context.Error("\"dispinfo\" " + QuoteForMessage(dispinfo->GetValue()) + " is not a block; the displacement is left out");
  }
  return side;
}

VmfSolid ParseSolid(const KeyValues& block, Context& context) {
  VmfSolid solid;
  context.solid_id = 0;
  solid.id = ParseId(block, context);
  context.solid_id = solid.id;
  for (const KeyValues& child : block.SubKeys()) {
    if (!child.IsBlock() || !EqualsIgnoreCase(child.GetName(), "side")) continue;
    if (auto side = ParseSide(child, context)) solid.sides.push_back(std::move(*side));
  }
  context.side_id = 0;
  context.solid_id = 0;
  return solid;
}

VmfEntity ParseEntity(const KeyValues& block, Context& context) {
  VmfEntity entity;
  context.entity_id = 0;
  entity.id = ParseId(block, context);
  context.entity_id = entity.id;
  for (const KeyValues& child : block.SubKeys()) {
    if (!child.IsBlock()) {
      entity.keys.push_back({child.GetName(), child.GetValue()});
    } else if (EqualsIgnoreCase(child.GetName(), "solid")) {
      entity.solids.push_back(ParseSolid(child, context));
    } else if (EqualsIgnoreCase(child.GetName(), "connections")) {
      for (const KeyValues& output : child.SubKeys()) entity.connections.push_back({output.GetName(), output.GetValue()});
    }  // editor, hidden, group...: not compiled
  }
  entity.classname = std::string(entity.GetOr("classname", ""));
  return entity;
}

}  // namespace

std::optional<std::string_view> VmfEntity::Get(std::string_view key) const {
  for (const VmfKeyValue& kv : keys)
    if (EqualsIgnoreCase(kv.key, key)) return kv.value;
  return std::nullopt;
}

std::string_view VmfEntity::GetOr(std::string_view key, std::string_view fallback) const {
  return Get(key).value_or(fallback);
}

std::optional<VmfMap> LoadVmfFromBuffer(const std::string& name, std::string_view text, Diagnostics& diagnostics) {
  KeyValues root;
  // Syntax errors are in `diagnostics` already, and a map with some is still read as far as it
  // parsed (every later problem is reported too), so the result is not needed here.
  static_cast<void>(root.LoadFromBuffer(name, text, &diagnostics));
  VmfMap map;
  map.file = name;
  Context context{map.file, diagnostics};
  bool have_world = false;
  for (const KeyValues& block : root.SubKeys()) {
    if (!block.IsBlock() || IsSkippedBlock(block.GetName())) continue;
    if (EqualsIgnoreCase(block.GetName(), "world")) {
      map.world = ParseEntity(block, context);
      have_world = true;
    } else if (EqualsIgnoreCase(block.GetName(), "entity")) {
      map.entities.push_back(ParseEntity(block, context));
    }
  }
  if (!have_world) {
    diagnostics.Error({name, 0, 0}, "no \"world\" block: not a VMF map");
    return std::nullopt;
  }
  return map;
}

std::optional<VmfMap> LoadVmf(const std::filesystem::path& path, Diagnostics& diagnostics) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    diagnostics.Error({path.string(), 0, 0}, "cannot read the map (no such file)");
    return std::nullopt;
  }
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  if (!in && !in.eof()) {
    diagnostics.Error({path.string(), 0, 0}, "cannot read the map");
    return std::nullopt;
  }
  return LoadVmfFromBuffer(path.string(), text.str(), diagnostics);
}

}  // namespace p9
