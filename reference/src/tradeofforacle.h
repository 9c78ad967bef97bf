// tradeoff's oracle columns (issue 27): per view and K, the oracle at the row's cubemap size and
// at the reference size against the reference; attached to every row of that view and K.
#pragma once

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "reference/oracle.h"
#include "reference/tradeoff.h"

namespace p9 {

struct ViewOracle {
  Image reflection;            // at the row's size
  ReflectionError error;       // at the row's size against the reference: the capture floor
  ReflectionError reference;   // at the reference size: what visibility leaves
};

// The oracles of one view at each K of `blends` (the pixel's sample from a kSampleOrigin render at
// that K); leaves the scene at K = 1. Empty, with `error` set, when a cube cannot be read.
std::map<int, ViewOracle> MeasureOracles(Renderer& renderer, const Camera& camera, const ReferenceView& reference,
                                         const std::vector<std::optional<CubeMips>>& cubes,
                                         const std::vector<std::optional<CubeMips>>& reference_cubes, const std::vector<int>& blends);

// Fills the oracle fields of rows [first, end) from their K's oracle.
void AttachOracle(std::vector<TradeoffResult>& rows, std::size_t first, const std::map<int, ViewOracle>& oracles);

}  // namespace p9
