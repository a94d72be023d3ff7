// Fuzzes the tree loader: the XML parser, the tree document (includes, models, subtrees), the
// builder (uids, ports, scripts, constraints) and the blackboard type check, with every node
// type the `talon` command knows registered. It loads only: ticking is not what is fuzzed.
// A LoadError is the expected rejection of bad input; anything else is a finding.
#include <cstddef>
#include <cstdint>
#include <string>

#include "bt/core/errors.hpp"
#include "bt/core/node_factory.hpp"
#include "bt/xml/tree_loader.hpp"
#include "nodes/register_mission_nodes.hpp"

namespace {

talon::bt::NodeFactory MakeFactory() {
  talon::bt::NodeFactory factory;  // the built-ins
  talon::nodes::RegisterMissionNodes(factory);
  return factory;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const talon::bt::NodeFactory factory = MakeFactory();
  // As `talon check` and `talon dry-run` load: types declared only in a TreeNodesModel are
  // stubbed, so the fuzzer reaches the builder with node types it invents.
  static const talon::bt::LoadOptions options = [] {
    talon::bt::LoadOptions stubbing;
    stubbing.stub_unimplemented = true;
    return stubbing;
  }();
  try {
    talon::bt::TreeLoader(factory).LoadText(std::string(reinterpret_cast<const char*>(data), size),
                                            options, "fuzz.xml");
  } catch (const talon::bt::LoadError&) {
  }
  return 0;
}
