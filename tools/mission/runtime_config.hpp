#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "nodes/mission/mission_runtime.hpp"

namespace talon::tools {

/// The "runtime" section of a mission configuration: the mission loop's own tunables, a key
/// per scalar field of nodes::MissionParams (documented there with its default), e.g.
/// {"tick_period_s": 0.1, "max_pole_lean_m": 3}. Applied over `params`; an absent key keeps
/// its value. Throws std::invalid_argument naming `source` and the key: an unknown key (with
/// the nearest known one), a value of the wrong type, or one MissionParams::Validate refuses.
void ApplyRuntimeParams(const nlohmann::json& section, const std::string& source,
                        nodes::MissionParams& params);

/// The "pole_clearance" section: control::PoleClearance::Params by key (clearance_m,
/// overfly_margin_m, lookahead_s, escape_speed_m_s, climb_speed_m_s), applied over
/// params.poles and checked as PoleClearance checks them.
void ApplyPoleClearanceParams(const nlohmann::json& section, const std::string& source,
                              nodes::MissionParams& params);

/// The "team" section: nodes::TeamMember::Params by key (report_period_s,
/// neighbour_timeout_s, manager_silence_s), applied over params.team and checked as
/// TeamMember checks them. Read by UAVs flying in a team only.
void ApplyTeamParams(const nlohmann::json& section, const std::string& source,
                     nodes::MissionParams& params);

/// The "separation" section: control::SeparationFilter::Params by key (separation_m,
/// horizon_s, influence_m, escape_speed_m_s, sidestep_speed_m_s, max_report_age_s,
/// stale_margin_m_s), applied
/// over params.separation and checked as SeparationFilter checks them.
void ApplySeparationParams(const nlohmann::json& section, const std::string& source,
                           nodes::MissionParams& params);

/// The "task_manager" section: control::TaskManager::Params by key (silence_timeout_s,
/// silence_gaps, claim_radius_m, popped_radius_m, coverage_cell_m, coverage_reach_m,
/// min_handover_area_m2, min_help_distance_m), applied over params.task_manager and checked
/// as TaskManager checks them. Read by the task manager of a team only.
void ApplyTaskManagerParams(const nlohmann::json& section, const std::string& source,
                            nodes::MissionParams& params);

/// Each section's fields with their values, for traces and summaries.
nlohmann::json RuntimeParamsJson(const nodes::MissionParams& params);
nlohmann::json PoleClearanceParamsJson(const nodes::MissionParams& params);
nlohmann::json TeamParamsJson(const nodes::MissionParams& params);
nlohmann::json SeparationParamsJson(const nodes::MissionParams& params);
nlohmann::json TaskManagerParamsJson(const nodes::MissionParams& params);

/// The keys each section knows, in declaration order.
std::vector<std::string> RuntimeParamKeys();
std::vector<std::string> PoleClearanceParamKeys();
std::vector<std::string> TeamParamKeys();
std::vector<std::string> SeparationParamKeys();
std::vector<std::string> TaskManagerParamKeys();

}  // namespace talon::tools
