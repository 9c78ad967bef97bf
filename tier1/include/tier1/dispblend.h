// A displacement vertex's alpha as the blend WorldVertexTransition reads (Source: CDispVert::m_flAlpha
// and the VMF's dispinfo "alphas" rows, both 0..255, which the engine puts in the vertex colour's
// alpha as 0..1). Here because both readers use it: bspfile's drawn faces and vbsp's world mesh.
#pragma once

#include <algorithm>

namespace p9 {

// 0..255 -> 0..1; out-of-range values clamp, NaN reads as 0 (neither reader has diagnostics there).
inline float DisplacementBlend(double alpha) { return alpha > 0.0 ? static_cast<float>(std::min(alpha, 255.0) / 255.0) : 0.0f; }

}  // namespace p9
