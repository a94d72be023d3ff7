#include "bt/xml/palette_writer.hpp"

namespace talon::bt {

std::string EscapeXml(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&apos;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::string ConstraintMetadataKey(std::string_view port_name) {
  return std::string(kConstraintMetadataPrefix) + std::string(port_name);
}

namespace {

// BehaviorTree.CPP 4.10's addNodeModelToXML writes a manifest's metadata as
// <MetadataFields><Metadata key="value"/>...</MetadataFields>, one attribute per element,
// and its tree loader reads nothing of a TreeNodesModel but SubTree ports; Groot2 shows the
// fields as the node's metadata. An extra port attribute, by contrast, is not in its format.
std::string ConstraintMetadata(const NodeManifest& manifest) {
  std::string fields;
  for (const PortInfo& port : manifest.ports) {
    if (port.constraint.empty()) continue;
    fields += "        <Metadata " + ConstraintMetadataKey(port.name) + "=\"" +
              EscapeXml(port.constraint.ToString()) + "\"/>\n";
  }
  if (fields.empty()) return "";
  return "      <MetadataFields>\n" + fields + "      </MetadataFields>\n";
}

}  // namespace

std::string WritePalette(const NodeFactory& factory, bool include_builtins) {
  const NodeFactory builtins;
  std::string xml = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<root BTCPP_format=\"4\">\n";
  xml += "  <TreeNodesModel>\n";
  for (const NodeManifest* manifest : factory.Manifests()) {
    if (manifest->kind == NodeKind::kSubTree) continue;
    const NodeManifest* builtin = builtins.Find(manifest->registration_id);
    if (!include_builtins && builtin == manifest) continue;
    const std::string kind(ToString(manifest->kind));
    xml += "    <" + kind + " ID=\"" + EscapeXml(manifest->registration_id) + "\"";
    if (manifest->ports.empty() && manifest->description.empty()) {
      xml += "/>\n";
      continue;
    }
    xml += ">\n";
    for (const PortInfo& port : manifest->ports) {
      xml += "      <" + std::string(ToModelElement(port.direction)) + " name=\"" +
             EscapeXml(port.name) + "\"";
      if (!port.type_name.empty()) xml += " type=\"" + EscapeXml(port.type_name) + "\"";
      if (port.default_text) xml += " default=\"" + EscapeXml(*port.default_text) + "\"";
      xml += ">" + EscapeXml(port.description) + "</" +
             std::string(ToModelElement(port.direction)) + ">\n";
    }
    if (!manifest->description.empty()) {
      // BehaviorTree.CPP's writeTreeNodesModelXML puts the description in its own element.
      xml += "      <description>" + EscapeXml(manifest->description) + "</description>\n";
    }
    xml += ConstraintMetadata(*manifest);
    xml += "    </" + kind + ">\n";
  }
  xml += "  </TreeNodesModel>\n</root>\n";
  return xml;
}

}  // namespace talon::bt
