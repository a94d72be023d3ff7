#pragma once

#include <ode/ode.h>

#include <vector>

#include "sim/arena_spec.hpp"

namespace talon::sim {

/// The static geometry of the arena in ODE: the ground plane z = 0 and one thin box per net
/// on the four sides. Geoms are in no space; the world tests them pairwise with dCollide.
class Arena {
 public:
  explicit Arena(const ArenaSpec& spec);
  ~Arena();
  Arena(const Arena&) = delete;
  Arena& operator=(const Arena&) = delete;

  const ArenaSpec& spec() const { return spec_; }
  dGeomID ground() const { return ground_; }
  const std::vector<dGeomID>& nets() const { return nets_; }

  /// Net thickness: thin enough to look like a net, thick enough that a vehicle at 20 m/s
  /// cannot pass through it in one 4 ms step without a contact.
  static constexpr double kNetThickness_m = 0.2;

 private:
  ArenaSpec spec_;
  dGeomID ground_ = nullptr;
  std::vector<dGeomID> nets_;
};

}  // namespace talon::sim
