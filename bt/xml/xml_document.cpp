#include "bt/xml/xml_document.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <optional>
#include <unordered_set>

#include "bt/xml/xml_characters.hpp"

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

constexpr std::string_view kUtf8ByteOrderMark = "\xEF\xBB\xBF";

// What ParseName was looking for, for its message.
enum class NameKind { kElement, kAttribute, kEndTag };

}  // namespace

/// Recursive-descent over the text with an explicit stack of open elements. The characters
/// are checked once, up front, so the rest may assume UTF-8 of XML characters only.
class XmlParser {
 public:
  explicit XmlParser(XmlDocument& document)
      : document_(document), text_(*document.text_), size_(text_.size()) {}

  void Run() {
    if (text_.starts_with(kUtf8ByteOrderMark)) position_ = kUtf8ByteOrderMark.size();
    if (const std::optional<CharacterProblem> problem =
            FindInvalidCharacter(text_.substr(position_))) {
      Fail(position_ + problem->offset, problem->message);
    }
    SkipMisc(/*before_root=*/true);
    if (position_ >= size_ || text_[position_] != '<') Fail(position_, "expected the root element");
    ParseElement();
    SkipMisc(/*before_root=*/false);
    if (position_ < size_) Fail(position_, "unexpected content after the root element");
  }

 private:
  struct Open {
    int index = 0;
    int last_child = -1;
    std::string text;
  };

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

  // Comments, processing instructions, white space and, before the root, one DOCTYPE.
  void SkipMisc(bool before_root) {
    while (true) {
      SkipSpaces();
      if (StartsWith("<!--")) {
        SkipPast("-->", "comment");
      } else if (StartsWith("<?")) {
        SkipPast("?>", "processing instruction");
      } else if (StartsWith("<!DOCTYPE")) {
        if (!before_root) Fail(position_, "a DOCTYPE must come before the root element");
        if (seen_doctype_) Fail(position_, "a second DOCTYPE; a file may have only one");
        seen_doctype_ = true;
        SkipDoctype();
      } else {
        return;
      }
    }
  }

  // <!DOCTYPE name ExternalID? ('[' internal subset ']')? '>'. The quoted parts of the external
  // ID may hold '>' or '['. An internal subset declares entities and defaults this parser would
  // not apply, so it is refused rather than skipped (skipping it to the first '>' would report
  // a confusing error further on, or read the file differently from a full XML parser).
  void SkipDoctype() {
    const std::size_t start = position_;
    char quote = 0;
    for (std::size_t i = position_ + std::string_view("<!DOCTYPE").size(); i < size_; ++i) {
      const char c = text_[i];
      if (quote != 0) {
        if (c == quote) quote = 0;
      } else if (c == '"' || c == '\'') {
        quote = c;
      } else if (c == '[') {
        Fail(i,
             "DOCTYPE with an internal subset is not supported (its declarations would be "
             "ignored); remove the [...] part");
      } else if (c == '>') {
        position_ = i + 1;
        return;
      }
    }
    Fail(start, "unterminated DOCTYPE");
  }

  std::string_view ParseName(NameKind kind) {
    const std::size_t start = position_;
    if (position_ >= size_ || !kNameStart[static_cast<unsigned char>(text_[position_])]) {
      switch (kind) {
        case NameKind::kElement:
          Fail(position_, "expected an element name after '<' (write &lt; for a '<' in text)");
        case NameKind::kAttribute:
          Fail(position_, "expected an attribute name, '>' or '/>'");
        case NameKind::kEndTag:
          Fail(position_, "expected the element's name after '</'");
      }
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
      i = DecodeReference(raw, i, start, decoded);
    }
    document_.decoded_.push_back(std::move(decoded));
    return document_.decoded_.back();
  }

  // Appends what the reference at raw[amp] stands for (raw starts at text_[base]); returns the
  // index of its ';'.
  std::size_t DecodeReference(std::string_view raw, std::size_t amp, std::size_t base,
                              std::string& out) {
    std::size_t end = amp + 1;
    while (end < raw.size() &&
           (raw[end] == '#' || kNameChar[static_cast<unsigned char>(raw[end])])) {
      ++end;
    }
    const std::string_view entity = raw.substr(amp + 1, end - amp - 1);
    if (entity.empty()) {
      Fail(base + amp, "'&' must start an entity such as &amp; (write &amp; for a '&')");
    }
    if (end >= raw.size() || raw[end] != ';') {
      Fail(base + amp, "entity '&" + std::string(entity) + "' needs a ';' at its end");
    }
    if (entity == "amp") {
      out.push_back('&');
    } else if (entity == "lt") {
      out.push_back('<');
    } else if (entity == "gt") {
      out.push_back('>');
    } else if (entity == "quot") {
      out.push_back('"');
    } else if (entity == "apos") {
      out.push_back('\'');
    } else if (entity[0] == '#') {
      AppendUtf8(out, CharacterReference(entity, base + amp));
    } else {
      Fail(base + amp, "unknown entity '&" + std::string(entity) +
                           ";'; XML has only &amp; &lt; &gt; &quot; &apos; and &#...;");
    }
    return end;
  }

  // The code point of "#65" or "#x41" (the text between '&' and ';'), if XML allows it.
  std::uint32_t CharacterReference(std::string_view entity, std::size_t offset) {
    const std::string written = "'&" + std::string(entity) + ";'";
    const bool hex = entity.size() > 1 && entity[1] == 'x';
    const std::string_view digits = entity.substr(hex ? 2 : 1);
    const bool all_digits =
        !digits.empty() && std::all_of(digits.begin(), digits.end(), [hex](char c) {
          return hex ? std::isxdigit(static_cast<unsigned char>(c)) != 0
                     : std::isdigit(static_cast<unsigned char>(c)) != 0;
        });
    if (!all_digits) {
      Fail(offset, "bad character reference " + written +
                       "; expected &#DIGITS; or &#xHEX; (with a lowercase x)");
    }
    // Saturate just past the last code point, so that any number of digits cannot overflow.
    constexpr std::uint32_t kPastLast = 0x110000;
    std::uint32_t code = 0;
    for (const char c : digits) {
      std::uint32_t digit = 0;
      std::from_chars(&c, &c + 1, digit, hex ? 16 : 10);
      code = std::min(kPastLast, code * (hex ? 16 : 10) + digit);
    }
    if (code >= kPastLast) {
      Fail(offset, "character reference " + written + " is beyond U+10FFFF, the last code point");
    }
    if (code >= 0xD800 && code <= 0xDFFF) {
      Fail(offset, "character reference " + written + " is the surrogate " + CodePointName(code) +
                       ", which is not a character");
    }
    if (code == 0)
      Fail(offset, "character reference " + written + " is NUL, which XML does not allow");
    if (!IsXmlChar(code)) {
      Fail(offset, "character reference " + written + " is " + CodePointName(code) +
                       ", which XML 1.0 does not allow");
    }
    return code;
  }

  // A scan is fastest for the handful of attributes a node has; past kScannedAttributes a set
  // of names keeps an element of thousands linear (a scan is quadratic: minutes for 100,000).
  void CheckUnique(int first_attribute, const XmlAttribute& attribute) {
    constexpr int kScannedAttributes = 16;
    const int count = static_cast<int>(document_.attributes_.size()) - first_attribute;
    const auto begin = document_.attributes_.begin() + first_attribute;
    bool duplicate = false;
    if (count < kScannedAttributes) {
      duplicate = std::any_of(begin, document_.attributes_.end(),
                              [&](const XmlAttribute& a) { return a.name == attribute.name; });
    } else {
      if (count == kScannedAttributes) {
        attribute_names_.clear();
        for (auto at = begin; at != document_.attributes_.end(); ++at)
          attribute_names_.insert(at->name);
      }
      duplicate = !attribute_names_.insert(attribute.name).second;
    }
    if (duplicate) {
      Fail(attribute.name_offset, "duplicate attribute '" + std::string(attribute.name) + "'");
    }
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
      attribute.name = ParseName(NameKind::kAttribute);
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
      CheckUnique(element.first_attribute, attribute);
      document_.attributes_.push_back(attribute);
      ++document_.elements_[static_cast<std::size_t>(element_index)].attribute_count;
    }
  }

  // At a '<' that starts a tag: the element, its attributes, and either its end (`/>`) or a
  // new entry on the stack of open elements.
  void OpenElement() {
    const std::size_t start = position_;
    ++position_;  // '<'
    XmlElement element;
    element.offset = static_cast<std::uint32_t>(start);
    element.name = ParseName(NameKind::kElement);
    const int index = static_cast<int>(document_.elements_.size());
    document_.elements_.push_back(element);
    if (!stack_.empty()) {
      Open& parent = stack_.back();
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
    stack_.push_back(Open{index, -1, {}});
  }

  // At the "</" of an end tag: it must name the innermost open element.
  void CloseElement() {
    const std::size_t close_start = position_;
    position_ += 2;
    const std::string_view name = ParseName(NameKind::kEndTag);
    SkipSpaces();
    if (position_ >= size_ || text_[position_] != '>') {
      Fail(position_, "expected '>' to end </" + std::string(name) + ">");
    }
    ++position_;
    Open& open = stack_.back();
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
    stack_.pop_back();
  }

  void ParseElement() {
    OpenElement();
    while (!stack_.empty()) {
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
        const XmlElement& open = document_.elements_[static_cast<std::size_t>(stack_.back().index)];
        Fail(open.offset, "element <" + std::string(open.name) + "> is never closed");
      }
      if (next > after_spaces) {
        const std::string_view piece = Decode(text_start, next);
        if (!TrimView(piece).empty()) stack_.back().text += piece;
      }
      position_ = next;
      // Dispatch on the character after '<': most tags are elements, so most compare nothing.
      const char after_lt = position_ + 1 < size_ ? text_[position_ + 1] : '\0';
      if (after_lt == '/') {
        CloseElement();
      } else if (after_lt == '!' && StartsWith("<!--")) {
        SkipPast("-->", "comment");
      } else if (after_lt == '!' && StartsWith("<![CDATA[")) {
        const std::size_t start = position_ + 9;
        SkipPast("]]>", "CDATA section");
        stack_.back().text += text_.substr(start, position_ - 3 - start);
      } else if (after_lt == '?') {
        SkipPast("?>", "processing instruction");
      } else {
        OpenElement();
      }
    }
  }

  XmlDocument& document_;
  std::string_view text_;
  std::size_t size_ = 0;
  std::size_t position_ = 0;
  std::vector<Open> stack_;
  bool seen_doctype_ = false;
  std::unordered_set<std::string_view> attribute_names_;  // of one element with many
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
  // Columns count characters, as editors do, not bytes: every byte but UTF-8's continuation
  // bytes (10xxxxxx) starts one. A byte order mark is no character an editor shows.
  std::size_t column_start = line_starts_[line_index];
  if (column_start == 0 && text.starts_with(kUtf8ByteOrderMark) &&
      offset >= kUtf8ByteOrderMark.size()) {
    column_start = kUtf8ByteOrderMark.size();
  }
  const std::size_t end = std::min<std::size_t>(offset, text.size());
  int column = 1;
  // Locations come mostly in order: go on from the last one when it is earlier on this line,
  // so 100,000 problems on one long line cost one pass over it, not one each.
  if (column_cache_.line_index == line_index && column_cache_.offset >= column_start &&
      column_cache_.offset <= end) {
    column_start = column_cache_.offset;
    column = column_cache_.column;
  }
  for (std::size_t i = column_start; i < end; ++i) {
    column += (static_cast<unsigned char>(text[i]) & 0xC0u) != 0x80u;
  }
  column_cache_ = {line_index, end, column};
  return SourceLocation{file_, static_cast<int>(line_index + 1), column};
}

SourceLocation XmlDocument::LocationInValue(const XmlAttribute& attribute,
                                            int column_in_value) const {
  // Walk the raw text so that an entity (&amp;) counts as the bytes it stands for: one for
  // the predefined five, a character's UTF-8 length for a reference (&#xE9; is two).
  const std::string& text = *text_;
  std::size_t raw = attribute.value_offset;
  for (int decoded = 1; decoded < column_in_value && raw < text.size(); ++decoded) {
    if (text[raw] == '&') {
      const std::size_t semicolon = text.find(';', raw);
      if (semicolon != std::string::npos && raw + 1 < semicolon && text[raw + 1] == '#') {
        const bool hex = text[raw + 2] == 'x';
        std::uint32_t code = 0;
        std::from_chars(text.data() + raw + (hex ? 3 : 2), text.data() + semicolon, code,
                        hex ? 16 : 10);
        std::string utf8;
        AppendUtf8(utf8, code);
        decoded += static_cast<int>(utf8.size()) - 1;
      }
      raw = semicolon == std::string::npos ? raw + 1 : semicolon + 1;
    } else {
      ++raw;
    }
  }
  return LocationOf(static_cast<std::uint32_t>(raw));
}

}  // namespace talon::bt
