// Per-vertex tangent frames for models whose files carry none (OBJ), for $bumpmap.
//
// Method (documented in docs/stdshaders.md "Bumped reflections"): Lengyel's ("Computing Tangent
// Space Basis Vectors for an Arbitrary Mesh", 2001), the one Source's studiomdl uses for SMD
// models (utils/studiomdl: CalcTriangleTangentSpace, mathlib_base.cpp): each triangle's s and t
// directions from its positions and uvs, summed at its three vertices; per vertex the summed s
// made perpendicular to the normal (Gram-Schmidt) is the tangent, and w = -1 when (n x tangent)
// points against the summed t (a mirrored uv layout), else +1. The uvs are D3D's (v = 0 at the
// image top), so t runs down the image, as a brush face's does (vbsp/worldmesh.h SideTangent).
#pragma once

#include "engine/props.h"

namespace p9 {

// Fills every vertex whose tangent.w is 0 (none given): a loader with tangents of its own (an MDL's
// VVD, w = +-1) keeps them. A vertex without a usable s direction (its triangles have degenerate
// uvs) gets some unit tangent perpendicular to its normal, never a zero one.
void ComputeMissingTangents(ModelMesh& mesh);

}  // namespace p9
