#pragma once

#include <string>

#include "tools/viewer/trace_file.hpp"

namespace talon::viewer {

/// One run in BehaviorTree.CPP's FileLogger2 format (.btlog), which Groot2 replays:
///   "BTCPP4-FileLogger2", protocol byte 1,
///   int32 LE length N, N bytes of tree XML (nodes carry `_uid`, SubTrees `_fullpath`),
///   int64 LE first timestamp (microseconds since the epoch; 0 here, so the file depends on
///   the trace only), then 9 bytes per status change: 6 bytes LE microseconds since the first
///   timestamp, uint16 LE uid, uint8 status (IDLE 0, RUNNING 1, SUCCESS 2, FAILURE 3, SKIPPED 4).
std::string ToBtlog(const TraceRun& run);

/// The XML the .btlog carries, as BT.CPP's WriteTreeToXML(tree, true, true) lays it out.
std::string BtlogTreeXml(const TraceRun& run);

}  // namespace talon::viewer
