#include "tier1/toolmaterials.h"

#include <algorithm>
#include <iterator>
#include <string>

#include "tier1/strtools.h"

namespace p9 {

bool IsNeverDrawnToolMaterial(std::string_view material) {
  static const char* const kTools[] = {
      "tools/toolsnodraw", "tools/toolsskip", "tools/toolshint", "tools/toolsclip", "tools/toolsplayerclip",
      "tools/toolsnpcclip", "tools/toolstrigger", "tools/toolsskybox", "tools/toolsskybox2d", "tools/toolsblocklight",
      "tools/toolsblockbullets", "tools/toolsblock_los", "tools/toolsinvisible", "tools/toolsinvisibleladder",
      "tools/toolsareaportal", "tools/toolsoccluder", "tools/toolsfog", "tools/toolsorigin", "tools/toolscontrolclip"};
  const std::string name = ToLowerForwardSlashes(material);
  return std::any_of(std::begin(kTools), std::end(kTools), [&](const char* tool) { return name == tool; });
}

}  // namespace p9
