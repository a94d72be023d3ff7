#include "bt/blackboard/blackboard.hpp"

#include <algorithm>

namespace talon::bt {

void WriteLog::Record(Entry& entry) {
  if (entry.in_write_log_) return;
  entry.in_write_log_ = true;
  written_.push_back(&entry);
}

const std::vector<Entry*>& WriteLog::Drain() {
  drained_.swap(written_);
  written_.clear();
  for (Entry* entry : drained_)
    entry->in_write_log_ = false;
  return drained_;
}

bool Entry::GetSlow(const TypeInfo& type, void* out, std::string& error) const {
  if (value_.empty()) {
    error = "blackboard entry '" + key_ + "' was never written";
    return false;
  }
  if (!ConvertInto(value_, type, out, error)) {
    error = "blackboard entry '" + key_ + "': " + error;
    return false;
  }
  return true;
}

std::shared_ptr<Blackboard> Blackboard::Create(std::shared_ptr<Blackboard> parent,
                                               std::string instance_path) {
  // One allocation for the scope and its control block (the constructor is private, so
  // make_shared needs a way in).
  struct Constructible : Blackboard {
    Constructible(std::shared_ptr<Blackboard> p, std::string path)
        : Blackboard(std::move(p), std::move(path)) {}
  };
  return std::make_shared<Constructible>(std::move(parent), std::move(instance_path));
}

Blackboard::Blackboard(std::shared_ptr<Blackboard> parent, std::string instance_path)
    : parent_(std::move(parent)), instance_path_(std::move(instance_path)) {
  root_ = parent_ ? parent_->root_ : this;
}

Entry& Blackboard::Resolve(std::string_view key) {
  if (!key.empty() && key.front() == '@') {
    return root_->Resolve(key.substr(1));
  }
  if (parent_) {
    if (const Remap* remap = FindRemap(key)) return parent_->Resolve(remap->parent_key);
  }
  if (auto found = entries_.find(key); found != entries_.end()) return found->second;
  if (auto_remap_ && parent_ && (key.empty() || key.front() != '_')) {
    return parent_->Resolve(key);
  }
  return entries_.try_emplace(std::string(key), std::string(key), *this).first->second;
}

Entry* Blackboard::Find(std::string_view key) {
  return const_cast<Entry*>(static_cast<const Blackboard*>(this)->Find(key));
}

const Entry* Blackboard::Find(std::string_view key) const {
  if (!key.empty() && key.front() == '@') return root_->Find(key.substr(1));
  if (parent_) {
    if (const Remap* remap = FindRemap(key)) {
      return static_cast<const Blackboard*>(parent_.get())->Find(remap->parent_key);
    }
  }
  if (auto found = entries_.find(key); found != entries_.end()) return &found->second;
  if (auto_remap_ && parent_ && (key.empty() || key.front() != '_')) {
    return static_cast<const Blackboard*>(parent_.get())->Find(key);
  }
  return nullptr;
}

void Blackboard::AddRemap(std::string internal_key, std::string parent_key) {
  for (Remap& remap : remaps_) {
    if (remap.internal_key == internal_key) {
      remap.parent_key = std::move(parent_key);
      return;
    }
  }
  remaps_.push_back(Remap{std::move(internal_key), std::move(parent_key)});
}

std::vector<std::string> Blackboard::LocalKeys() const {
  std::vector<std::string> keys;
  keys.reserve(entries_.size());
  for (const auto& [key, entry] : entries_)
    keys.push_back(key);
  std::sort(keys.begin(), keys.end());
  return keys;
}

}  // namespace talon::bt
