#include "sim/scenario_placement.hpp"

#include <random>

#include "sim/seeding.hpp"

namespace talon::sim {
namespace {

double DistanceToRectangle(const Eigen::Vector2d& p, const Eigen::Vector2d& min,
                           const Eigen::Vector2d& size) {
  const Eigen::Vector2d nearest = p.cwiseMax(min).cwiseMin(min + size);
  return (p - nearest).norm();
}

}  // namespace

bool PlaceRandomBalloons(const RandomBalloons& request, const ArenaSpec& arena, std::uint64_t seed,
                         std::vector<BalloonSpec>& balloons) {
  constexpr int kTriesPerBalloon = 10000;
  std::mt19937_64 random = MakeNoiseSource(seed, "balloons");
  std::uniform_real_distribution<double> x(request.margin_m, arena.length_m - request.margin_m);
  std::uniform_real_distribution<double> y(request.margin_m, arena.width_m - request.margin_m);
  std::uniform_real_distribution<double> height(request.min_height_m, request.max_height_m);
  if (request.count > 0 && (x.a() > x.b() || y.a() > y.b())) return false;
  std::vector<BalloonSpec> placed = balloons;
  for (int n = 0; n < request.count; ++n) {
    bool found = false;
    for (int attempt = 0; attempt < kTriesPerBalloon && !found; ++attempt) {
      const Eigen::Vector2d p(x(random), y(random));
      const double h = height(random);
      if (DistanceToRectangle(p, arena.takeoff_min_W, arena.takeoff_size_m) <
          request.min_separation_m) {
        continue;
      }
      bool clear = true;
      for (const BalloonSpec& other : placed) {
        if ((other.p_W_base - p).norm() < request.min_separation_m) clear = false;
      }
      if (!clear) continue;
      BalloonSpec spec = request.look;
      spec.id = static_cast<int>(placed.size());
      spec.p_W_base = p;
      spec.height_m = h;
      placed.push_back(spec);
      found = true;
    }
    if (!found) return false;
  }
  balloons = std::move(placed);
  return true;
}

}  // namespace talon::sim
