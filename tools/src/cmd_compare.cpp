// `parallax9 compare MAP.vmf MAP.bsp [--game DIR]... [--json]`: parallax9's compile of a VMF next
// to the BSP VBSP made from it, per cubemap sample (engine/compilediff.h; docs/compile.md
// "parallax9's compile next to VBSP's"). Differences are the output, not a failure: exit 0.
#include <cstdio>

#include <nlohmann/json.hpp>

#include "command.h"
#include "engine/compilediff.h"
#include "error_style.h"

namespace p9::tools {
namespace {

using Json = nlohmann::ordered_json;

std::string Num(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.9g", v);
  return text;
}

std::string Vec3Text(const glm::dvec3& v) { return "(" + Num(v.x) + " " + Num(v.y) + " " + Num(v.z) + ")"; }
std::string RowText(const glm::dvec4& r) { return "[" + Num(r.x) + " " + Num(r.y) + " " + Num(r.z) + " " + Num(r.w) + "]"; }

Json RowsJson(const std::optional<ObbRows>& rows) {
  if (!rows) return nullptr;
  Json out = Json::array();
  for (const glm::dvec4& r : *rows) out.push_back({r.x, r.y, r.z, r.w});
  return out;
}

Json SideJson(const std::optional<CompareSide>& side) {
  if (!side) return nullptr;
  Json out = {{"index", side->index},     {"origin", {side->origin.x, side->origin.y, side->origin.z}},
              {"size", side->size},       {"mode", side->mode},
              {"materials", side->materials}, {"obb_rows", RowsJson(side->obb_rows)}};
  if (!side->rows_problem.empty()) out["obb_rows_problem"] = side->rows_problem;
  return out;
}

Json OptionalJson(const std::optional<double>& v) { return v ? Json(*v) : Json(nullptr); }

Json ComparisonJson(const CompileComparison& c, const std::string& vmf, const std::string& bsp) {
  Json samples = Json::array();
  for (const SampleComparison& s : c.samples)
    samples.push_back({{"origin", {s.origin.x, s.origin.y, s.origin.z}},
                       {"verdict", s.Same() ? "same" : "differs"},
                       {"differences", s.differences},
                       {"parallax9", SideJson(s.ours)},
                       {"vbsp", SideJson(s.theirs)},
                       {"materials_only_parallax9", s.materials_only_ours},
                       {"materials_only_vbsp", s.materials_only_theirs},
                       {"obb_row_difference", OptionalJson(s.row_difference)},
                       {"obb_reordered_row_difference", OptionalJson(s.reordered_row_difference)},
                       {"obb_box_difference", OptionalJson(s.box_difference)}});
  return {{"vmf", vmf},
          {"bsp", bsp},
          {"map", {{"parallax9", c.our_map}, {"vbsp", c.their_map}}},
          {"samples", samples},
          {"vbsp_unbound_materials", c.unbound_theirs},
          {"summary", {{"same", c.same}, {"differ", c.differ}, {"only_parallax9", c.only_ours}, {"only_vbsp", c.only_theirs}}}};
}

void PrintPair(const char* what, const std::string& ours, const std::string& theirs) {
  std::printf("  %-10s parallax9 %-30s VBSP %s\n", what, ours.c_str(), theirs.c_str());
}

void PrintSample(const SampleComparison& s) {
  std::printf("sample (%d %d %d): %s\n", s.origin.x, s.origin.y, s.origin.z,
              s.Same() ? "same" : !s.ours ? "only in VBSP's BSP" : !s.theirs ? "only in parallax9's compile" : "differs");
  auto side = [](const std::optional<CompareSide>& x, auto field) { return x ? field(*x) : std::string("-"); };
  PrintPair("origin", side(s.ours, [](const CompareSide& x) { return Vec3Text(x.origin); }),
            side(s.theirs, [](const CompareSide& x) { return Vec3Text(x.origin); }));
  PrintPair("size", side(s.ours, [](const CompareSide& x) { return std::to_string(x.size) + " px"; }),
            side(s.theirs, [](const CompareSide& x) { return std::to_string(x.size) + " px"; }));
  PrintPair("mode", side(s.ours, [](const CompareSide& x) { return x.mode; }), side(s.theirs, [](const CompareSide& x) { return x.mode; }));
  for (const auto& [name, x] : {std::pair{"parallax9", &s.ours}, std::pair{"VBSP", &s.theirs}}) {
    if (!*x) continue;
    for (const std::string& m : (*x)->materials) std::printf("  material   %-9s %s\n", name, m.c_str());
    if ((*x)->materials.empty()) std::printf("  material   %-9s (none binds the sample)\n", name);
  }
  for (std::size_t r = 0; r < 3; ++r) {
    const auto row = [r](const CompareSide& x) { return x.obb_rows ? RowText((*x.obb_rows)[r]) : std::string("-"); };
    if ((s.ours && s.ours->obb_rows) || (s.theirs && s.theirs->obb_rows))
      PrintPair(("obb row " + std::to_string(r + 1)).c_str(), side(s.ours, row), side(s.theirs, row));
  }
  if (s.row_difference)
    std::printf("  largest OBB row difference %s (reordered %s), boxes %s units apart\n", Num(*s.row_difference).c_str(),
                Num(*s.reordered_row_difference).c_str(), s.box_difference ? Num(*s.box_difference).c_str() : "?");
  if (s.ours && s.theirs)
    for (const std::string& d : s.differences) std::printf("  differs: %s\n", d.c_str());
}

void PrintText(const CompileComparison& c, const std::string& vmf, const std::string& bsp) {
  std::printf("%s (parallax9's compile, map %s) next to %s (VBSP's, map %s)\n", vmf.c_str(), c.our_map.c_str(), bsp.c_str(),
              c.their_map.c_str());
  for (const SampleComparison& s : c.samples) PrintSample(s);
  for (const std::string& m : c.unbound_theirs) std::printf("VBSP material %s: its $envmap names no sample of the BSP\n", m.c_str());
  std::printf("%zu samples: %d same, %d differ, %d only in parallax9's compile, %d only in VBSP's BSP\n", c.samples.size(), c.same,
              c.differ, c.only_ours, c.only_theirs);
}

int RunCompare(const std::string& vmf_path, const std::string& bsp_path, const std::vector<std::string>& games, bool json) {
  for (const std::string& path : {vmf_path, bsp_path})
    if (const std::string problem = InputProblem(path, false); !problem.empty()) {
      CommandError("compare", QuoteValue(path) + ": " + problem);
      return kExitFailed;
    }
  Diagnostics diagnostics;
  const auto vmf = LoadVmf(vmf_path, diagnostics);
  const std::size_t vmf_errors = diagnostics.ErrorCount();
  auto bsp = vmf ? ReadBspMap(bsp_path, diagnostics) : std::nullopt;
  // VBSP's patches resolved with the game's base VMTs, as load resolves them.
  // A game that cannot be mounted is an error already reported; the patches keep the pakfile's reading.
  if (bsp) static_cast<void>(ResolvePatchedMaterials(*bsp, std::vector<std::filesystem::path>(games.begin(), games.end()), diagnostics));
  const std::size_t bsp_errors = diagnostics.ErrorCount() - vmf_errors;
  CompileOptions options;
  options.games.assign(games.begin(), games.end());
  std::optional<CompiledMap> ours;
  if (vmf && bsp) ours = CompileMap(*vmf, options, diagnostics);
  for (const Diagnostic& d : diagnostics.All()) std::fprintf(stderr, "%s\n", d.ToString().c_str());
  if (!vmf || !bsp) {
    CommandError("compare", QuoteValue(!vmf ? vmf_path : bsp_path) + ": cannot be read as a " + (!vmf ? "VMF" : "BSP"));
    return kExitFailed;
  }
  const CompileComparison comparison = CompareCompiles(*ours, *bsp);
  if (json) std::printf("%s\n", ComparisonJson(comparison, vmf_path, bsp_path).dump(2).c_str());
  else PrintText(comparison, vmf_path, bsp_path);
  // A file read only in part (solids or lumps dropped) may hide samples or materials: the
  // comparison is printed, but it is not a clean run. Compile errors are the map's, not the file's.
  for (const auto& [path, errors] : {std::pair{&vmf_path, vmf_errors}, std::pair{&bsp_path, bsp_errors}})
    if (errors > 0) {
      CommandError("compare", QuoteValue(*path) + ": read with " + std::to_string(errors) +
                                  " errors (above); the comparison may miss what was dropped");
      return kExitFailed;
    }
  return kExitOk;
}

const bool registered = RegisterCommand({[](CLI::App& app) {
  auto* sub = app.add_subcommand(
      "compare",
      "Compile a VMF the parallax9 way and set it next to the BSP VBSP made from it: per cubemap sample (matched by integer "
      "origin) the origin, size, patched materials and OBB rows on each side, and whether they differ. Exit 0 whenever both "
      "files were read (differences are the output), 1 when one cannot be read, 2 on usage errors. docs/compile.md");
  auto vmf = std::make_shared<std::string>();
  auto bsp = std::make_shared<std::string>();
  auto games = std::make_shared<std::vector<std::string>>();
  auto json = std::make_shared<bool>(false);
  sub->add_option("vmf", *vmf, "Hammer map (.vmf) parallax9 compiles")->required();
  sub->add_option("bsp", *bsp, "The BSP VBSP compiled from it")->required();
  sub->add_option("--game", *games, "Game folder holding materials/ for parallax9's compile (repeatable)");
  sub->add_flag("--json", *json, "Machine-readable output (schema: docs/compile.md)");
  return std::function<int()>([=] { return RunCompare(*vmf, *bsp, *games, *json); });
}});

}  // namespace
}  // namespace p9::tools
