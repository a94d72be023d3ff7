#include "bt/actions/set_blackboard.hpp"

namespace talon::bt {

SetBlackboard::SetBlackboard(std::string name, const NodeConfig& config)
    : SyncActionNode(std::move(name), config) {
  const PortBinding& key = detail::FindBinding(config, kOutputKey);
  destination_ = key.entry != nullptr ? key.entry : &config.blackboard->Resolve(key.text);
  const PortBinding& value = detail::FindBinding(config, kValue);
  source_ = value.entry;
  if (source_ == nullptr) literal_ = Value(std::string(value.text));
}

NodeStatus SetBlackboard::OnTick() {
  const Value& value = source_ != nullptr ? source_->value() : literal_;
  if (value.empty()) {
    SetFailureReason("source is empty");
    return NodeStatus::kFailure;
  }
  const TypeInfo* target = destination_->declared_type();
  if (target == nullptr && destination_->has_value()) target = destination_->value().type();
  if (target == nullptr || target == value.type()) {
    destination_->SetValue(value);
    return NodeStatus::kSuccess;
  }
  std::string error;
  Value converted = Value::DefaultOf(*target);
  if (converted.empty() || !ConvertInto(value, *target, converted.data(), error)) {
    throw RuntimeError("cannot write '" + value.ToText() + "' to '" + destination_->key() +
                       "' of type " + std::string(target->name) + ": " + error);
  }
  destination_->SetValue(std::move(converted));
  return NodeStatus::kSuccess;
}

}  // namespace talon::bt
