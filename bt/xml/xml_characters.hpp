#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace talon::bt {

/// Where a text stops being a sequence of XML characters, and why.
struct CharacterProblem {
  /// Offset of the first byte of the offending sequence.
  std::size_t offset = 0;
  std::string message;
};

/// True for the code points XML 1.0 allows in a document (its production Char): tab, line
/// feed, carriage return, U+0020..U+D7FF, U+E000..U+FFFD and U+10000..U+10FFFF.
bool IsXmlChar(std::uint32_t code);

/// The first place where `text` is not UTF-8 (a stray or impossible byte, a sequence cut
/// short, an overlong form, a surrogate, a code point past U+10FFFF) or decodes to a code point
/// XML does not allow (NUL, other control characters, U+FFFE, U+FFFF); nullopt when it is all
/// well-formed. One pass over the bytes, so every later step may assume valid UTF-8.
std::optional<CharacterProblem> FindInvalidCharacter(std::string_view text);

/// "U+00E9": how the messages name a code point.
std::string CodePointName(std::uint32_t code);

/// Appends the UTF-8 form of `code` (at most U+10FFFF).
void AppendUtf8(std::string& out, std::uint32_t code);

}  // namespace talon::bt
