#pragma once

#include <cstdint>
#include <deque>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "bt/core/errors.hpp"

namespace talon::bt {

struct XmlAttribute {
  std::string_view name;
  /// The value with entities decoded.
  std::string_view value;
  std::uint32_t name_offset = 0;
  /// Offset of the first character after the opening quote.
  std::uint32_t value_offset = 0;
};

struct XmlElement {
  std::string_view name;
  /// Offset of the '<'.
  std::uint32_t offset = 0;
  int first_attribute = 0;
  int attribute_count = 0;
  int first_child = -1;
  int next_sibling = -1;
  int child_count = 0;
  /// Character data directly inside the element, entities decoded, trimmed.
  std::string_view text;
};

/// A parsed XML file: elements and attributes in flat arrays, names and values pointing into
/// the document's own copy of the text. Written for behaviour-tree files, where parsing
/// speed matters (trees are built per mission and per test) and every error must carry a
/// line and a column; tinyxml2 takes 45 us on the 11 kB benchmark tree and reports no
/// columns. It reads UTF-8 (with or without a byte order mark), elements, attributes,
/// character data, CDATA, comments, processing instructions, a DOCTYPE without an internal
/// subset, the five predefined entities and character references. It is strict where a lax
/// reading would run a different tree from the one written: NUL and other characters XML 1.0
/// does not allow, invalid UTF-8, references to such characters and internal subsets (whose
/// entities it would not expand) are errors.
class XmlDocument {
 public:
  /// Throws LoadError with file:line:col on malformed XML.
  static XmlDocument Parse(std::string text, std::string file_name);

  XmlDocument(XmlDocument&&) noexcept = default;
  XmlDocument& operator=(XmlDocument&&) noexcept = default;

  const XmlElement& root() const { return elements_.front(); }
  const XmlElement& element(int index) const { return elements_[static_cast<std::size_t>(index)]; }
  std::span<const XmlAttribute> attributes(const XmlElement& element) const {
    return {attributes_.data() + element.first_attribute,
            static_cast<std::size_t>(element.attribute_count)};
  }
  const XmlAttribute* FindAttribute(const XmlElement& element, std::string_view name) const;

  /// Calls `visit(child)` for each child element in order.
  template <typename Visit>
  void ForEachChild(const XmlElement& element, Visit&& visit) const {
    for (int child = element.first_child; child != -1; child = elements_[child].next_sibling) {
      visit(elements_[child]);
    }
  }

  /// The line and column of a byte offset; columns count characters, not bytes, from 1.
  SourceLocation LocationOf(std::uint32_t offset) const;
  SourceLocation LocationOf(const XmlElement& element) const { return LocationOf(element.offset); }
  SourceLocation LocationOf(const XmlAttribute& attribute) const {
    return LocationOf(attribute.name_offset);
  }
  /// Where character `column_in_value` (1-based, in the decoded value) sits in the file.
  SourceLocation LocationInValue(const XmlAttribute& attribute, int column_in_value) const;

  const std::string& file() const { return file_; }
  const std::string& text() const { return *text_; }
  /// The text, shared with whoever keeps it longer than the document (the tree's trace header).
  const std::shared_ptr<const std::string>& shared_text() const { return text_; }

 private:
  XmlDocument() = default;
  friend class XmlParser;

  std::shared_ptr<const std::string> text_;
  std::string file_;
  std::vector<XmlElement> elements_;
  std::vector<XmlAttribute> attributes_;
  /// Decoded values of attributes and text that contained entities.
  std::deque<std::string> decoded_;
  mutable std::vector<std::uint32_t> line_starts_;
  struct ColumnCache {
    std::size_t line_index = static_cast<std::size_t>(-1);
    std::size_t offset = 0;
    int column = 1;
  };
  mutable ColumnCache column_cache_;  // the last location's column, for the next on its line
};

}  // namespace talon::bt
