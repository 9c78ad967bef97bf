#include "tier1/faultpoint.h"

#include <atomic>
#include <charconv>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace p9 {
namespace {

struct FaultSpec {
  bool armed = false;
  std::string name;
  long hit = 0;  // 1-based
};

std::atomic<long> seen_hits{0};

// Parses P9_FAULT_INJECT=name:N once.
const FaultSpec& Spec() {
  static const FaultSpec spec = [] {
    FaultSpec s;
    const char* value = std::getenv("P9_FAULT_INJECT");
    if (value == nullptr || *value == '\0') return s;
    const std::string_view text(value);
    const std::size_t colon = text.rfind(':');
    long n = 0;
    const char* first = colon == std::string_view::npos ? nullptr : text.data() + colon + 1;
    const char* last = text.data() + text.size();
    if (colon == 0 || first == nullptr || std::from_chars(first, last, n).ptr != last || first == last || n < 1) {
      std::fprintf(stderr, "parallax9: warning: P9_FAULT_INJECT=%s is not NAME:N with N >= 1; ignored\n", value);
      return s;
    }
    s.armed = true;
    s.name = std::string(text.substr(0, colon));
    s.hit = n;
    return s;
  }();
  return spec;
}

}  // namespace

void FaultPoint(std::string_view name) {
  const FaultSpec& spec = Spec();
  if (!spec.armed || name != spec.name) return;
  if (seen_hits.fetch_add(1, std::memory_order_relaxed) + 1 == spec.hit) std::raise(SIGKILL);
}

}  // namespace p9
