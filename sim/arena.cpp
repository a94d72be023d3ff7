#include "sim/arena.hpp"

namespace talon::sim {

Arena::Arena(const ArenaSpec& spec) : spec_(spec) {
  ground_ = dCreatePlane(nullptr, 0, 0, 1, 0);
  const double L = spec.length_m;
  const double W = spec.width_m;
  const double H = spec.height_m;
  const double t = kNetThickness_m;
  // Each net's inner face lies on the arena's boundary.
  const struct {
    double x, y, size_x, size_y;
  } nets[] = {{-0.5 * t, 0.5 * W, t, W + 2 * t},
              {L + 0.5 * t, 0.5 * W, t, W + 2 * t},
              {0.5 * L, -0.5 * t, L, t},
              {0.5 * L, W + 0.5 * t, L, t}};
  for (const auto& net : nets) {
    dGeomID box = dCreateBox(nullptr, net.size_x, net.size_y, H);
    dGeomSetPosition(box, net.x, net.y, 0.5 * H);
    nets_.push_back(box);
  }
}

Arena::~Arena() {
  for (dGeomID net : nets_)
    dGeomDestroy(net);
  dGeomDestroy(ground_);
}

}  // namespace talon::sim
