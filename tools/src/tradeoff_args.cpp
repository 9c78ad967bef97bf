// The options of `parallax9 tradeoff`, shared with `parallax9 sweep` (tradeoff_args.h).
#include "tradeoff_args.h"

#include <algorithm>
#include <cstdio>
#include <sstream>

#include "error_style.h"

namespace p9::tools {
namespace {

// --cubemap-sizes: face sizes 1..2048 separated by commas, each once (a size listed twice would
// measure the same rows twice).
bool ParseSizes(const std::string& text, std::vector<int>& sizes) {
  std::istringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    try {
      std::size_t used = 0;
      const int n = std::stoi(item, &used);
      if (used != item.size() || n < 1 || n > 2048 || std::find(sizes.begin(), sizes.end(), n) != sizes.end()) return false;
      sizes.push_back(n);
    } catch (const std::exception&) {
      return false;
    }
  }
  return !sizes.empty() && text.back() != ',';
}

// --blend: sample counts 1..4 separated by commas, each once; empty when fine, else what is wrong
// with which item.
std::string ParseBlends(const std::string& text, std::vector<int>& blends) {
  const std::string whole = "--blend " + QuoteValue(text);
  std::istringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    int n = 0;
    try {
      std::size_t used = 0;
      n = std::stoi(item, &used);
      if (used != item.size()) n = 0;
    } catch (const std::exception&) {
      n = 0;
    }
    if (n < 1 || n > 4) return whole + ": " + QuoteValue(item) + " is not a sample count 1..4 (a list like 1,2,4)";
    if (std::find(blends.begin(), blends.end(), n) != blends.end()) return whole + ": " + QuoteValue(item) + " is listed twice";
    blends.push_back(n);
  }
  if (blends.empty() || text.back() == ',') return whole + " is not a list of sample counts 1..4 separated by commas";
  return {};
}

std::string Absolute(const std::string& path) {
  std::error_code ec;
  const std::filesystem::path a = std::filesystem::absolute(path, ec);
  return ec ? path : a.lexically_normal().string();
}

// A folder that is not a compile output (maps/<map>.json) stands for every .bsp and .vmf under it,
// sorted; empty when it has none.
std::vector<std::string> ExpandMapFolder(const std::string& folder) {
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(std::filesystem::path(folder) / "maps", ec))
    if (entry.path().extension() == ".json") return {folder};
  std::vector<std::string> maps;
  for (std::filesystem::recursive_directory_iterator it(folder, ec), end; !ec && it != end; it.increment(ec)) {
    std::string ext = it->path().extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](char c) { return static_cast<char>(std::tolower(static_cast<unsigned char>(c))); });
    if (it->is_regular_file(ec) && (ext == ".bsp" || ext == ".vmf")) maps.push_back(it->path().string());
  }
  std::sort(maps.begin(), maps.end());
  return maps;
}

}  // namespace

void AddTradeoffOptions(CLI::App& sub, TradeoffArgs& a) {
  sub.add_option("input", a.inputs, "Hammer maps (.vmf), compiled maps (.bsp: their baked and parallax9's rebuilt cubemaps as separate scenes) or compile output folders (default: the bundled scenes)");
  sub.add_option("--game", a.games, "Game directory: its gameinfo.txt SearchPaths (loose folders and VPKs), else the folder itself (repeatable)")->check(CLI::ExistingDirectory);
  sub.add_option("--camera-entity", a.views, "Views: camera entity targetnames (repeatable; default view_main); with several maps each map takes those it has");
  sub.add_option("--cubemap-sizes", a.sizes, "Cubemap face sizes, comma-separated, each once")->capture_default_str();
  sub.add_option("--size", a.image_size, "Image size WxH")->capture_default_str();
  // 0: untimed (rows carry zero frame times and the plot shows slots), for accuracy studies and
  // for sweeps over nodes whose speeds differ, where frame times would not compare.
  const CLI::Validator frames(
      [](std::string& value) -> std::string {
        int n = -1;
        try {
          std::size_t used = 0;
          n = std::stoi(value, &used);
          if (used != value.size()) n = -1;
        } catch (const std::exception&) {
          n = -1;
        }
        return n == 0 || (n >= 10 && n <= 1000) ? std::string() : std::string("not 0 (untimed) or a number of frames 10..1000");
      },
      "0 or 10..1000");
  sub.add_option("--frames", a.frames, "Timed frames per mode (median, min, max); 0: no timing")->check(frames)->capture_default_str();
  sub.add_option("--warmup", a.warmup, "Untimed frames before timing")->check(CLI::Range(0, 100))->capture_default_str();
  sub.add_option("--blend", a.blends, "Most cubemap samples blended per pixel, one row per K for every mode (1..4, comma-separated)")
      ->capture_default_str();
  sub.add_option("--prop-path", a.prop_path,
                 "NAME:X1,Y1,Z1:X2,Y2,Z2:STEPS: move the prop NAME along the line in STEPS positions (camera with it) at K = 1 and each "
                 "K > 1 of --blend, and report how much its reflection changes per step");
  sub.add_option("--cache", a.cache, "Where maps are compiled and cubemaps built (default: DIR/.p9cache)");
}

std::string ParseTradeoffArgs(const TradeoffArgs& a, const std::filesystem::path& default_cache, TradeoffOptions& options) {
  options.cubemap_sizes.clear();
  if (!ParseSizes(a.sizes, options.cubemap_sizes))
    return "--cubemap-sizes " + QuoteValue(a.sizes) + " is not a list of sizes 1..2048 separated by commas, each once";
  options.blends.clear();
  if (std::string problem = ParseBlends(a.blends, options.blends); !problem.empty()) return problem;
  if (!a.prop_path.empty()) {
    std::string problem;
    options.prop_path = ParsePropPath(a.prop_path, problem);
    if (!options.prop_path) return problem;
  }
  char x = 0;
  std::istringstream size_in(a.image_size);
  if (!(size_in >> options.width >> x >> options.height) || x != 'x' || size_in.peek() != EOF || options.width < 1 || options.height < 1 ||
      options.width > 4096 || options.height > 4096)
    return "--size " + QuoteValue(a.image_size) + " is not WxH";
  if (a.frames != 0 && (a.frames < 10 || a.frames > 1000))
    return "--frames " + QuoteValue(std::to_string(a.frames)) + " is not 0 (untimed) or a number of frames 10..1000";
  if (a.warmup < 0 || a.warmup > 100) return "--warmup " + QuoteValue(std::to_string(a.warmup)) + " is not in 0..100";
  for (const std::string& g : a.games)
    if (std::error_code ec; !std::filesystem::is_directory(g, ec)) return "--game " + QuoteValue(g) + " is not a folder";
  if (a.inputs.empty()) {
    options.inputs = BundledScenes();
    options.games = {BundledGame()};
  } else {
    options.inputs.clear();
    options.games.clear();
    for (const std::string& input : a.inputs) {
      if (std::error_code ec; !std::filesystem::is_directory(input, ec)) {
        options.inputs.emplace_back(input);
        continue;
      }
      const std::vector<std::string> maps = ExpandMapFolder(input);
      if (maps.empty()) return "the folder " + QuoteValue(input) + " is neither a compile output nor holds any .bsp or .vmf";
      options.inputs.insert(options.inputs.end(), maps.begin(), maps.end());
    }
  }
  options.games.insert(options.games.end(), a.games.begin(), a.games.end());
  if (!a.views.empty()) options.views = a.views;
  options.time_frames = a.frames > 0;
  options.frames = a.frames > 0 ? a.frames : options.frames;
  options.warmup_frames = a.warmup;
  options.cache = a.cache.empty() ? default_cache : std::filesystem::path(a.cache);
  return {};
}

std::string TradeoffCommandLine(const TradeoffArgs& a, const std::string& out) {
  std::string command_line = "parallax9 tradeoff";
  for (const std::string& i : a.inputs) command_line += " " + i;
  for (const std::string& g : a.games) command_line += " --game " + g;
  for (const std::string& v : a.views) command_line += " --camera-entity " + v;
  command_line += " --cubemap-sizes " + a.sizes + " --size " + a.image_size + " --frames " + std::to_string(a.frames);
  if (a.blends != "1") command_line += " --blend " + a.blends;
  if (!a.prop_path.empty()) command_line += " --prop-path " + a.prop_path;
  return command_line + " --out " + out;
}

nlohmann::json TradeoffArgsJson(const TradeoffArgs& a) {
  nlohmann::json games = nlohmann::json::array();
  for (const std::string& g : a.games) games.push_back(Absolute(g));
  return {{"game", games},          {"cubemap-sizes", a.sizes}, {"size", a.image_size},        {"frames", a.frames},
          {"warmup", a.warmup},     {"blend", a.blends},        {"prop-path", a.prop_path},    {"cache", a.cache.empty() ? a.cache : Absolute(a.cache)}};
}

std::string TradeoffArgsFromJson(const nlohmann::json& options, TradeoffArgs& a) {
  if (!options.is_object()) return "\"options\" is " + options.dump() + ", not an object";
  const TradeoffArgs defaults;
  const nlohmann::json keys = TradeoffArgsJson(defaults);
  for (const auto& [key, value] : options.items())
    if (!keys.contains(key)) return "\"options\" has the unknown key \"" + key + "\"";
  for (const auto& [key, model] : keys.items()) {
    if (!options.contains(key)) return "\"options\" has no \"" + key + "\"";
    const nlohmann::json& v = options.at(key);
    const bool fits = model.is_array() ? v.is_array() && std::all_of(v.begin(), v.end(), [](const nlohmann::json& e) { return e.is_string(); })
                                       : model.is_string() ? v.is_string() : v.is_number_integer();
    if (!fits)
      return "\"options\": \"" + key + "\": " + v.dump() + " is not " +
             (model.is_array() ? "a list of paths" : model.is_string() ? "a string" : "a whole number");
  }
  a.games = options.at("game").get<std::vector<std::string>>();
  a.sizes = options.at("cubemap-sizes").get<std::string>();
  a.image_size = options.at("size").get<std::string>();
  a.blends = options.at("blend").get<std::string>();
  a.prop_path = options.at("prop-path").get<std::string>();
  a.cache = options.at("cache").get<std::string>();
  const auto whole = [&](const char* key, int& to) -> std::string {
    const nlohmann::json& v = options.at(key);
    if (!v.is_number_integer() || v.get<long long>() < -1000000 || v.get<long long>() > 1000000)
      return std::string("\"options\": \"") + key + "\": " + v.dump() + " is out of range";
    to = v.get<int>();
    return {};
  };
  if (std::string e = whole("frames", a.frames); !e.empty()) return e;
  return whole("warmup", a.warmup);
}

}  // namespace p9::tools
