// `parallax9 inspect MAP.bsp`, called by cmd_inspect.cpp for .bsp paths.
#pragma once

#include <string>

#include "command.h"

namespace p9::tools {

[[nodiscard]] int RunInspectBsp(const std::string& path, bool json);

}  // namespace p9::tools
