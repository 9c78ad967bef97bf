// KeyValues text (tier1): LoadFromBuffer with #include/#base served from the same input, then the
// round trip the header promises (Save then Load gives the same tree).
//
// Input: the main file, optionally followed by "//==next-file==" lines and the text of a.txt, then
// of b.txt (so seeds can say #include "a.txt" and #base "b.txt").
#include <cstddef>
#include <cstdint>

#include "fuzz_util.h"
#include "tier1/keyvalues.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace p9;
  const std::vector<std::string_view> files = fuzz::SplitFiles(fuzz::AsText(data, size), "//==next-file==", 3);
  KeyValuesOptions options;
  options.read_file = [&files](const std::filesystem::path& path) -> std::optional<std::string> {
    const std::string name = path.filename().string();
    if (name == "a.txt" && files.size() > 1) return std::string(files[1]);
    if (name == "b.txt" && files.size() > 2) return std::string(files[2]);
    return std::nullopt;
  };
  // A first byte 'E' turns escapes off (Source's default for most files).
  options.escapes = !(size > 0 && data[0] == 'E');

  KeyValues kv;
  Diagnostics diagnostics;
  const bool loaded = kv.LoadFromBuffer("fuzz.txt", files[0], &diagnostics, options);
  P9_FUZZ_CHECK(loaded == !diagnostics.HasErrors());  // true exactly when no error was reported
  for (const Diagnostic& d : diagnostics.All()) {
    P9_FUZZ_CHECK(!d.message.empty());
    P9_FUZZ_CHECK(d.where.line >= 0 && d.where.column >= 0);
  }
  (void)kv.GetString("a/b/c");
  (void)kv.GetInt("x");
  (void)kv.GetFloat("y");

  // Whatever was built is written, and the writer's text reads back to the same tree.
  KeyValuesWriteOptions write;
  write.escapes = true;
  const std::string saved = kv.SaveToString(write);
  KeyValues again;
  Diagnostics again_diagnostics;
  KeyValuesOptions reread;
  reread.escapes = true;
  reread.read_file = [](const std::filesystem::path&) -> std::optional<std::string> { return std::nullopt; };
  const bool ok = again.LoadFromBuffer("saved.txt", saved, &again_diagnostics, reread);
  if (!ok) {
    std::fprintf(stderr, "%s\n---\n%s\n", again_diagnostics.ToString().c_str(), saved.c_str());
    fuzz::Fail("saved KeyValues text does not load again");
  }
  P9_FUZZ_CHECK(again.SaveToString(write) == saved);
  return 0;
}
