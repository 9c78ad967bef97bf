// The tokenizer shared by KeyValues and KeyValues2: quoted and bare tokens, braces, `//`
// comments, line/column tracking and the token length limit. It always advances, so parsers
// built on it terminate on any input.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

#include "tier1/diagnostic.h"

namespace p9 {

enum class TokenKind { Text, OpenBrace, CloseBrace, OpenBracket, CloseBracket, Comma, End };

struct Token {
  TokenKind kind = TokenKind::End;
  std::string text;
  bool quoted = false;
  bool conditional = false;  // a bare [ ... ] token (KeyValues only)
  int line = 1;
  int column = 1;
};

struct LexerConfig {
  bool escapes = true;
  bool c_escapes = false;     // KeyValues2 uses the full C set (\r \v \b \f \a \? \'), KeyValues four
  bool kv2_punctuation = false;  // `[`, `]` and `,` are tokens (KeyValues2 arrays)
  std::size_t token_limit = 4095;
};

class Lexer {
 public:
  Lexer(std::string_view text, std::string file, LexerConfig config, Diagnostics& diagnostics);

  Token Next();
  const std::string& File() const { return file_; }
  SourceLocation Where(const Token& token) const { return {file_, token.line, token.column}; }

 private:
  bool AtEnd() const { return pos_ >= text_.size(); }
  char Peek(std::size_t ahead = 0) const;
  void Advance();
  void SkipSpaceAndComments();
  void ReadQuoted(Token& token);
  void ReadBare(Token& token);
  // Appends `c` unless the token is at the limit; the first byte past it is reported (once per
  // token, `reported`) and every one past it is dropped.
  void Append(Token& token, char c, bool& reported);
  bool EndsBare(char c) const;

  std::string_view text_;
  std::string file_;
  LexerConfig config_;
  Diagnostics& diagnostics_;
  std::size_t pos_ = 0;
  int line_ = 1;
  int column_ = 1;
  bool reported_nul_ = false;
};

}  // namespace p9
