#include "bt/script/script_lexer.hpp"

#include <array>
#include <charconv>
#include <string>

#include "bt/script/script_syntax_error.hpp"

namespace talon::bt::script_detail {
namespace {

bool IsDigit(char c) {
  return c >= '0' && c <= '9';
}
bool IsHexDigit(char c) {
  return IsDigit(c) || (c >= 'a' && c <= 'f') || (c >= 'A' && c <= 'F');
}
bool IsNameStart(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_';
}
bool IsNameChar(char c) {
  return IsNameStart(c) || IsDigit(c);
}
bool IsSpace(char c) {
  return c == ' ' || c == '\t' || c == '\n' || c == '\r';
}

// Longest first, so ":=" wins over ":" and "<=" over "<".
constexpr std::array<std::string_view, 27> kOperators = {
    ":=", "==", "!=", "<=", ">=", "+=", "-=", "*=", "/=", "&&", "||", "..", "=", ":",
    "<",  ">",  "+",  "-",  "*",  "/",  "&",  "|",  "^",  "~",  "!",  "?",  "(",
};

class Lexer {
 public:
  explicit Lexer(std::string_view code) : code_(code) {}

  std::vector<Token> Run() {
    std::vector<Token> tokens;
    while (true) {
      while (pos_ < code_.size() && IsSpace(code_[pos_]))
        ++pos_;
      if (pos_ >= code_.size()) break;
      tokens.push_back(Next());
    }
    Token end;
    end.column = static_cast<int>(code_.size()) + 1;
    tokens.push_back(end);
    return tokens;
  }

 private:
  int Column(std::size_t pos) const { return static_cast<int>(pos) + 1; }

  Token Next() {
    const char c = code_[pos_];
    if (IsDigit(c)) return Number();
    if (IsNameStart(c) || c == '@') return Name();
    if (c == '\'' || c == '"') return String();
    Token token;
    token.column = Column(pos_);
    if (c == ';') {
      token.kind = TokenKind::kSemicolon;
      token.text = code_.substr(pos_++, 1);
      return token;
    }
    if (c == ')') {
      token.kind = TokenKind::kOperator;
      token.text = code_.substr(pos_++, 1);
      return token;
    }
    for (std::string_view op : kOperators) {
      if (code_.substr(pos_, op.size()) == op) {
        token.kind = TokenKind::kOperator;
        token.text = code_.substr(pos_, op.size());
        pos_ += op.size();
        return token;
      }
    }
    if (c == '.' && pos_ + 1 < code_.size() && IsDigit(code_[pos_ + 1])) {
      throw ScriptSyntaxError(token.column, "a number needs a digit before '.' (write 0.5)");
    }
    const bool printable = c > ' ' && c < 127;
    throw ScriptSyntaxError(token.column,
                            printable ? "unknown character '" + std::string(1, c) + "'"
                                      : "unknown character (byte " +
                                            std::to_string(static_cast<unsigned char>(c)) + ")");
  }

  Token Name() {
    Token token;
    token.column = Column(pos_);
    const std::size_t start = pos_;
    if (code_[pos_] == '@') {
      ++pos_;
      if (pos_ >= code_.size() || !IsNameStart(code_[pos_])) {
        throw ScriptSyntaxError(token.column, "expected a name after '@'");
      }
    }
    while (pos_ < code_.size() && IsNameChar(code_[pos_]))
      ++pos_;
    token.text = code_.substr(start, pos_ - start);
    token.kind = token.text == "true"    ? TokenKind::kTrue
                 : token.text == "false" ? TokenKind::kFalse
                                         : TokenKind::kName;
    return token;
  }

  Token String() {
    Token token;
    token.kind = TokenKind::kString;
    token.column = Column(pos_);
    const char quote = code_[pos_];
    const std::size_t close = code_.find(quote, pos_ + 1);
    if (close == std::string_view::npos) {
      throw ScriptSyntaxError(token.column,
                              std::string("unterminated string (no closing ") + quote + ")");
    }
    token.text = code_.substr(pos_ + 1, close - pos_ - 1);
    pos_ = close + 1;
    return token;
  }

  Token Number() {
    Token token;
    token.column = Column(pos_);
    const std::size_t start = pos_;
    if (code_.substr(pos_, 2) == "0x" || code_.substr(pos_, 2) == "0X") {
      pos_ += 2;
      const std::size_t digits = pos_;
      while (pos_ < code_.size() && IsHexDigit(code_[pos_]))
        ++pos_;
      if (pos_ == digits) throw ScriptSyntaxError(Column(pos_), "expected hex digits after '0x'");
      token.kind = TokenKind::kInteger;
      token.text = code_.substr(start, pos_ - start);
      ParseInteger(token, code_.substr(digits, pos_ - digits), 16);
      CheckSuffix(token);
      return token;
    }
    while (pos_ < code_.size() && IsDigit(code_[pos_]))
      ++pos_;
    bool real = false;
    // "1..2" is 1 followed by "..", so '.' starts a fraction only when a digit follows.
    if (pos_ < code_.size() && code_[pos_] == '.' && code_.substr(pos_, 2) != "..") {
      if (pos_ + 1 >= code_.size() || !IsDigit(code_[pos_ + 1])) {
        throw ScriptSyntaxError(Column(pos_ + 1), "expected a digit after the '.' of a number");
      }
      real = true;
      ++pos_;
      while (pos_ < code_.size() && IsDigit(code_[pos_]))
        ++pos_;
    }
    if (pos_ < code_.size() && (code_[pos_] == 'e' || code_[pos_] == 'E')) {
      std::size_t exponent = pos_ + 1;
      if (exponent < code_.size() && (code_[exponent] == '+' || code_[exponent] == '-')) ++exponent;
      if (exponent < code_.size() && IsDigit(code_[exponent])) {
        real = true;
        pos_ = exponent;
        while (pos_ < code_.size() && IsDigit(code_[pos_]))
          ++pos_;
      }
    }
    token.text = code_.substr(start, pos_ - start);
    if (real) {
      token.kind = TokenKind::kReal;
      const auto [end, error] =
          std::from_chars(token.text.data(), token.text.data() + token.text.size(), token.real);
      if (error != std::errc() || end != token.text.data() + token.text.size()) {
        throw ScriptSyntaxError(token.column,
                                "number '" + std::string(token.text) + "' is out of range");
      }
    } else {
      token.kind = TokenKind::kInteger;
      ParseInteger(token, token.text, 10);
    }
    CheckSuffix(token);
    return token;
  }

  void ParseInteger(Token& token, std::string_view digits, int base) const {
    const auto [end, error] =
        std::from_chars(digits.data(), digits.data() + digits.size(), token.integer, base);
    if (error != std::errc() || end != digits.data() + digits.size()) {
      throw ScriptSyntaxError(token.column,
                              "integer '" + std::string(token.text) + "' does not fit in 64 bits");
    }
  }

  // "3abc" or "2.5x": BT.CPP rejects letters glued to a number, and so do we.
  void CheckSuffix(const Token& token) const {
    if (pos_ < code_.size() && IsNameChar(code_[pos_])) {
      std::size_t end = pos_;
      while (end < code_.size() && IsNameChar(code_[end]))
        ++end;
      throw ScriptSyntaxError(Column(pos_), "invalid suffix '" +
                                                std::string(code_.substr(pos_, end - pos_)) +
                                                "' on number '" + std::string(token.text) + "'");
    }
  }

  std::string_view code_;
  std::size_t pos_ = 0;
};

}  // namespace

std::vector<Token> Tokenize(std::string_view code) {
  return Lexer(code).Run();
}

std::string Describe(const Token& token) {
  switch (token.kind) {
    case TokenKind::kEnd:
      return "the end of the script";
    case TokenKind::kName:
      return "the name '" + std::string(token.text) + "'";
    case TokenKind::kString:
      return "the string '" + std::string(token.text) + "'";
    case TokenKind::kInteger:
    case TokenKind::kReal:
      return "the number " + std::string(token.text);
    case TokenKind::kTrue:
    case TokenKind::kFalse:
    case TokenKind::kOperator:
    case TokenKind::kSemicolon:
      break;
  }
  // Appended piecewise: g++ 12 warns falsely (-Wrestrict) on "'" + std::string(...).
  std::string quoted(1, '\'');
  quoted.append(token.text);
  quoted.push_back('\'');
  return quoted;
}

}  // namespace talon::bt::script_detail
