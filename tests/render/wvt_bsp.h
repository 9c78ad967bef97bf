// The compiled map of WorldVertexTransitionTest (worldvertextransition_test.cpp), built in its own
// file: bsp_builders.h and vtf_writer.h cannot share one (their `Bytes` names collide).
#pragma once

#include <cstddef>
#include <vector>

namespace p9::test {

// A BSP 20 whose one face, the wall x = 64 facing -x (y, z in -64..64, material test/blend), is a
// power-2 displacement with corner 0 at (64, 64, 64), flat, with CDispVert alphas
// alpha(r, c) = `alpha_step` (r + c); a worldspawn entity and nothing else.
std::vector<std::byte> WvtDisplacementBsp(float alpha_step);

}  // namespace p9::test
