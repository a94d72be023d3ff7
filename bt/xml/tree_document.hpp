#pragma once

#include <cstddef>
#include <deque>
#include <map>
#include <string>
#include <vector>

#include "bt/core/node_factory.hpp"
#include "bt/xml/xml_document.hpp"

namespace talon::bt {

/// One `<BehaviorTree ID="...">` of a file or of a file it includes.
struct TreeDefinition {
  std::string id;
  const XmlDocument* document = nullptr;
  const XmlElement* element = nullptr;
};

/// A tree file with its includes, parsed and checked for shape (root tag, format version,
/// tree IDs, TreeNodesModel entries) but not yet built into nodes.
class TreeDocument {
 public:
  /// Throws LoadError for unreadable files, malformed XML and a wrong document shape.
  static TreeDocument FromFile(const std::string& path, const NodeFactory& factory);
  static TreeDocument FromText(std::string text, std::string file_name, const NodeFactory& factory);

  TreeDocument(TreeDocument&&) noexcept = default;

  const TreeDefinition* FindTree(std::string_view id) const;
  /// Tree IDs in the order they appear (main file first, then includes).
  const std::vector<std::string>& tree_ids() const { return tree_ids_; }
  /// Node types declared in TreeNodesModel elements, SubTree models included.
  const std::map<std::string, NodeManifest, std::less<>>& models() const { return models_; }
  /// The tree to execute: `preferred` if given, else main_tree_to_execute, else the only tree.
  /// Throws LoadError when that is ambiguous or names no tree.
  const TreeDefinition& MainTree(const std::string& preferred) const;

  const XmlDocument& main_document() const { return documents_.front(); }
  /// True when the main file names its main tree (main_tree_to_execute).
  bool names_main_tree() const { return !main_tree_to_execute_.empty(); }

 private:
  TreeDocument() = default;
  void AddFile(std::string text, std::string file_name, const NodeFactory& factory,
               std::vector<std::string>& include_stack);
  void ReadModel(const XmlDocument& document, const XmlElement& model, const NodeFactory& factory);

  std::deque<XmlDocument> documents_;
  std::map<std::string, TreeDefinition, std::less<>> trees_;
  std::vector<std::string> tree_ids_;
  std::map<std::string, NodeManifest, std::less<>> models_;
  std::string main_tree_to_execute_;
  /// Offset of the main_tree_to_execute attribute in the main file; located only on error.
  std::uint32_t main_tree_offset_ = 0;
};

/// The largest tree file read: the biggest shipped tree is a few kB, and a cap keeps a mistake
/// (a log, an image, a 16 MB tag) from holding up `talon check` in an editor.
inline constexpr std::size_t kMaxTreeFileBytes = std::size_t{8} << 20;

/// The contents of a regular file of at most kMaxTreeFileBytes; throws LoadError naming the
/// path when it cannot be read, is a directory, device or FIFO, or is larger.
std::string ReadTextFile(const std::string& path);

/// The TypeInfo for a type name as a TreeNodesModel writes it ("int", "double",
/// "std::string", "bool", ...); nullptr for names this program does not know.
const TypeInfo* TypeFromModelName(std::string_view name);

}  // namespace talon::bt
