// `parallax9 inspect MODEL.mdl`, called by cmd_inspect.cpp for .mdl paths (docs/studio.md).
#pragma once

#include <string>
#include <vector>

namespace p9::tools {

// `games`: --game folders whose files the model's siblings fall back to and its materials are
// found in (none: the folder tree the model is in).
[[nodiscard]] int RunInspectMdl(const std::string& path, bool json, const std::vector<std::string>& games);

[[nodiscard]] bool IsMdlPath(const std::string& path);

}  // namespace p9::tools
