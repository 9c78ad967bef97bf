// How far the storage precision moves a row's geometry, in world units.
#pragma once

#include "texturepack/pack.h"

namespace p9 {

struct GeometryPrecisionError {
  // Worst-case displacement of the stored geometry from the exact one within `radius` of the
  // sample origin: for triangles the largest vertex displacement |stored - exact|; for planes
  // the largest distance, over points q of an exact plane with |q| <= radius, from q to the stored
  // plane: (|n' - n| * radius + |d' - d|) / |n'|.
  double position = 0.0;
  double normal = 0.0;    // planes: largest |n' - n| (unitless)
  double distance = 0.0;  // planes: largest |d' - d|
  double radius = 0.0;    // the radius used
};

// The error `precision` introduces for `row`, from the actual rounding of the values the packer
// stores (the values are rounded here exactly as PackGeometry rounds them). radius <= 0 means: for
// planes the largest |distance from the origin| among the row's planes, for triangles the largest
// vertex distance (reported only; triangle errors do not depend on it). Rows with non-finite or
// zero-normal input report 0 (PackGeometry refuses them).
GeometryPrecisionError RowPrecisionError(const GeometryRowInput& row, GeometryPrecision precision, double radius = 0.0);

}  // namespace p9
