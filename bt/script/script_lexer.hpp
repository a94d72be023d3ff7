#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

// Internal to bt/script: splits a script into tokens.
namespace talon::bt::script_detail {

enum class TokenKind : std::uint8_t {
  kInteger,
  kReal,
  kString,
  kName,  // identifier, possibly with a leading '@'
  kTrue,
  kFalse,
  kOperator,  // `text` holds it: ":=", "==", "..", "(", ...
  kSemicolon,
  kEnd,
};

struct Token {
  TokenKind kind = TokenKind::kEnd;
  /// The token as written; for strings, the contents without the quotes.
  std::string_view text;
  /// 1-based column of the token's first character.
  int column = 0;
  std::int64_t integer = 0;
  double real = 0.0;
};

/// The tokens of `code`, ending with one kEnd token whose column is one past the end.
/// Throws ScriptSyntaxError for an unknown character, an unterminated string or a
/// malformed number. The tokens view into `code`.
std::vector<Token> Tokenize(std::string_view code);

/// "'+'", "the name 'x'", "the end of the script": how messages name a token.
std::string Describe(const Token& token);

}  // namespace talon::bt::script_detail
