// A three-UAV trace from a one-UAV mission trace, to measure the viewer on a realistic size:
//   node tests/viewer/make_three_uav_trace.mjs ONE_UAV.jsonl THREE_UAV.jsonl [REPEAT]
// Three copies of the header and the tick/error lines (top-level "uav":0/1/2, ticks of the
// three interleaved as the runner writes them); world records merged into one per time, their
// per-UAV arrays carrying each copy's uav id (balloons are shared: kept once); events copied.
// UAV k's positions are shifted k m east so the three paths differ on the map. REPEAT (1) > 1
// plays the mission again that many times, later in time, for a longer trace than any run gives.
import { readFileSync, writeFileSync } from 'node:fs';

const [input, output, repeatText = '1'] = process.argv.slice(2);
if (!input || !output) {
  console.error('usage: make_three_uav_trace.mjs ONE_UAV.jsonl THREE_UAV.jsonl');
  process.exit(2);
}
const kUavs = 3;
const kPerUav = ['uavs', 'beliefs', 'detections', 'targets', 'search_areas'];
const records = readFileSync(input, 'utf8').split('\n').filter((l) => l.trim()).map((l) => JSON.parse(l));

const shifted = (p, k) => (Array.isArray(p) ? [p[0] + k, ...p.slice(1)] : p);
const lines = [];
const copies = (record) => {
  for (let k = 0; k < kUavs; ++k) {
    const copy = { ...record, uav: k };
    if (record.type === 'header') copy.run = { ...record.run, uav: k };
    lines.push(JSON.stringify(copy));
  }
};
for (const record of records.filter((r) => r.type === 'header')) copies(record);
const body = records.filter((r) => r.type !== 'header');
const last = body.filter((r) => r.type === 'tick').at(-1) ?? { t: 0, tick: 0 };
const played = [];
for (let again = 0; again < Number(repeatText); ++again) {
  const shift_s = again * (last.t + 0.05);
  for (const record of body) {
    const later = { ...record };
    if (typeof record.t === 'number') later.t = record.t + shift_s;
    if (Number.isInteger(record.tick)) later.tick = record.tick + again * last.tick;
    played.push(later);
  }
}
for (const record of played) {
  if (record.type === 'tick' || record.type === 'error' || record.type === 'event') {
    copies(record);
  } else if (record.type === 'world') {
    const merged = { ...record };
    for (const key of kPerUav) {
      if (!Array.isArray(record[key])) continue;
      merged[key] = [];
      for (let k = 0; k < kUavs; ++k) {
        for (const item of record[key]) {
          merged[key].push({ ...item, uav: k, ...(item.p ? { p: shifted(item.p, k) } : {}) });
        }
      }
    }
    lines.push(JSON.stringify(merged));
  } else {
    lines.push(JSON.stringify(record));
  }
}
const text = `${lines.join('\n')}\n`;
writeFileSync(output, text);
console.log(`${output}: ${lines.length} lines, ${(Buffer.byteLength(text) / 1e6).toFixed(1)} MB`);
