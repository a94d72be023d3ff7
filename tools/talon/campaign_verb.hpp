#pragma once

#include <CLI/CLI.hpp>

namespace talon::tools {

/// Adds `talon campaign --tree FILE [--tree FILE2 ...] --scenario FILE --seeds A..B [-j N]
/// [--out DIR] [--shard K/N]`: flies every (tree, seed) not yet in DIR/runs.jsonl on N
/// threads, appending a row per finished run, then writes DIR/aggregate.json and
/// DIR/runs.csv and prints one aggregate line per tree. `--shard K/N` flies the K-th of N
/// contiguous shares of the seeds (tools/campaign/shard.hpp).
/// And `talon campaign merge DIR... --out DIR`: merges shard folders' runs.jsonl into one
/// folder and writes its aggregate. Exit 0 done, 1 a mission stopped on an error (rerun to
/// retry it), 2 bad input (a missing tree or scenario, a bad seed range or shard, a damaged
/// or conflicting runs.jsonl).
void AddCampaignVerb(CLI::App& app);

}  // namespace talon::tools
