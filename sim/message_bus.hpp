#pragma once

#include <cstdint>
#include <queue>
#include <random>
#include <stdexcept>
#include <vector>

#include "sim/comms_spec.hpp"

namespace talon::sim {

/// A simulated radio between numbered endpoints (the task manager and the UAVs), for any
/// message type: a message sent at t reaches each addressee at t + latency (+ jitter), each
/// copy lost independently with the scenario's probability. Deterministic for a seed: one
/// generator, drawn in the order messages are sent. Messages to one endpoint arrive in order
/// of arrival time; two due at once, in the order they were sent.
template <typename Message>
class MessageBus {
 public:
  /// Throws std::invalid_argument on fewer than one endpoint, a negative latency or jitter,
  /// or a loss outside [0, 1].
  MessageBus(int endpoint_count, const CommsSpec& spec, std::uint64_t seed)
      : spec_(spec), inboxes_(static_cast<std::size_t>(endpoint_count)), random_(seed) {
    if (endpoint_count < 1) throw std::invalid_argument("MessageBus: needs an endpoint");
    if (!(spec.latency_s >= 0.0) || !(spec.jitter_s >= 0.0)) {
      throw std::invalid_argument("MessageBus: latency and jitter must be >= 0");
    }
    if (!(spec.loss >= 0.0 && spec.loss <= 1.0)) {
      throw std::invalid_argument("MessageBus: loss must be in [0, 1]");
    }
  }

  int endpoint_count() const { return static_cast<int>(inboxes_.size()); }

  /// Sends to one endpoint.
  void Send(int to, const Message& message, double time_s) {
    Inbox& inbox = inboxes_.at(static_cast<std::size_t>(to));
    ++sent_;
    if (spec_.loss > 0.0 && uniform_(random_) < spec_.loss) {
      ++lost_;
      return;
    }
    const double jitter_s = spec_.jitter_s > 0.0 ? spec_.jitter_s * uniform_(random_) : 0.0;
    inbox.push({time_s + spec_.latency_s + jitter_s, next_order_++, message});
  }

  /// Sends a copy to every endpoint but the sender.
  void Broadcast(int from, const Message& message, double time_s) {
    for (int to = 0; to < endpoint_count(); ++to) {
      if (to != from) Send(to, message, time_s);
    }
  }

  /// The messages that have reached endpoint by time_s, oldest first, and forgets them.
  std::vector<Message> Receive(int endpoint, double time_s) {
    Inbox& inbox = inboxes_.at(static_cast<std::size_t>(endpoint));
    std::vector<Message> arrived;
    while (!inbox.empty() && inbox.top().arrival_s <= time_s + 1e-9) {
      arrived.push_back(inbox.top().message);
      inbox.pop();
    }
    return arrived;
  }

  std::int64_t sent() const { return sent_; }
  std::int64_t lost() const { return lost_; }

 private:
  struct InFlight {
    double arrival_s;
    std::int64_t order;
    Message message;
    bool operator>(const InFlight& other) const {
      return arrival_s != other.arrival_s ? arrival_s > other.arrival_s : order > other.order;
    }
  };
  using Inbox = std::priority_queue<InFlight, std::vector<InFlight>, std::greater<InFlight>>;

  CommsSpec spec_;
  std::vector<Inbox> inboxes_;
  std::mt19937_64 random_;
  std::uniform_real_distribution<double> uniform_{0.0, 1.0};
  std::int64_t sent_ = 0;
  std::int64_t lost_ = 0;
  std::int64_t next_order_ = 0;
};

}  // namespace talon::sim
