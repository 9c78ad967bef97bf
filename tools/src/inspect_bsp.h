// `parallax9 inspect MAP.bsp`, called by cmd_inspect.cpp for .bsp paths.
#pragma once

#include <string>
#include <vector>

#include "command.h"

namespace p9::tools {

// `games`: --game folders whose base VMTs the patches include (none: the pakfile alone).
[[nodiscard]] int RunInspectBsp(const std::string& path, bool json, const std::vector<std::string>& games);

}  // namespace p9::tools
