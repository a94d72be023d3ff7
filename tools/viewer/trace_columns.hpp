#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace talon::viewer {

/// The trace as the page embeds it: column-wise, so the page parses flat arrays of numbers
/// instead of one object per record, and decodes a UAV's ticks only when it is shown.
///   {"encoding":"talon-columns","version":1,"source":..., "strings":[...],
///    "raw":[[line, record or text], ...], "runs":[{"uav":k,"ticks":COLUMN}], "world":COLUMN}
/// `raw` holds every line the page must check itself (headers, events, errors, damaged lines,
/// unknown types), with its line number; `runs` the tick records that pass the page's checks,
/// in order; `world` the world records. Frame records are left out: the page gets them with
/// their images apart (frame_page_data.hpp). A COLUMN encodes a list of JSON values (`k` its kind):
///   c: all the same scalar `v`;  n: numbers `v`;  s: indices `v` into `strings`;  b: 0/1 `v`;
///   o: `n` objects, `f` = [[name, COLUMN, PRESENCE?], ...]; PRESENCE lists the rows holding
///      the field ("has") or not ("miss"), and among its values those equal to the one before,
///      which COLUMN leaves out ("same"; or the others, "fresh");
///   l: arrays, lengths `len` (or all `w` long), elements concatenated in COLUMN `e`;
///   p: short mixed arrays (tuples), lengths as l, `at[i]` the COLUMN of their i-th elements;
///   j: the values as they are.
/// trace_columns.mjs decodes it; decoding gives back the records exactly.
nlohmann::json EncodeTraceColumns(const std::vector<std::string>& lines, const std::string& source);

}  // namespace talon::viewer
