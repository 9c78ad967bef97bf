// KeyValues2 reader: header, elements, typed attributes, arrays, inline and referenced elements.
// Element references are resolved after the whole file is read, since they may point forward.
#include "tier1/keyvalues2.h"

#include <optional>
#include <sstream>

#include "dmx_values.h"
#include "lexer.h"
#include "text_decode.h"

namespace p9 {
namespace {

constexpr int kMaxElementDepth = 256;

std::string Describe(const Token& token) {
  if (token.kind == TokenKind::End) return "end of file";
  return token.kind == TokenKind::Text ? QuoteForMessage(token.text) : "'" + token.text + "'";
}

struct PendingRef {
  DmElement* owner;
  std::size_t attribute;
  std::size_t value;
  std::string id;
  Token at;
};

class Kv2Reader {
 public:
  Kv2Reader(Lexer& lexer, DmxDocument& document, Diagnostics& diagnostics)
      : lexer_(lexer), document_(document), diagnostics_(diagnostics) {}

  void ReadTopLevel();
  void ResolveReferences();

 private:
  Token Take();
  void PutBack(Token token) { peeked_ = std::move(token); }
  void Error(const Token& at, const std::string& message) { diagnostics_.Error(lexer_.Where(at), message); }
  void SkipBalanced(const Token& open);
  DmElement* ReadElement(const std::string& type, int depth);
  void ReadBody(DmElement& element, const Token& open, int depth);
  void ReadAttribute(DmElement& element, const Token& name, int depth);
  void ReadElementArray(DmElement& element, const std::string& name, int depth);
  void ReadValueArray(DmElement& element, const std::string& name, DmTypeName type);
  // Before an attribute given twice is replaced: references still to resolve into the old value
  // would land in the new one (another type, maybe fewer values).
  void ForgetPending(const DmElement& element, std::string_view name);
  std::optional<Token> ExpectText(const std::string& what);
  bool Expect(TokenKind kind, const std::string& what);

  Lexer& lexer_;
  DmxDocument& document_;
  Diagnostics& diagnostics_;
  std::optional<Token> peeked_;
  std::vector<PendingRef> pending_;
  std::vector<std::pair<DmElement*, Token>> id_claims_;
  std::uint64_t placeholders_ = 0;
};

Token Kv2Reader::Take() {
  if (peeked_) {
    Token token = std::move(*peeked_);
    peeked_.reset();
    return token;
  }
  return lexer_.Next();
}

std::optional<Token> Kv2Reader::ExpectText(const std::string& what) {
  Token token = Take();
  if (token.kind == TokenKind::Text) return token;
  Error(token, "expected " + what + ", got " + Describe(token));
  PutBack(std::move(token));
  return std::nullopt;
}

bool Kv2Reader::Expect(TokenKind kind, const std::string& what) {
  Token token = Take();
  if (token.kind == kind) return true;
  Error(token, "expected " + what + ", got " + Describe(token));
  PutBack(std::move(token));
  return false;
}

// Skips to the brace or bracket matching `open`, iteratively.
void Kv2Reader::SkipBalanced(const Token& open) {
  int depth = 1;
  while (depth > 0) {
    const Token token = Take();
    if (token.kind == TokenKind::End) {
      Error(open, "expected this " + Describe(open) + " to be closed, got end of file");
      PutBack(token);
      return;
    }
    if (token.kind == TokenKind::OpenBrace || token.kind == TokenKind::OpenBracket) ++depth;
    if (token.kind == TokenKind::CloseBrace || token.kind == TokenKind::CloseBracket) --depth;
  }
}

void Kv2Reader::ReadTopLevel() {
  for (;;) {
    Token token = Take();
    if (token.kind == TokenKind::End) return;
    if (token.kind != TokenKind::Text) {
      Error(token, "expected an element type name, got " + Describe(token));
      if (token.kind == TokenKind::OpenBrace || token.kind == TokenKind::OpenBracket) SkipBalanced(token);
      continue;
    }
    if (DmElement* element = ReadElement(token.text, 1)) document_.AddRoot(element);
  }
}

// Reads "{ attributes }" after a type name. The element gets its id from its "id" attribute.
DmElement* Kv2Reader::ReadElement(const std::string& type, int depth) {
  Token open = Take();
  if (open.kind != TokenKind::OpenBrace) {
    Error(open, "expected '{' after element type " + QuoteForMessage(type) + ", got " + Describe(open));
    PutBack(std::move(open));
    return nullptr;
  }
  if (depth > kMaxElementDepth) {
    Error(open, "elements are nested deeper than " + std::to_string(kMaxElementDepth) + " levels; skipping this one");
    SkipBalanced(open);
    return nullptr;
  }
  // A placeholder id that no file can contain; the real one is assigned once the file is read.
  DmElement* element = document_.CreateElement(type, {}, "\x01" + std::to_string(++placeholders_));
  ReadBody(*element, open, depth);
  return element;
}

void Kv2Reader::ReadBody(DmElement& element, const Token& open, int depth) {
  for (;;) {
    Token name = Take();
    if (name.kind == TokenKind::CloseBrace) return;
    if (name.kind == TokenKind::End) {
      Error(open, "expected '}' to close element " + QuoteForMessage(element.GetType()) + " opened here, got end of file");
      PutBack(std::move(name));
      return;
    }
    if (name.kind != TokenKind::Text) {
      Error(name, "expected an attribute name or '}', got " + Describe(name));
      if (name.kind == TokenKind::OpenBrace || name.kind == TokenKind::OpenBracket) SkipBalanced(name);
      continue;
    }
    ReadAttribute(element, name, depth);
  }
}

void Kv2Reader::ReadAttribute(DmElement& element, const Token& name, int depth) {
  const std::optional<Token> type = ExpectText("an attribute type after " + QuoteForMessage(name.text));
  if (!type) return;
  if (element.Find(name.text)) Error(name, "attribute " + QuoteForMessage(name.text) + " is given twice; the last one is kept");
  if (name.text == "id" && type->text == "elementid") {
    if (const std::optional<Token> id = ExpectText("an element id")) id_claims_.emplace_back(&element, *id);
    return;
  }
  const std::optional<DmTypeName> parsed = ParseDmAttributeType(type->text);
  if (!parsed) {  // "name" "DmeSomething" { ... }: an element written inline
    DmElement* child = ReadElement(type->text, depth + 1);
    ForgetPending(element, name.text);
    element.SetElement(name.text, child);
    return;
  }
  if (parsed->type == DmAttributeType::Element && parsed->is_array) return ReadElementArray(element, name.text, depth);
  if (parsed->is_array) return ReadValueArray(element, name.text, *parsed);
  const std::optional<Token> value = ExpectText("a quoted " + type->text + " value for " + QuoteForMessage(name.text));
  if (!value) return;
  DmValue parsed_value;
  std::string expected;
  if (!ParseDmValue(parsed->type, value->text, parsed_value, expected)) {
    Error(*value, "expected " + expected + " for " + type->text + " attribute " + QuoteForMessage(name.text) +
                      ", got " + Describe(*value));
  }
  ForgetPending(element, name.text);
  const DmAttribute& attribute = element.Set(name.text, parsed->type, false, {std::move(parsed_value)});
  if (parsed->type == DmAttributeType::Element && !value->text.empty()) {
    const std::size_t index = static_cast<std::size_t>(&attribute - element.Attributes().data());
    pending_.push_back({&element, index, 0, value->text, *value});
  }
}

void Kv2Reader::ReadValueArray(DmElement& element, const std::string& name, DmTypeName type) {
  if (!Expect(TokenKind::OpenBracket, "'[' to start " + DmAttributeTypeName(type.type, true) + " " + QuoteForMessage(name))) return;
  std::vector<DmValue> values;
  for (;;) {
    Token token = Take();
    if (token.kind == TokenKind::CloseBracket) break;
    if (token.kind == TokenKind::Comma) continue;  // separators are optional when reading
    if (token.kind != TokenKind::Text) {
      Error(token, "expected a value, ',' or ']' in array " + QuoteForMessage(name) + ", got " + Describe(token));
      if (token.kind == TokenKind::End || token.kind == TokenKind::CloseBrace) PutBack(std::move(token));
      break;
    }
    DmValue value;
    std::string expected;
    if (!ParseDmValue(type.type, token.text, value, expected)) {
      Error(token, "expected " + expected + " in array " + QuoteForMessage(name) + ", got " + Describe(token));
    }
    values.push_back(std::move(value));
  }
  ForgetPending(element, name);
  element.Set(name, type.type, true, std::move(values));
}

void Kv2Reader::ForgetPending(const DmElement& element, std::string_view name) {
  const DmAttribute* old = element.Find(name);
  if (!old) return;
  const auto index = static_cast<std::size_t>(old - element.Attributes().data());
  std::erase_if(pending_, [&](const PendingRef& ref) { return ref.owner == &element && ref.attribute == index; });
}

void Kv2Reader::ReadElementArray(DmElement& element, const std::string& name, int depth) {
  if (!Expect(TokenKind::OpenBracket, "'[' to start element_array " + QuoteForMessage(name))) return;
  std::vector<DmValue> values;
  std::vector<std::pair<std::size_t, Token>> refs;
  for (;;) {
    Token token = Take();
    if (token.kind == TokenKind::CloseBracket) break;
    if (token.kind == TokenKind::Comma) continue;
    if (token.kind != TokenKind::Text) {
      Error(token, "expected an element, ',' or ']' in element_array " + QuoteForMessage(name) + ", got " + Describe(token));
      if (token.kind == TokenKind::End || token.kind == TokenKind::CloseBrace) PutBack(std::move(token));
      break;
    }
    if (token.text == "element") {  // "element" "id": a reference
      if (const std::optional<Token> id = ExpectText("an element id after \"element\"")) {
        if (!id->text.empty()) refs.emplace_back(values.size(), *id);
      }
      values.emplace_back(static_cast<DmElement*>(nullptr));
      continue;
    }
    values.emplace_back(ReadElement(token.text, depth + 1));
  }
  ForgetPending(element, name);
  const DmAttribute& attribute = element.Set(name, DmAttributeType::Element, true, std::move(values));
  const std::size_t index = static_cast<std::size_t>(&attribute - element.Attributes().data());
  for (auto& [value_index, id] : refs) pending_.push_back({&element, index, value_index, id.text, id});
}

void Kv2Reader::ResolveReferences() {
  std::unordered_map<std::string, DmElement*> by_id;
  for (auto& [element, id] : id_claims_) {
    if (id.text.empty() || !document_.SetElementId(element, id.text)) {
      Error(id, "expected a unique element id, got " + QuoteForMessage(id.text) +
                    (id.text.empty() ? "" : ", which another element already has"));
    }
  }
  // Elements without an "id" attribute get fresh ids, as Source gives them.
  for (const auto& element : document_.Elements()) {
    // An empty id asks for a fresh one, which NextId makes unused, so this cannot be refused.
    if (element->GetId().starts_with('\x01')) static_cast<void>(document_.SetElementId(element.get(), {}));
  }
  for (const PendingRef& ref : pending_) {
    DmElement* target = document_.FindElement(ref.id);
    if (!target) {
      Error(ref.at, "expected the id of an element in this file, got " + QuoteForMessage(ref.id));
      continue;
    }
    ref.owner->Attributes()[ref.attribute].values[ref.value] = target;
  }
}

// Blanks the header comment (keeping line breaks, so positions stay right) after checking it.
std::string StripHeader(std::string text, const std::string& file, DmxDocument& document, Diagnostics& diagnostics) {
  const std::size_t start = text.find_first_not_of(" \t\r\n");
  const std::size_t end = start == std::string::npos ? start : text.find("-->", start);
  const std::string expected = "expected the header <!-- dmx encoding keyvalues2 1 format NAME VERSION -->";
  if (start == std::string::npos || text.compare(start, 4, "<!--") != 0 || end == std::string::npos) {
    diagnostics.Error({file, 1, 1}, expected);
    return text;
  }
  std::istringstream words(text.substr(start + 4, end - start - 4));
  std::string dmx, encoding_word, encoding, format_word;
  int encoding_version = 0;
  words >> dmx >> encoding_word >> encoding >> encoding_version >> format_word >> document.format >> document.format_version;
  if (!words || dmx != "dmx" || encoding_word != "encoding" || format_word != "format") {
    diagnostics.Error({file, 1, 1}, expected + ", got " + QuoteForMessage(text.substr(start, end + 3 - start)));
  } else if (encoding != "keyvalues2" || encoding_version != 1) {
    diagnostics.Error({file, 1, 1}, "expected encoding keyvalues2 1, got " + QuoteForMessage(encoding) + " " +
                                        std::to_string(encoding_version) + " (only the text encoding is read)");
  }
  for (std::size_t i = start; i < end + 3; ++i) {
    if (text[i] != '\n' && text[i] != '\r') text[i] = ' ';
  }
  return text;
}

}  // namespace

bool DmxDocument::LoadFromBuffer(std::string_view resource_name, std::string_view text, Diagnostics* diagnostics) {
  Diagnostics local;
  Diagnostics& sink = diagnostics ? *diagnostics : local;
  const std::size_t errors_before = sink.ErrorCount();
  Clear();
  const std::string file(resource_name);
  const std::string body = StripHeader(DecodeTextBytes(text, file, sink), file, *this, sink);
  LexerConfig config;
  config.c_escapes = true;
  config.kv2_punctuation = true;
  config.token_limit = std::size_t{1} << 30;  // binary attributes are single long tokens
  Lexer lexer(body, file, config, sink);
  Kv2Reader reader(lexer, *this, sink);
  reader.ReadTopLevel();
  reader.ResolveReferences();
  return sink.ErrorCount() == errors_before;
}

}  // namespace p9
