// What one mission tick costs in control: the guidance law, the follower and the geofence run
// every tick for every UAV; planning runs once per search (and per re-partition later).
#include <benchmark/benchmark.h>

#include "control/frames/attitude.hpp"
#include "control/frames/gimbal_angles.hpp"
#include "control/guidance/pixel_direction_guidance.hpp"
#include "control/safety/geofence.hpp"
#include "control/search/path_follower.hpp"
#include "control/search/search_plan.hpp"

namespace talon::control {
namespace {

void BM_PixelDirectionGuidance(benchmark::State& bench) {
  PixelDirectionGuidance::Params params;
  params.p_BS = {0.4, 0.0, -0.2};
  const PixelDirectionGuidance guidance(params);
  UavState state;
  state.R_WB = Attitude{0.02, -0.05, 1.0}.R_WB();
  const auto R_BC = GimbalAngles{0.1, 0.0}.R_BC();
  PixelDirectionGuidance::Observation seen;
  seen.pixel_px = {400, 200};
  seen.pixel_velocity_px_s = {20, -5};
  seen.range_m = 5.0;
  for (auto _ : bench)
    benchmark::DoNotOptimize(guidance.Compute(state, R_BC, seen));
}
BENCHMARK(BM_PixelDirectionGuidance);

void BM_GeofenceFilterNearAWall(benchmark::State& bench) {
  const Geofence fence(Geofence::Params{});
  UavState state;
  state.p_WB = {97.5, 20, 4};
  state.v_WB = {1.8, 0.5, 0};
  VelocityCommand command;
  command.v_WB = {3, 1, 0};
  for (auto _ : bench)
    benchmark::DoNotOptimize(fence.Filter(state, command, 0.05));
}
BENCHMARK(BM_GeofenceFilterNearAWall);

void BM_PathFollowerStep(benchmark::State& bench) {
  const SearchPlan plan = SearchPlan::Make(SearchPlan::Request{});
  PathFollower follower(plan.path, PathFollower::Params{});
  UavState state;
  state.p_WB = plan.path.p_W.front();
  for (auto _ : bench)
    benchmark::DoNotOptimize(follower.Step(state, 0.05));
}
BENCHMARK(BM_PathFollowerStep);

void BM_SearchPlanMbzirc(benchmark::State& bench) {
  SearchPlan::Request request;
  request.coverage_cell_m = 0.5;
  for (auto _ : bench)
    benchmark::DoNotOptimize(SearchPlan::Make(request));
}
BENCHMARK(BM_SearchPlanMbzirc)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace talon::control
