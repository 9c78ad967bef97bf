// The tool materials: faces VBSP never emits as drawn surfaces (tools/toolsnodraw, toolsclip,
// toolstrigger, toolsskybox...). Source decides by the materials' %compile* keys; parallax9 by
// their names. Both map readers need it: the BSP reader drops such faces (a BSP compiled by
// another tool may still hold them) and the VMF compile skips such sides, so it sits below both.
#pragma once

#include <string_view>

namespace p9 {

// Case-insensitive, either slash.
bool IsNeverDrawnToolMaterial(std::string_view material);

}  // namespace p9
