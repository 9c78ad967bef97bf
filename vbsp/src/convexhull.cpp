#include "vbsp/convexhull.h"

#include <cstdio>
#include <cstdlib>

extern "C" {
#include <libqhull_r/qhull_ra.h>
}

namespace p9 {
namespace {

// Qhull reports through a FILE*; a memory stream keeps its message for our diagnostic.
class MessageStream {
 public:
  MessageStream() : file_(open_memstream(&buffer_, &size_)) {}
  ~MessageStream() {
    if (file_) std::fclose(file_);
    std::free(buffer_);
  }
  MessageStream(const MessageStream&) = delete;
  MessageStream& operator=(const MessageStream&) = delete;
  FILE* file() const { return file_; }
  std::string FirstLine() {
    if (!file_) return "qhull failed";
    std::fflush(file_);
    std::string text(buffer_ ? buffer_ : "", size_);
    const auto start = text.find_first_not_of(" \n");
    if (start == std::string::npos) return "qhull failed";
    return text.substr(start, text.find('\n', start) - start);
  }

 private:
  char* buffer_ = nullptr;
  std::size_t size_ = 0;
  FILE* file_;
};

}  // namespace

ConvexHullResult ConvexHullPlanes(const std::vector<glm::dvec3>& points) {
  ConvexHullResult result;
  if (points.size() < 4) {
    result.error = "a hull needs at least 4 points, got " + std::to_string(points.size());
    return result;
  }
  std::vector<coordT> coords;
  coords.reserve(points.size() * 3);
  for (const glm::dvec3& p : points) coords.insert(coords.end(), {p.x, p.y, p.z});
  MessageStream errors;
  qhT qh_storage;
  qhT* qh = &qh_storage;
  qh_zero(qh, errors.file());
  char command[] = "qhull";  // default options: coplanar facets merged (C-0)
  const int exit_code = qh_new_qhull(qh, 3, static_cast<int>(points.size()), coords.data(), False, command, nullptr, errors.file());
  if (exit_code == 0) {
    facetT* facet;
    FORALLfacets {
      result.planes.push_back({glm::dvec3(facet->normal[0], facet->normal[1], facet->normal[2]), -facet->offset});
    }
  } else {
    result.error = errors.FirstLine();
  }
  qh_freeqhull(qh, !qh_ALL);
  int still_long = 0, total_long = 0;
  qh_memfreeshort(qh, &still_long, &total_long);
  return result;
}

}  // namespace p9
