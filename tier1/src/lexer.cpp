#include "lexer.h"

namespace p9 {
namespace {

bool IsSpace(char c) {
  return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\v' || c == '\f' || c == '\0';
}

// Source's KeyValues understands four escapes; CUtlBuffer's C-string conversion (KeyValues2)
// adds the rest of C's. Returns 0 for a backslash that is not an escape.
char Unescape(char c, bool c_escapes) {
  switch (c) {
    case 'n': return '\n';
    case 't': return '\t';
    case '\\': return '\\';
    case '"': return '"';
    default: break;
  }
  if (!c_escapes) return 0;
  switch (c) {
    case 'r': return '\r';
    case 'v': return '\v';
    case 'b': return '\b';
    case 'f': return '\f';
    case 'a': return '\a';
    case '?': return '?';
    case '\'': return '\'';
    default: return 0;
  }
}

}  // namespace

Lexer::Lexer(std::string_view text, std::string file, LexerConfig config, Diagnostics& diagnostics)
    : text_(text), file_(std::move(file)), config_(config), diagnostics_(diagnostics) {}

char Lexer::Peek(std::size_t ahead) const {
  return pos_ + ahead < text_.size() ? text_[pos_ + ahead] : '\0';
}

// CRLF counts as one line break, and a lone CR (classic Mac files) as one too.
void Lexer::Advance() {
  const char c = text_[pos_++];
  if (c == '\n' || (c == '\r' && Peek() != '\n')) {
    ++line_;
    column_ = 1;
  } else if (c != '\r') {
    ++column_;
  }
}

void Lexer::SkipSpaceAndComments() {
  while (!AtEnd()) {
    const char c = Peek();
    if (c == '\0' && !reported_nul_) {
      // Binary KeyValues or a corrupt file; one note is enough, NULs are then skipped as space.
      reported_nul_ = true;
      diagnostics_.Error({file_, line_, column_}, "unexpected NUL byte (binary data in a text file?)");
    }
    if (IsSpace(c)) {
      Advance();
    } else if (c == '/' && Peek(1) == '/') {
      while (!AtEnd() && Peek() != '\n' && Peek() != '\r') Advance();
    } else {
      return;
    }
  }
}

void Lexer::Append(Token& token, char c, bool& reported) {
  if (token.text.size() < config_.token_limit) {
    token.text += c;
    return;
  }
  if (!reported) {
    reported = true;
    diagnostics_.Error(Where(token), "token is longer than " + std::to_string(config_.token_limit) +
                                         " bytes (Source's 4096-byte token buffer); it is cut there: " +
                                         QuoteForMessage(token.text));
  }
}

void Lexer::ReadQuoted(Token& token) {
  token.quoted = true;
  Advance();  // opening quote
  bool reported = false;
  while (!AtEnd()) {
    char c = Peek();
    if (c == '"') {
      Advance();
      return;
    }
    if (c == '\\' && config_.escapes && pos_ + 1 < text_.size()) {
      if (const char decoded = Unescape(Peek(1), config_.c_escapes)) {
        Advance();
        c = decoded;
      }
    }
    Append(token, c, reported);
    Advance();
  }
  diagnostics_.Error(Where(token), "expected '\"' to close the string that starts here, got end of file: " +
                                       QuoteForMessage(token.text));
}

bool Lexer::EndsBare(char c) const {
  if (IsSpace(c) || c == '"' || c == '{' || c == '}') return true;
  return config_.kv2_punctuation && (c == '[' || c == ']' || c == ',');
}

void Lexer::ReadBare(Token& token) {
  bool reported = false;
  // Newer Source branches keep spaces inside a bare [...] so that "[$WIN32 && !$X360]" is one
  // conditional token; a line break still ends it.
  const bool bracketed = !config_.kv2_punctuation && Peek() == '[';
  auto ends = [&](char c) {
    if (bracketed && (c == ' ' || c == '\t') && token.text.find(']') == std::string::npos) return false;
    return EndsBare(c);
  };
  while (!AtEnd() && !ends(Peek())) {
    Append(token, Peek(), reported);
    Advance();
  }
  token.conditional = !config_.kv2_punctuation && token.text.size() >= 2 &&
                      token.text.front() == '[' && token.text.back() == ']';
}

Token Lexer::Next() {
  SkipSpaceAndComments();
  Token token;
  token.line = line_;
  token.column = column_;
  if (AtEnd()) return token;
  const char c = Peek();
  auto single = [&](TokenKind kind) {
    token.kind = kind;
    token.text = std::string(1, c);
    Advance();
    return token;
  };
  if (c == '{') return single(TokenKind::OpenBrace);
  if (c == '}') return single(TokenKind::CloseBrace);
  if (config_.kv2_punctuation) {
    if (c == '[') return single(TokenKind::OpenBracket);
    if (c == ']') return single(TokenKind::CloseBracket);
    if (c == ',') return single(TokenKind::Comma);
  }
  token.kind = TokenKind::Text;
  if (c == '"') {
    ReadQuoted(token);
  } else {
    ReadBare(token);
  }
  return token;
}

}  // namespace p9
