#pragma once

#include <CLI/CLI.hpp>

namespace talon::tools {

/// Adds `talon campaign --tree FILE [--tree FILE2 ...] --scenario FILE --seeds A..B [-j N]
/// [--out DIR] [--shard K/N] [--keep-traces failed|all]`: flies every (tree, seed) not yet in
/// DIR/runs.jsonl in N worker processes (forked, one per run), appending a row per finished run,
/// then writes DIR/aggregate.json, DIR/runs.csv and DIR/report.html and prints one aggregate line
/// per tree and the paired comparisons. `--shard K/N` flies the K-th of N contiguous shares of the
/// seeds (tools/campaign/shard.hpp). And `talon campaign merge DIR... --out DIR`: merges shard
/// folders' runs.jsonl and kept traces into one folder and writes its results and report.
/// Exit 0 done, 1 a run failed to finish (an interrupted worker: rerun to retry it) or the
/// results could not be written, 2 bad input: a missing tree or scenario, a bad seed range or
/// shard, a damaged or conflicting runs.jsonl, or a command line CLI11 refuses (its message;
/// the campaign verbs parse their own options to exit 2 rather than CLI11's codes).
void AddCampaignVerb(CLI::App& app);

}  // namespace talon::tools
