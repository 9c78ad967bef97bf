// CompileMap + WriteCompiledMap on a generated map: a 26 x 26 grid of boxes (676 solids, 4,056
// sides) with a reflective material, 16 cubemap samples with aabb, obb, convex and concave
// volumes. The goal is a compile under 1 s (docs/performance.md).
#include <benchmark/benchmark.h>

#include <cmath>
#include <fstream>

#include "vbsp/mapcompile.h"

namespace p9 {
namespace {

VmfSolid Box(int& next_id, glm::dvec3 lo, glm::dvec3 hi, const std::string& material, double yaw = 0) {
  const double c = std::cos(yaw), s = std::sin(yaw);
  const glm::dvec3 centre = (lo + hi) * 0.5;
  auto t = [&](glm::dvec3 p) {
    const glm::dvec3 d = p - centre;
    return centre + glm::dvec3(c * d.x - s * d.y, s * d.x + c * d.y, d.z);
  };
  VmfSolid solid{next_id++, {}};
  const glm::dvec3 pts[6][3] = {{{lo.x, hi.y, hi.z}, {hi.x, hi.y, hi.z}, {hi.x, lo.y, hi.z}}, {{lo.x, lo.y, lo.z}, {hi.x, lo.y, lo.z}, {hi.x, hi.y, lo.z}},
                                {{lo.x, hi.y, hi.z}, {lo.x, lo.y, hi.z}, {lo.x, lo.y, lo.z}}, {{hi.x, hi.y, lo.z}, {hi.x, lo.y, lo.z}, {hi.x, lo.y, hi.z}},
                                {{hi.x, hi.y, hi.z}, {lo.x, hi.y, hi.z}, {lo.x, hi.y, lo.z}}, {{hi.x, lo.y, lo.z}, {lo.x, lo.y, lo.z}, {lo.x, lo.y, hi.z}}};
  for (const auto& p : pts) {
    VmfSide side;
    side.id = next_id++;
    side.points = {t(p[0]), t(p[1]), t(p[2])};
    side.material = material;
    solid.sides.push_back(side);
  }
  return solid;
}

VmfMap GeneratedMap() {
  VmfMap map;
  map.file = "bench.vmf";
  map.world.classname = "worldspawn";
  int id = 1;
  for (int x = 0; x < 26; ++x)
    for (int y = 0; y < 26; ++y)
      map.world.solids.push_back(Box(id, {x * 160.0, y * 160.0, 0}, {x * 160.0 + 128, y * 160.0 + 128, 64 + (x + y) % 5 * 16}, "dev/shiny"));
  for (int i = 0; i < 16; ++i) {
    VmfEntity volume;
    volume.id = id++;
    volume.classname = "parallax_obb";
    volume.keys = {{"targetname", "v" + std::to_string(i)}};
    const glm::dvec3 lo(i * 256.0, 0, 0), hi(i * 256.0 + 192, 192, 128);
    if (i % 4 == 3) {
      volume.solids = {Box(id, lo, {lo.x + 96, hi.y, hi.z}, "tools/toolstrigger"), Box(id, {lo.x, lo.y, lo.z}, {hi.x, lo.y + 64, hi.z}, "tools/toolstrigger")};
    } else {
      volume.solids = {Box(id, lo, hi, "tools/toolstrigger", i % 4 == 1 ? 0.4 : 0.0)};
      if (i % 4 == 2) {  // a corner cut off: a convex, non-box volume
        VmfSide cut;
        cut.id = id++;
        cut.points = {hi - glm::dvec3(0, 0, 40), hi - glm::dvec3(0, 40, 0), hi - glm::dvec3(40, 0, 0)};
        cut.material = "tools/toolstrigger";
        volume.solids[0].sides.push_back(cut);
      }
    }
    map.entities.push_back(volume);
    VmfEntity cubemap;
    cubemap.id = id++;
    cubemap.classname = "env_cubemap";
    cubemap.keys = {{"origin", std::to_string(i * 256 + 32) + " 32 32"}, {"parallaxobb", "v" + std::to_string(i)}};
    map.entities.push_back(cubemap);
  }
  return map;
}

std::filesystem::path Game() {
  const auto game = std::filesystem::temp_directory_path() / "p9_compile_bench_game";
  std::filesystem::create_directories(game / "materials" / "dev");
  std::ofstream(game / "materials" / "dev" / "shiny.vmt") << "LightmappedGeneric { $basetexture dev/shiny $envmap env_cubemap }";
  return game;
}

void BM_CompileMap(benchmark::State& state) {
  const VmfMap map = GeneratedMap();
  const CompileOptions options{{Game()}};
  std::size_t sides = 0;
  for (const auto& s : map.world.solids) sides += s.sides.size();
  CompiledMap compiled;
  for (auto _ : state) {
    Diagnostics d;
    compiled = CompileMap(map, options, d);
    benchmark::DoNotOptimize(compiled.faces.data());
    if (d.HasErrors()) state.SkipWithError(d.ToString().c_str());
  }
  state.counters["world_sides"] = static_cast<double>(sides);
  state.counters["patched_materials"] = static_cast<double>(compiled.materials.size());
  state.counters["geometry_rows"] = compiled.geometry.rows;
}
BENCHMARK(BM_CompileMap)->Unit(benchmark::kMillisecond);

void BM_CompileAndWrite(benchmark::State& state) {
  const VmfMap map = GeneratedMap();
  const CompileOptions options{{Game()}};
  const auto out = std::filesystem::temp_directory_path() / "p9_compile_bench_out";
  for (auto _ : state) {
    Diagnostics d;
    const CompiledMap compiled = CompileMap(map, options, d);
    if (!WriteCompiledMap(compiled, out).empty()) state.SkipWithError("write failed");
  }
}
BENCHMARK(BM_CompileAndWrite)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace p9

BENCHMARK_MAIN();
