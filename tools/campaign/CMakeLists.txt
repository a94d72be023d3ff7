# Campaigns: many seeds of one scenario flown with one or more trees in worker processes, their
# per-run rows (runs.jsonl, resumable), the per-tree statistics, paired comparisons, the HTML
# report, kept traces and shard merging. The `campaign` verb is wiring over this library.
add_library(talon_campaign_tools
  campaign_report.cpp
  campaign_results.cpp
  campaign_runner.cpp
  campaign_statistics.cpp
  campaign_worker.cpp
  child_process.cpp
  kept_traces.cpp
  paired_comparison.cpp
  progress_meter.cpp
  report_charts.cpp
  run_cause.cpp
  run_key.cpp
  run_log.cpp
  run_row.cpp
  seed_range.cpp
  shard.cpp
  tree_aggregate.cpp)
target_include_directories(talon_campaign_tools PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(talon_campaign_tools PUBLIC talon_mission_tools nlohmann_json::nlohmann_json
                                           PRIVATE talon_viewer)
