// The entity lump: `{ "key" "value" ... }` blocks, NUL-terminated (Source's MapEntity_ParseAllEntities).
// tier1's KeyValues reader wants a name before each block, so "entity" is inserted before every
// top-level '{' on the same line: line numbers in its messages are the lump's (columns on a
// line with a '{' shift by 9).
#include <optional>

#include "context.h"
#include "tier1/keyvalues.h"

namespace p9::bsp {
namespace {

// Inserts `"entity" ` before each '{' outside quotes and // comments at brace depth 0.
std::string NameBlocks(std::string_view text) {
  std::string out;
  out.reserve(text.size() + text.size() / 8);
  int depth = 0;
  bool quoted = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (quoted) {
      quoted = c != '"';
    } else if (c == '"') {
      quoted = true;
    } else if (c == '/' && i + 1 < text.size() && text[i + 1] == '/') {
      const std::size_t end = text.find('\n', i);
      const std::size_t stop = end == std::string_view::npos ? text.size() : end;
      out.append(text.substr(i, stop - i));
      i = stop - 1;
      continue;
    } else if (c == '{') {
      if (depth++ == 0) out += "\"entity\" ";
    } else if (c == '}' && depth > 0) {
      --depth;
    }
    out += c;
  }
  return out;
}

}  // namespace

void ReadEntities(ParseContext& context) {
  const std::vector<std::byte>& bytes = context.lumps[kLumpEntities];
  std::string_view text(reinterpret_cast<const char*>(bytes.data()), bytes.size());
  while (!text.empty() && text.back() == '\0') text.remove_suffix(1);
  if (text.empty()) return;

  KeyValuesOptions options;
  options.escapes = false;  // entity values are raw (Source's entity parser knows no escapes)
  options.conditional_symbols = {};
  options.read_file = [](const std::filesystem::path&) -> std::optional<std::string> { return std::nullopt; };  // never the disk
  KeyValues root;
  const std::string resource = context.name + "(lump 0 entities)";
  (void)root.LoadFromBuffer(resource, NameBlocks(text), &context.diagnostics, options);  // syntax errors are diagnostics already

  const std::size_t limit = LumpLimit(kLumpEntities);
  for (const KeyValues& block : root.SubKeys()) {
    if (!block.IsBlock()) {
      context.Error(kLumpEntities, "text outside any { } block (" + QuoteForMessage(block.GetName()) + ") is ignored");
      continue;
    }
    if (context.file.entities.size() == limit) {
      context.Error(kLumpEntities, "more than " + std::to_string(limit) + " entities are over Source's limit (MAX_MAP_ENTITIES); the rest are dropped");
      break;
    }
    BspEntity entity;
    for (const KeyValues& key : block.SubKeys()) {
      if (key.IsBlock()) {
        context.Error(kLumpEntities, "entity " + std::to_string(context.file.entities.size()) + ": nested block " +
                                         QuoteForMessage(key.GetName()) + " is ignored (entity keys are \"key\" \"value\" pairs)");
        continue;
      }
      entity.keys.emplace_back(key.GetName(), key.GetValue());
    }
    context.file.entities.push_back(std::move(entity));
  }
}

}  // namespace p9::bsp

namespace p9 {

std::string_view BspEntity::Get(std::string_view key) const {
  for (const auto& [k, v] : keys)
    if (KeyNameEquals(k, key)) return v;
  return {};
}

}  // namespace p9
