#include "node_catalogue.hpp"

namespace talon::tools {

bt::NodeFactory MakeNodeFactory() {
  // TODO(#6): register the mission leaves of nodes/ here once they exist.
  return bt::NodeFactory();
}

}  // namespace talon::tools
