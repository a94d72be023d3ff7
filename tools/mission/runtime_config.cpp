#include "tools/mission/runtime_config.hpp"

#include <stdexcept>

#include "control/safety/pole_clearance.hpp"
#include "control/team/separation_filter.hpp"
#include "nodes/team/team_member.hpp"
#include "tools/mission/param_section.hpp"

namespace talon::tools {
namespace {

using Params = nodes::MissionParams;
using PoleParams = control::PoleClearance::Params;
using TeamParams = nodes::TeamMember::Params;
using SeparationParams = control::SeparationFilter::Params;
using TaskManagerParams = control::TaskManager::Params;

// One row per scalar MissionParams field: a new field without a row here cannot be configured.
const std::vector<ParamField<Params>>& RuntimeFields() {
  static const std::vector<ParamField<Params>> fields = {
      {"tick_period_s", &Params::tick_period_s},
      {"fence_decel_m_s2", &Params::fence_decel_m_s2},
      {"fence_reaction_s", &Params::fence_reaction_s},
      {"fence_estimate_margin_m", &Params::fence_estimate_margin_m},
      {"depth_pairing_s", &Params::depth_pairing_s},
      {"max_view_age_s", &Params::max_view_age_s},
      {"max_image_gap_s", &Params::max_image_gap_s},
      {"kept_depth_images", &Params::kept_depth_images},
      {"max_pole_lean_m", &Params::max_pole_lean_m},
      {"pole_lean_step_m", &Params::pole_lean_step_m},
      {"popped_unseen_reach_m", &Params::popped_unseen_reach_m},
      {"bare_pole_height_m", &Params::bare_pole_height_m},
      {"same_balloon_across_uavs_m", &Params::same_balloon_across_uavs_m},
      {"same_balloon_as_target_m", &Params::same_balloon_as_target_m},
      {"position_drift_m_sqrt_s", &Params::position_drift_m_sqrt_s},
  };
  return fields;
}

const std::vector<ParamField<PoleParams>>& PoleFields() {
  static const std::vector<ParamField<PoleParams>> fields = {
      {"clearance_m", &PoleParams::clearance_m},
      {"overfly_margin_m", &PoleParams::overfly_margin_m},
      {"lookahead_s", &PoleParams::lookahead_s},
      {"escape_speed_m_s", &PoleParams::escape_speed_m_s},
      {"climb_speed_m_s", &PoleParams::climb_speed_m_s},
  };
  return fields;
}

const std::vector<ParamField<TeamParams>>& TeamFields() {
  static const std::vector<ParamField<TeamParams>> fields = {
      {"report_period_s", &TeamParams::report_period_s},
      {"neighbour_timeout_s", &TeamParams::neighbour_timeout_s},
      {"manager_silence_s", &TeamParams::manager_silence_s},
      {"shared_edge_m", &TeamParams::shared_edge_m},
  };
  return fields;
}

const std::vector<ParamField<SeparationParams>>& SeparationFields() {
  static const std::vector<ParamField<SeparationParams>> fields = {
      {"separation_m", &SeparationParams::separation_m},
      {"horizon_s", &SeparationParams::horizon_s},
      {"influence_m", &SeparationParams::influence_m},
      {"escape_speed_m_s", &SeparationParams::escape_speed_m_s},
      {"sidestep_speed_m_s", &SeparationParams::sidestep_speed_m_s},
      {"max_report_age_s", &SeparationParams::max_report_age_s},
      {"stale_margin_m_s", &SeparationParams::stale_margin_m_s},
  };
  return fields;
}

const std::vector<ParamField<TaskManagerParams>>& TaskManagerFields() {
  static const std::vector<ParamField<TaskManagerParams>> fields = {
      {"silence_timeout_s", &TaskManagerParams::silence_timeout_s},
      {"silence_gaps", &TaskManagerParams::silence_gaps},
      {"claim_radius_m", &TaskManagerParams::claim_radius_m},
      {"popped_radius_m", &TaskManagerParams::popped_radius_m},
      {"coverage_cell_m", &TaskManagerParams::coverage_cell_m},
      {"coverage_reach_m", &TaskManagerParams::coverage_reach_m},
      {"min_handover_area_m2", &TaskManagerParams::min_handover_area_m2},
      {"min_help_distance_m", &TaskManagerParams::min_help_distance_m},
  };
  return fields;
}

// Applies a section over a copy of target, checks the copy as its owner would (check throws),
// and keeps it only if accepted: a bad file leaves the parameters as they were.
template <class Section, class Check>
void ApplyCheckedSection(const nlohmann::json& section, const std::string& source, const char* name,
                         const std::vector<ParamField<Section>>& fields, Section& target,
                         Check check) {
  Section changed = target;
  ApplyParamSection(section, source, name, fields, changed);
  try {
    check(changed);
  } catch (const std::exception& error) {
    throw std::invalid_argument(source + ": " + name + ": " + error.what());
  }
  target = changed;
}

}  // namespace

void ApplyTeamParams(const nlohmann::json& section, const std::string& source,
                     nodes::MissionParams& params) {
  ApplyCheckedSection(section, source, "team", TeamFields(), params.team,
                      [](const TeamParams& team) { team.Validate(); });
}

void ApplySeparationParams(const nlohmann::json& section, const std::string& source,
                           nodes::MissionParams& params) {
  ApplyCheckedSection(section, source, "separation", SeparationFields(), params.separation,
                      [](const SeparationParams& separation) {
                        const control::SeparationFilter accepts(separation);
                      });
}

void ApplyTaskManagerParams(const nlohmann::json& section, const std::string& source,
                            nodes::MissionParams& params) {
  ApplyCheckedSection(section, source, "task_manager", TaskManagerFields(), params.task_manager,
                      [](const TaskManagerParams& manager) { manager.Validate(); });
}

void ApplyRuntimeParams(const nlohmann::json& section, const std::string& source,
                        nodes::MissionParams& params) {
  ApplyCheckedSection(section, source, "runtime", RuntimeFields(), params,
                      [](const Params& runtime) { runtime.Validate(); });
}

void ApplyPoleClearanceParams(const nlohmann::json& section, const std::string& source,
                              nodes::MissionParams& params) {
  ApplyCheckedSection(section, source, "pole_clearance", PoleFields(), params.poles,
                      [](const PoleParams& poles) { const control::PoleClearance accepts(poles); });
}

nlohmann::json RuntimeParamsJson(const nodes::MissionParams& params) {
  return ParamSectionJson(RuntimeFields(), params);
}

nlohmann::json PoleClearanceParamsJson(const nodes::MissionParams& params) {
  return ParamSectionJson(PoleFields(), params.poles);
}

nlohmann::json TeamParamsJson(const nodes::MissionParams& params) {
  return ParamSectionJson(TeamFields(), params.team);
}

nlohmann::json SeparationParamsJson(const nodes::MissionParams& params) {
  return ParamSectionJson(SeparationFields(), params.separation);
}

nlohmann::json TaskManagerParamsJson(const nodes::MissionParams& params) {
  return ParamSectionJson(TaskManagerFields(), params.task_manager);
}

std::vector<std::string> RuntimeParamKeys() {
  return ParamKeys(RuntimeFields());
}
std::vector<std::string> PoleClearanceParamKeys() {
  return ParamKeys(PoleFields());
}
std::vector<std::string> TeamParamKeys() {
  return ParamKeys(TeamFields());
}
std::vector<std::string> TaskManagerParamKeys() {
  return ParamKeys(TaskManagerFields());
}
std::vector<std::string> SeparationParamKeys() {
  return ParamKeys(SeparationFields());
}

}  // namespace talon::tools
