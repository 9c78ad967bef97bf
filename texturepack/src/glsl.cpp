#include "texturepack/glsl.h"

#include <string>

#include "text.h"

namespace p9 {
namespace {

// The line is an #include of the geometry include: `#include "texturepack/geometry_texel.inc"`
// with any spaces around the tokens.
bool IsGeometryInclude(std::string_view line) {
  auto skip = [&] {
    while (!line.empty() && (line.front() == ' ' || line.front() == '\t')) line.remove_prefix(1);
  };
  skip();
  if (!line.starts_with('#')) return false;
  line.remove_prefix(1);
  skip();
  if (!line.starts_with("include")) return false;
  line.remove_prefix(7);
  skip();
  while (!line.empty() && (line.back() == ' ' || line.back() == '\t' || line.back() == '\r')) line.remove_suffix(1);
  return line.size() == kGeometryGlslIncludeName.size() + 2 && line.front() == '"' && line.back() == '"' &&
         line.substr(1, kGeometryGlslIncludeName.size()) == kGeometryGlslIncludeName;
}

}  // namespace

std::string InlineGeometryGlslInclude(std::string_view glsl) {
  std::string out;
  int line_number = 0;
  while (!glsl.empty()) {
    const std::size_t end = glsl.find('\n');
    const std::string_view line = glsl.substr(0, end);
    glsl.remove_prefix(end == std::string_view::npos ? glsl.size() : end + 1);
    ++line_number;
    if (IsGeometryInclude(line)) {
      out += GeometryGlslInclude();
      if (!out.ends_with('\n')) out += '\n';
      // Diagnostics after the include keep the including file's line numbers.
      out += texturepack_detail::Cat("#line ", line_number + 1, "\n");
    } else {
      out += line;
      out += '\n';
    }
  }
  return out;
}

}  // namespace p9
