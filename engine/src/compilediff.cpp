#include "engine/compilediff.h"
#include "tier1/strtools.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <limits>
#include <set>

#include <glm/mat3x3.hpp>
#include <glm/matrix.hpp>


namespace p9 {
namespace {

// "maps/<map>/dev/floor_0_0_64" -> "dev/floor_0_0_64": both compiles put the map's own name
// first, and a VMF and its BSP need not share a file name.
std::string WithoutMapPrefix(const std::string& name) {
  const std::string lower = ToLowerForwardSlashes(name);
  if (lower.rfind("maps/", 0) != 0) return lower;
  const auto slash = lower.find('/', 5);
  return slash == std::string::npos ? lower : lower.substr(slash + 1);
}

// VBSP's (int) cast: towards zero. Clamped first, since a cast of an out-of-range double is undefined.
int Truncate(double v) { return static_cast<int>(std::trunc(std::clamp(v, -1e9, 1e9))); }
glm::ivec3 Truncate(const glm::dvec3& v) { return {Truncate(v.x), Truncate(v.y), Truncate(v.z)}; }

std::string Number(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.6g", v);
  return text;
}

double RowDifference(const ObbRows& a, const ObbRows& b) {
  double out = 0;
  for (int i = 0; i < 3; ++i)
    for (int c = 0; c < 4; ++c) out = std::max(out, std::abs(a[static_cast<std::size_t>(i)][c] - b[static_cast<std::size_t>(i)][c]));
  return out;
}

// The smallest RowDifference over the 48 ways of reordering and reversing `theirs`' rows.
double ReorderedRowDifference(const ObbRows& ours, const ObbRows& theirs) {
  std::array<std::size_t, 3> order = {0, 1, 2};
  double best = std::numeric_limits<double>::infinity();
  do {
    for (int flips = 0; flips < 8; ++flips) {
      ObbRows moved{};
      for (std::size_t r = 0; r < 3; ++r) {
        const glm::dvec4 row = theirs[order[r]];
        moved[r] = ((flips >> r) & 1) != 0 ? glm::dvec4(-glm::dvec3(row), 1.0 - row.w) : row;
      }
      best = std::min(best, RowDifference(ours, moved));
    }
  } while (std::next_permutation(order.begin(), order.end()));
  return best;
}

CompareSide OurSide(const CompiledMap& map, int index) {
  const auto i = static_cast<std::size_t>(index);
  const CubemapSample& sample = map.samples[i];
  CompareSide side;
  side.index = index;
  side.origin = sample.origin;
  side.size = sample.size;
  // The VPD holds what load reads back (rounded as stored); the sample is the fallback.
  const bool has_vpd = i < map.vpds.size();
  const ParallaxMode mode = has_vpd ? map.vpds[i].mode : sample.mode;
  side.mode = std::string(ParallaxModeName(mode));
  if (mode == ParallaxMode::kAabb || mode == ParallaxMode::kObb) side.obb_rows = has_vpd ? map.vpds[i].obb_rows : sample.obb_rows;
  for (const PatchedMaterial& m : map.materials)
    if (m.sample == index) side.materials.push_back(m.name);
  std::sort(side.materials.begin(), side.materials.end());
  return side;
}

CompareSide TheirSide(const BspMap& map, int index) {
  const BspCubemapSample& sample = map.cubemaps[static_cast<std::size_t>(index)];
  CompareSide side;
  side.index = index;
  side.origin = glm::dvec3(sample.origin);
  side.size = sample.size;
  const std::string texture = ToLowerForwardSlashes(sample.texture);
  for (const BspPatchedMaterial& m : map.materials) {
    if (ToLowerForwardSlashes(m.Param("$envmap")) != texture) continue;
    side.materials.push_back(m.name);
    // ReadEnvmapParallaxKeys decides, as load and the shaders do; its problems keep the first.
    const EnvmapParallaxKeys keys = m.Parallax();
    if (!keys.problems.empty() && side.rows_problem.empty()) side.rows_problem = m.name + " " + keys.problems.front();
    if (!keys.Corrected()) continue;
    if (!side.obb_rows) side.obb_rows = keys.rows;
    else if (RowDifference(*side.obb_rows, keys.rows) > kObbRowTolerance && side.rows_problem.empty())
      side.rows_problem = m.name + "'s rows differ from the sample's other materials'";
  }
  std::sort(side.materials.begin(), side.materials.end());
  side.mode = side.obb_rows ? "obb" : "none";  // the VDC's and Mapbase's VBSP write box rows or nothing
  return side;
}

void CompareMaterials(SampleComparison& s) {
  std::set<std::string> our_keys, their_keys;
  for (const std::string& m : s.ours->materials) our_keys.insert(WithoutMapPrefix(m));
  for (const std::string& m : s.theirs->materials) their_keys.insert(WithoutMapPrefix(m));
  for (const std::string& m : s.ours->materials)
    if (!their_keys.count(WithoutMapPrefix(m))) s.materials_only_ours.push_back(m);
  for (const std::string& m : s.theirs->materials)
    if (!our_keys.count(WithoutMapPrefix(m))) s.materials_only_theirs.push_back(m);
  auto list = [](const std::vector<std::string>& names) {
    std::string out;
    for (const std::string& n : names) out += (out.empty() ? "" : ", ") + n;
    return out;
  };
  if (!s.materials_only_ours.empty()) s.differences.push_back("materials only parallax9 binds: " + list(s.materials_only_ours));
  if (!s.materials_only_theirs.empty()) s.differences.push_back("materials only VBSP binds: " + list(s.materials_only_theirs));
}

void CompareRows(SampleComparison& s) {
  const CompareSide &ours = *s.ours, &theirs = *s.theirs;
  if (!theirs.rows_problem.empty()) s.differences.push_back("VBSP's OBB rows: " + theirs.rows_problem);
  if (ours.obb_rows && theirs.obb_rows) {
    s.row_difference = RowDifference(*ours.obb_rows, *theirs.obb_rows);
    s.reordered_row_difference = ReorderedRowDifference(*ours.obb_rows, *theirs.obb_rows);
    s.box_difference = ObbBoxDistance(*ours.obb_rows, *theirs.obb_rows);
    if (*s.row_difference <= kObbRowTolerance) return;
    const bool same_box = *s.reordered_row_difference <= kObbRowTolerance;
    s.differences.push_back("OBB rows differ by up to " + Number(*s.row_difference) +
                            (same_box ? " (the same box: rows in another order or direction)"
                                      : s.box_difference ? ", the boxes by " + Number(*s.box_difference) + " units" : ", a singular row set"));
  } else if (ours.obb_rows && theirs.rows_problem.empty()) {
    s.differences.push_back("OBB rows only in parallax9's compile (mode " + ours.mode + ")");
  } else if (theirs.obb_rows) {
    s.differences.push_back("OBB rows only in VBSP's materials (parallax9 mode " + ours.mode + ")");
  } else if (ours.mode != "none" && !theirs.materials.empty()) {
    s.differences.push_back("parallax9 corrects in " + ours.mode + " mode; VBSP's materials carry no OBB rows");
  }
}

SampleComparison CompareMatched(CompareSide ours, CompareSide theirs, const glm::ivec3& origin) {
  SampleComparison s;
  s.origin = origin;
  s.ours = std::move(ours);
  s.theirs = std::move(theirs);
  if (s.ours->size != s.theirs->size)
    s.differences.push_back("size: parallax9 " + std::to_string(s.ours->size) + " px, VBSP " + std::to_string(s.theirs->size) + " px");
  CompareMaterials(s);
  CompareRows(s);
  return s;
}

}  // namespace

std::optional<double> ObbBoxDistance(const ObbRows& a, const ObbRows& b) {
  // unit = M p + t, so p = M^-1 (unit - t) for the eight corners of [0,1]^3.
  auto corners = [](const ObbRows& rows) -> std::optional<std::array<glm::dvec3, 8>> {
    glm::dmat3 m(0.0);
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) m[c][r] = rows[static_cast<std::size_t>(r)][c];
    const double det = glm::determinant(m);
    if (!std::isfinite(det) || std::abs(det) < std::numeric_limits<double>::min()) return std::nullopt;
    const glm::dmat3 inv = glm::inverse(m);
    const glm::dvec3 t(rows[0].w, rows[1].w, rows[2].w);
    std::array<glm::dvec3, 8> out{};
    for (int k = 0; k < 8; ++k) out[static_cast<std::size_t>(k)] = inv * (glm::dvec3(k & 1, (k >> 1) & 1, (k >> 2) & 1) - t);
    return out;
  };
  const auto ca = corners(a), cb = corners(b);
  if (!ca || !cb) return std::nullopt;
  double out = 0;
  for (const auto& [from, to] : {std::pair{&*ca, &*cb}, std::pair{&*cb, &*ca}})
    for (const glm::dvec3& p : *from) {
      double nearest = std::numeric_limits<double>::infinity();
      for (const glm::dvec3& q : *to) nearest = std::min(nearest, glm::distance(p, q));
      out = std::max(out, nearest);
    }
  return out;
}

CompileComparison CompareCompiles(const CompiledMap& ours, const BspMap& theirs) {
  CompileComparison out;
  out.our_map = ours.name;
  out.their_map = theirs.name;
  std::vector<bool> taken(theirs.cubemaps.size(), false);
  for (std::size_t i = 0; i < ours.samples.size(); ++i) {
    const glm::ivec3 origin = Truncate(ours.samples[i].origin);
    CompareSide our_side = OurSide(ours, static_cast<int>(i));
    std::size_t j = 0;
    while (j < theirs.cubemaps.size() && (taken[j] || theirs.cubemaps[j].origin != origin)) ++j;
    if (j == theirs.cubemaps.size()) {
      SampleComparison s;
      s.origin = origin;
      s.ours = std::move(our_side);
      s.differences.push_back("only in parallax9's compile");
      out.samples.push_back(std::move(s));
      ++out.only_ours;
      continue;
    }
    taken[j] = true;
    out.samples.push_back(CompareMatched(std::move(our_side), TheirSide(theirs, static_cast<int>(j)), origin));
    ++(out.samples.back().Same() ? out.same : out.differ);
  }
  std::set<std::string> textures;
  for (std::size_t j = 0; j < theirs.cubemaps.size(); ++j) {
    textures.insert(ToLowerForwardSlashes(theirs.cubemaps[j].texture));
    if (taken[j]) continue;
    SampleComparison s;
    s.origin = theirs.cubemaps[j].origin;
    s.theirs = TheirSide(theirs, static_cast<int>(j));
    s.differences.push_back("only in VBSP's BSP");
    out.samples.push_back(std::move(s));
    ++out.only_theirs;
  }
  // Patches without $envmap (VBSP also patches e.g. world vertex transitions) are not about cubemaps.
  for (const BspPatchedMaterial& m : theirs.materials)
    if (const std::string envmap = ToLowerForwardSlashes(m.Param("$envmap")); !envmap.empty() && !textures.count(envmap)) out.unbound_theirs.push_back(m.name);
  return out;
}

}  // namespace p9
