#include "bt/xml/xml_document.hpp"

#include <algorithm>
#include <array>
#include <charconv>

namespace talon::bt {
namespace {

constexpr std::array<bool, 256> MakeNameTable(bool first) {
  std::array<bool, 256> table{};
  for (int c = 'a'; c <= 'z'; ++c)
    table[c] = true;
  for (int c = 'A'; c <= 'Z'; ++c)
    table[c] = true;
  table['_'] = true;
  table[':'] = true;
  for (int c = 0x80; c < 256; ++c)
    table[c] = true;  // UTF-8 bytes of non-ASCII names
  if (!first) {
    for (int c = '0'; c <= '9'; ++c)
      table[c] = true;
    table['-'] = true;
    table['.'] = true;
  }
  return table;
}
constexpr std::array<bool, 256> kNameStart = MakeNameTable(true);
constexpr std::array<bool, 256> kNameChar = MakeNameTable(false);

bool IsSpace(char c) {
  return c == ' ' || c == '\t' || c == '\n' || c == '\r';
}

std::string_view TrimView(std::string_view text) {
  std::size_t first = 0;
  while (first < text.size() && IsSpace(text[first]))
    ++first;
  std::size_t last = text.size();
  while (last > first && IsSpace(text[last - 1]))
    --last;
  return text.substr(first, last - first);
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

}  // namespace

/// Recursive-descent over the text with an explicit stack of open elements.
class XmlParser {
 public:
  explicit XmlParser(XmlDocument& document)
      : document_(document), text_(*document.text_), size_(text_.size()) {}

  void Run() {
    if (text_.substr(0, 3) == "\xEF\xBB\xBF") position_ = 3;
    SkipMisc();
    if (position_ >= size_ || text_[position_] != '<') Fail(position_, "expected the root element");
    ParseElement();
    SkipMisc();
    if (position_ < size_) Fail(position_, "unexpected content after the root element");
  }

 private:
  [[noreturn]] void Fail(std::size_t offset, const std::string& message) {
    throw LoadError(document_.LocationOf(static_cast<std::uint32_t>(offset)),
                    "malformed XML: " + message);
  }

  void SkipSpaces() {
    while (position_ < size_ && IsSpace(text_[position_]))
      ++position_;
  }

  bool StartsWith(std::string_view prefix) const {
    return text_.compare(position_, prefix.size(), prefix) == 0;
  }

  void SkipPast(std::string_view terminator, std::string_view what) {
    const std::size_t start = position_;
    const std::size_t end = text_.find(terminator, position_);
    if (end == std::string_view::npos) Fail(start, "unterminated " + std::string(what));
    position_ = end + terminator.size();
  }

  // Comments, processing instructions, a DOCTYPE and white space.
  void SkipMisc() {
    while (true) {
      SkipSpaces();
      if (StartsWith("<!--")) {
        SkipPast("-->", "comment");
      } else if (StartsWith("<?")) {
        SkipPast("?>", "processing instruction");
      } else if (StartsWith("<!DOCTYPE")) {
        SkipPast(">", "DOCTYPE");
      } else {
        return;
      }
    }
  }

  std::string_view ParseName() {
    const std::size_t start = position_;
    if (position_ >= size_ || !kNameStart[static_cast<unsigned char>(text_[position_])]) {
      Fail(position_, "expected a name");
    }
    ++position_;
    while (position_ < size_ && kNameChar[static_cast<unsigned char>(text_[position_])]) {
      ++position_;
    }
    return text_.substr(start, position_ - start);
  }

  // Decodes entities in text_[start, end); returns a view of the source when there are none.
  std::string_view Decode(std::size_t start, std::size_t end) {
    const std::string_view raw = text_.substr(start, end - start);
    const std::size_t amp = raw.find('&');
    if (amp == std::string_view::npos) return raw;
    std::string decoded(raw.substr(0, amp));
    for (std::size_t i = amp; i < raw.size(); ++i) {
      if (raw[i] != '&') {
        decoded.push_back(raw[i]);
        continue;
      }
      const std::size_t semicolon = raw.find(';', i);
      if (semicolon == std::string_view::npos || semicolon - i > 10) {
        Fail(start + i, "'&' must start an entity such as &amp;");
      }
      const std::string_view entity = raw.substr(i + 1, semicolon - i - 1);
      if (entity == "amp") {
        decoded.push_back('&');
      } else if (entity == "lt") {
        decoded.push_back('<');
      } else if (entity == "gt") {
        decoded.push_back('>');
      } else if (entity == "quot") {
        decoded.push_back('"');
      } else if (entity == "apos") {
        decoded.push_back('\'');
      } else if (entity.size() > 1 && entity[0] == '#') {
        const bool hex = entity[1] == 'x' || entity[1] == 'X';
        const std::string_view digits = entity.substr(hex ? 2 : 1);
        std::uint32_t code = 0;
        const auto [end_ptr, error] =
            std::from_chars(digits.data(), digits.data() + digits.size(), code, hex ? 16 : 10);
        if (error != std::errc() || end_ptr != digits.data() + digits.size() || code > 0x10FFFF) {
          Fail(start + i, "bad character reference '&" + std::string(entity) + ";'");
        }
        AppendUtf8(decoded, code);
      } else {
        Fail(start + i, "unknown entity '&" + std::string(entity) + ";'");
      }
      i = semicolon;
    }
    document_.decoded_.push_back(std::move(decoded));
    return document_.decoded_.back();
  }

  void ParseAttributes(int element_index) {
    XmlElement& element = document_.elements_[static_cast<std::size_t>(element_index)];
    element.first_attribute = static_cast<int>(document_.attributes_.size());
    while (true) {
      const std::size_t before_space = position_;
      SkipSpaces();
      if (position_ >= size_) Fail(before_space, "unterminated start tag");
      const char c = text_[position_];
      if (c == '>' || c == '/') return;
      if (position_ == before_space) Fail(position_, "expected white space before an attribute");
      XmlAttribute attribute;
      attribute.name_offset = static_cast<std::uint32_t>(position_);
      attribute.name = ParseName();
      SkipSpaces();
      if (position_ >= size_ || text_[position_] != '=') {
        Fail(position_, "expected '=' after attribute '" + std::string(attribute.name) + "'");
      }
      ++position_;
      SkipSpaces();
      if (position_ >= size_ || (text_[position_] != '"' && text_[position_] != '\'')) {
        Fail(position_,
             "expected a quoted value for attribute '" + std::string(attribute.name) + "'");
      }
      const char quote = text_[position_++];
      const std::size_t value_start = position_;
      // One pass for the closing quote, a stray '<' and entities, instead of three searches.
      std::size_t value_end = value_start;
      std::size_t first_lt = std::string_view::npos;
      bool has_entity = false;
      while (value_end < size_ && text_[value_end] != quote) {
        const char v = text_[value_end];
        if (v == '<' && first_lt == std::string_view::npos) first_lt = value_end;
        has_entity = has_entity || v == '&';
        ++value_end;
      }
      if (value_end >= size_) Fail(value_start - 1, "unterminated attribute value");
      if (first_lt != std::string_view::npos) {
        Fail(first_lt, "'<' is not allowed in an attribute value; write &lt;");
      }
      attribute.value_offset = static_cast<std::uint32_t>(value_start);
      attribute.value = has_entity ? Decode(value_start, value_end)
                                   : text_.substr(value_start, value_end - value_start);
      position_ = value_end + 1;
      for (int i = element.first_attribute; i < static_cast<int>(document_.attributes_.size());
           ++i) {
        if (document_.attributes_[i].name == attribute.name) {
          Fail(attribute.name_offset, "duplicate attribute '" + std::string(attribute.name) + "'");
        }
      }
      document_.attributes_.push_back(attribute);
      ++document_.elements_[static_cast<std::size_t>(element_index)].attribute_count;
    }
  }

  void ParseElement() {
    struct Open {
      int index;
      int last_child;
      std::string text;
    };
    std::vector<Open> stack;
    auto open_element = [&]() {
      const std::size_t start = position_;
      ++position_;  // '<'
      XmlElement element;
      element.offset = static_cast<std::uint32_t>(start);
      element.name = ParseName();
      const int index = static_cast<int>(document_.elements_.size());
      document_.elements_.push_back(element);
      if (!stack.empty()) {
        Open& parent = stack.back();
        XmlElement& parent_element = document_.elements_[static_cast<std::size_t>(parent.index)];
        if (parent.last_child == -1) {
          parent_element.first_child = index;
        } else {
          document_.elements_[static_cast<std::size_t>(parent.last_child)].next_sibling = index;
        }
        ++parent_element.child_count;
        parent.last_child = index;
      }
      ParseAttributes(index);
      if (text_[position_] == '/') {
        if (position_ + 1 >= size_ || text_[position_ + 1] != '>') Fail(position_, "expected '/>'");
        position_ += 2;
        return;
      }
      ++position_;  // '>'
      stack.push_back(Open{index, -1, {}});
    };

    open_element();
    while (!stack.empty()) {
      const std::size_t text_start = position_;
      // Between elements there is mostly indentation: skip it before searching, and keep no
      // text when nothing else is there.
      std::size_t after_spaces = position_;
      while (after_spaces < size_ && IsSpace(text_[after_spaces]))
        ++after_spaces;
      const std::size_t next = after_spaces < size_ && text_[after_spaces] == '<'
                                   ? after_spaces
                                   : text_.find('<', after_spaces);
      if (next == std::string_view::npos) {
        const XmlElement& open = document_.elements_[static_cast<std::size_t>(stack.back().index)];
        Fail(open.offset, "element <" + std::string(open.name) + "> is never closed");
      }
      if (next > after_spaces) {
        const std::string_view piece = Decode(text_start, next);
        if (!TrimView(piece).empty()) stack.back().text += piece;
      }
      position_ = next;
      // Dispatch on the character after '<': most tags are elements, so most compare nothing.
      const char after_lt = position_ + 1 < size_ ? text_[position_ + 1] : '\0';
      if (after_lt == '/') {
        const std::size_t close_start = position_;
        position_ += 2;
        const std::string_view name = ParseName();
        SkipSpaces();
        if (position_ >= size_ || text_[position_] != '>') Fail(position_, "expected '>'");
        ++position_;
        Open& open = stack.back();
        XmlElement& element = document_.elements_[static_cast<std::size_t>(open.index)];
        if (name != element.name) {
          Fail(close_start, "end tag </" + std::string(name) + "> does not match <" +
                                std::string(element.name) + "> opened at line " +
                                std::to_string(document_.LocationOf(element.offset).line));
        }
        if (!open.text.empty()) {
          document_.decoded_.push_back(std::string(TrimView(open.text)));
          element.text = document_.decoded_.back();
        }
        stack.pop_back();
      } else if (after_lt == '!' && StartsWith("<!--")) {
        SkipPast("-->", "comment");
      } else if (after_lt == '!' && StartsWith("<![CDATA[")) {
        const std::size_t start = position_ + 9;
        SkipPast("]]>", "CDATA section");
        stack.back().text += text_.substr(start, position_ - 3 - start);
      } else if (after_lt == '?') {
        SkipPast("?>", "processing instruction");
      } else {
        open_element();
      }
    }
  }

  XmlDocument& document_;
  std::string_view text_;
  std::size_t size_ = 0;
  std::size_t position_ = 0;
};

XmlDocument XmlDocument::Parse(std::string text, std::string file_name) {
  XmlDocument document;
  document.text_ = std::make_shared<const std::string>(std::move(text));
  document.file_ = std::move(file_name);
  document.elements_.reserve(document.text_->size() / 40 + 4);
  document.attributes_.reserve(document.text_->size() / 40 + 4);
  XmlParser(document).Run();
  return document;
}

const XmlAttribute* XmlDocument::FindAttribute(const XmlElement& element,
                                               std::string_view name) const {
  for (const XmlAttribute& attribute : attributes(element)) {
    if (attribute.name == name) return &attribute;
  }
  return nullptr;
}

SourceLocation XmlDocument::LocationOf(std::uint32_t offset) const {
  const std::string& text = *text_;
  if (line_starts_.empty()) {
    line_starts_.push_back(0);
    for (std::size_t i = 0; i < text.size(); ++i) {
      if (text[i] == '\n') line_starts_.push_back(static_cast<std::uint32_t>(i + 1));
    }
  }
  const auto after = std::upper_bound(line_starts_.begin(), line_starts_.end(), offset);
  const std::size_t line_index = static_cast<std::size_t>(after - line_starts_.begin()) - 1;
  return SourceLocation{file_, static_cast<int>(line_index + 1),
                        static_cast<int>(offset - line_starts_[line_index]) + 1};
}

SourceLocation XmlDocument::LocationInValue(const XmlAttribute& attribute,
                                            int column_in_value) const {
  // Walk the raw text so that an entity (&amp;) counts as the one character it stands for.
  const std::string& text = *text_;
  std::size_t raw = attribute.value_offset;
  for (int decoded = 1; decoded < column_in_value && raw < text.size(); ++decoded) {
    if (text[raw] == '&') {
      const std::size_t semicolon = text.find(';', raw);
      raw = semicolon == std::string::npos ? raw + 1 : semicolon + 1;
    } else {
      ++raw;
    }
  }
  return LocationOf(static_cast<std::uint32_t>(raw));
}

}  // namespace talon::bt
