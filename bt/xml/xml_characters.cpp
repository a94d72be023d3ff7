#include "bt/xml/xml_characters.hpp"

#include <array>
#include <cstdio>
#include <cstring>

namespace talon::bt {
namespace {

// A UTF-16 file read as bytes would fail at its first byte with an unhelpful message.
constexpr std::string_view kUtf16BigEndianMark = "\xFE\xFF";
constexpr std::string_view kUtf16LittleEndianMark = "\xFF\xFE";
constexpr std::string_view kSaveAsUtf8 = " (is the file saved as UTF-8?)";

std::string ByteName(unsigned char byte) {
  std::array<char, 8> buffer{};
  std::snprintf(buffer.data(), buffer.size(), "0x%02X", byte);
  return buffer.data();
}

// The message for a decoded code point XML does not allow, or "" when it is allowed.
std::string DisallowedCodePoint(std::uint32_t code) {
  if (IsXmlChar(code)) return {};
  if (code == 0) return "a NUL byte is not allowed in XML";
  if (code < 0x20) {
    return "control character " + CodePointName(code) +
           " is not allowed in XML (only tab, line feed and carriage return are)";
  }
  return CodePointName(code) + " is not a character XML allows";
}

// The first offset from `i` that is not printable ASCII (0x20..0x7F), eight bytes at a time:
// byte by byte, this check alone took as long as the whole parse of a tree file. A word passes
// when no byte has its high bit set and none borrows when 0x20 is taken from each.
std::size_t SkipPrintableAscii(std::string_view text, std::size_t i) {
  constexpr std::uint64_t kHighBits = 0x8080808080808080u;
  constexpr std::uint64_t kSpaces = 0x2020202020202020u;
  while (i + sizeof(std::uint64_t) <= text.size()) {
    std::uint64_t word = 0;
    std::memcpy(&word, text.data() + i, sizeof word);
    if (((word | (word - kSpaces)) & kHighBits) != 0) break;
    i += sizeof word;
  }
  while (i < text.size()) {
    const auto byte = static_cast<unsigned char>(text[i]);
    if (byte < 0x20 || byte >= 0x80) break;
    ++i;
  }
  return i;
}

}  // namespace

bool IsXmlChar(std::uint32_t code) {
  if (code < 0x20) return code == 0x9 || code == 0xA || code == 0xD;
  return code <= 0xD7FF || (code >= 0xE000 && code <= 0xFFFD) ||
         (code >= 0x10000 && code <= 0x10FFFF);
}

std::string CodePointName(std::uint32_t code) {
  std::array<char, 16> buffer{};
  std::snprintf(buffer.data(), buffer.size(), "U+%04X", static_cast<unsigned>(code));
  return buffer.data();
}

std::optional<CharacterProblem> FindInvalidCharacter(std::string_view text) {
  if (text.starts_with(kUtf16BigEndianMark) || text.starts_with(kUtf16LittleEndianMark)) {
    return CharacterProblem{0,
                            "the file is UTF-16 (it starts with a UTF-16 byte order mark); "
                            "save it as UTF-8"};
  }
  const std::size_t size = text.size();
  std::size_t i = 0;
  while (i < size) {
    i = SkipPrintableAscii(text, i);
    if (i >= size) break;
    // Here a control character (tab and line feed among them) or a multibyte sequence.
    const auto lead = static_cast<unsigned char>(text[i]);
    // The sequence's length and the bits its lead byte carries (Unicode 15, table 3-7).
    int length = 1;
    std::uint32_t code = lead;
    if (lead < 0x80) {
      length = 1;
    } else if (lead < 0xC0) {
      return CharacterProblem{i, "invalid UTF-8: byte " + ByteName(lead) +
                                     " continues a character that never began" +
                                     std::string(kSaveAsUtf8)};
    } else if (lead < 0xE0) {
      length = 2;
      code = lead & 0x1Fu;
    } else if (lead < 0xF0) {
      length = 3;
      code = lead & 0x0Fu;
    } else if (lead < 0xF8) {
      length = 4;
      code = lead & 0x07u;
    } else {
      return CharacterProblem{i, "invalid UTF-8: byte " + ByteName(lead) +
                                     " never occurs in UTF-8" + std::string(kSaveAsUtf8)};
    }
    for (int k = 1; k < length; ++k) {
      const std::size_t at = i + static_cast<std::size_t>(k);
      const auto next = at < size ? static_cast<unsigned char>(text[at]) : 0u;
      if (at >= size || (next & 0xC0u) != 0x80u) {
        return CharacterProblem{
            i, "invalid UTF-8: byte " + ByteName(lead) + " starts a " + std::to_string(length) +
                   "-byte character that is cut short" + std::string(kSaveAsUtf8)};
      }
      code = (code << 6) | (next & 0x3Fu);
    }
    constexpr std::array<std::uint32_t, 5> kSmallest = {0, 0, 0x80, 0x800, 0x10000};
    if (code < kSmallest[static_cast<std::size_t>(length)]) {
      return CharacterProblem{i, "invalid UTF-8: an overlong " + std::to_string(length) +
                                     "-byte form of " + CodePointName(code) +
                                     " (UTF-8 allows only the shortest)"};
    }
    if (code >= 0xD800 && code <= 0xDFFF) {
      return CharacterProblem{i, "invalid UTF-8: encodes the surrogate " + CodePointName(code) +
                                     ", which is not a character"};
    }
    if (code > 0x10FFFF) {
      return CharacterProblem{
          i, "invalid UTF-8: encodes " + CodePointName(code) + ", beyond U+10FFFF"};
    }
    if (std::string message = DisallowedCodePoint(code); !message.empty()) {
      return CharacterProblem{i, std::move(message)};
    }
    i += static_cast<std::size_t>(length);
  }
  return std::nullopt;
}

void AppendUtf8(std::string& out, std::uint32_t code) {
  if (code < 0x80) {
    out.push_back(static_cast<char>(code));
  } else if (code < 0x800) {
    out.push_back(static_cast<char>(0xC0 | (code >> 6)));
    out.push_back(static_cast<char>(0x80 | (code & 0x3F)));
  } else if (code < 0x10000) {
    out.push_back(static_cast<char>(0xE0 | (code >> 12)));
    out.push_back(static_cast<char>(0x80 | ((code >> 6) & 0x3F)));
    out.push_back(static_cast<char>(0x80 | (code & 0x3F)));
  } else {
    out.push_back(static_cast<char>(0xF0 | (code >> 18)));
    out.push_back(static_cast<char>(0x80 | ((code >> 12) & 0x3F)));
    out.push_back(static_cast<char>(0x80 | ((code >> 6) & 0x3F)));
    out.push_back(static_cast<char>(0x80 | (code & 0x3F)));
  }
}

}  // namespace talon::bt
