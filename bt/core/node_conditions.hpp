#pragma once

#include <array>
#include <string_view>

#include "bt/script/script.hpp"

namespace talon::bt {

/// The pre- and post-condition scripts of one node, in BehaviorTree.CPP's evaluation order.
struct NodeConditions {
  enum Pre { kFailureIf, kSuccessIf, kSkipIf, kWhile, kPreCount };
  enum Post { kOnSuccess, kOnFailure, kAlways, kOnHalted, kPostCount };

  static constexpr std::array<std::string_view, kPreCount> kPreAttributes = {
      "_failureIf", "_successIf", "_skipIf", "_while"};
  static constexpr std::array<std::string_view, kPostCount> kPostAttributes = {
      "_onSuccess", "_onFailure", "_post", "_onHalted"};

  std::array<Script, kPreCount> pre;
  std::array<Script, kPostCount> post;
};

}  // namespace talon::bt
