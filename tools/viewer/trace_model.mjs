// The trace viewer's logic: pure functions over a parsed talon-trace, no DOM.
// `talon view` inlines this module ahead of view.mjs; tests/viewer/*.test.mjs import it.
// Format: bt/README.md, "The trace"; the mission's own records: tools/viewer/README.md.

import { decodeColumn, lazyRecords } from './trace_columns.mjs';

export const kTraceFormat = 'talon-trace';
export const kKnownVersions = [1];
export const kStatuses = ['IDLE', 'RUNNING', 'SUCCESS', 'FAILURE', 'SKIPPED'];

// Reactive controls re-tick their conditions on every tick, so those conditions flip
// IDLE -> SUCCESS -> IDLE each tick: noise in a change log.
const kReactiveTypes = new Set(['ReactiveSequence', 'ReactiveFallback']);

function fail(problems, line, message) {
  problems.push({ line, message });
}

function uavOf(record) {
  return Number.isInteger(record.uav) ? record.uav : 0;
}

function isStatus(text) {
  return kStatuses.includes(text);
}

// Checks the header's own fields; returns a message for what is wrong, or null.
function headerProblem(record) {
  if (record.format !== kTraceFormat) {
    return `not a ${kTraceFormat} trace: the header has format ${JSON.stringify(record.format)}`;
  }
  if (!kKnownVersions.includes(record.version)) {
    return `${kTraceFormat} version ${JSON.stringify(record.version)} is not one this viewer ` +
        `knows (it reads version ${kKnownVersions.join(', ')}); open it with the talon that wrote it`;
  }
  if (!Array.isArray(record.nodes) || record.nodes.length === 0) {
    return 'the header lists no nodes';
  }
  return null;
}

function tickProblem(record) {
  if (!Number.isInteger(record.tick)) return 'a tick record without an integer "tick"';
  if (typeof record.t !== 'number') return 'a tick record without a numeric "t"';
  if (!Array.isArray(record.ticked)) return 'a tick record without a "ticked" list';
  if (!Array.isArray(record.changes)) return 'a tick record without a "changes" list';
  for (const change of record.changes) {
    if (!Array.isArray(change) || change.length < 3 || !isStatus(change[1]) ||
        !isStatus(change[2])) {
      return `a status change that is not [uid, from, to]: ${JSON.stringify(change)}`;
    }
  }
  return null;
}

function makeRun(header) {
  const nodes = new Map();
  for (const node of header.nodes) {
    nodes.set(node.uid, { ...node, children: node.children ?? [], parent: null, depth: 0 });
  }
  for (const node of nodes.values()) {
    for (const child of node.children) {
      if (nodes.has(child)) nodes.get(child).parent = node.uid;
    }
  }
  const root = header.nodes.find((node) => nodes.get(node.uid).parent === null);
  const run = {
    uav: uavOf(header),
    header,
    nodes,
    rootUid: root.uid,
    ticks: [],
    errors: [],
  };
  setDepths(run, run.rootUid, 0);
  return run;
}

function setDepths(run, uid, depth) {
  const node = run.nodes.get(uid);
  node.depth = depth;
  for (const child of node.children) {
    if (run.nodes.has(child)) setDepths(run, child, depth + 1);
  }
}

function emptyModel() {
  return {
    runs: new Map(),
    world: [],
    events: [],
    problems: [],
    fatal: null,
    ignoredRecords: 0,
    arena: null,
    sawHeader: false,
  };
}

// One line of the file: its text, or the record when it came already parsed.
function addLine(model, text, line) {
  if (model.fatal || (typeof text === 'string' && text.trim() === '')) return;
  let record = text;
  try {
    if (typeof text === 'string') record = JSON.parse(text);
  } catch (error) {
    if (!model.sawHeader) {
      model.fatal = `line ${line}: not a ${kTraceFormat} trace (the line is not JSON)`;
    } else {
      fail(model.problems, line, `not JSON (${error.message})`);
    }
    return;
  }
  if (record === null || typeof record !== 'object' || Array.isArray(record)) {
    fail(model.problems, line, 'not a JSON object');
    return;
  }
  if (!model.sawHeader && record.type !== 'header') {
    model.fatal = `line ${line}: not a ${kTraceFormat} trace (it must start with a header ` +
        `record, this line has type ${JSON.stringify(record.type)})`;
    return;
  }
  addRecord(model, record, line);
  if (record.type === 'header') model.sawHeader = true;
}

function finish(model) {
  if (!model.fatal && !model.sawHeader) model.fatal = 'the trace is empty';
  if (!model.fatal) model.world.sort((a, b) => a.t - b.t);
  return model;
}

/// Parses the lines of a trace file. Never throws: `fatal` says why nothing can be shown
/// (not a trace, unknown version), `problems` lists damaged lines that were skipped.
/// A line may come already parsed (an object).
export function parseTrace(lines) {
  const model = emptyModel();
  lines.forEach((text, index) => addLine(model, text, index + 1));
  return finish(model);
}

/// The model of the trace `talon view` embeds column-wise (trace_columns.hpp): the same as
/// parseTrace gives for the file's lines. The lines the page must check come as they were;
/// the ticks and world records that passed those checks come as columns, and a UAV's ticks
/// are decoded when first asked for, so opening a trace of several UAVs decodes one.
export function parseEmbedded(data) {
  const model = emptyModel();
  const strings = data.strings ?? [];
  for (const [line, text] of data.raw ?? []) addLine(model, text, line);
  if (model.fatal) return finish(model);
  for (const { uav, ticks } of data.runs ?? []) {
    const run = model.runs.get(uav);
    if (!run) continue;
    Object.defineProperty(run, 'ticks', {
      configurable: true,
      get() {
        const decoded = decodeRecords(ticks, strings);
        for (const tick of decoded) tick.bb ??= {};
        Object.defineProperty(run, 'ticks', { value: decoded, writable: true });
        return decoded;
      },
    });
  }
  // A loop, not push(...): a long mission has more snapshots than a call takes arguments.
  // Snapshots are decoded field by field as the map reads them (lazyRecords).
  if (data.world) for (const world of lazyRecords(data.world, strings)) model.world.push(world);
  return finish(model);
}

// A column of records: an object column, which says how many rows it has.
function decodeRecords(column, strings) {
  return decodeColumn(column, column.n ?? 0, strings);
}

function addRecord(model, record, line) {
  switch (record.type) {
    case 'header': {
      const problem = headerProblem(record);
      if (problem) {
        model.fatal = `line ${line}: ${problem}`;
        return;
      }
      if (model.runs.has(uavOf(record))) {
        fail(model.problems, line, `a second header for UAV ${uavOf(record)}`);
        return;
      }
      model.runs.set(uavOf(record), makeRun(record));
      model.arena ??= record.run?.arena ?? null;
      return;
    }
    case 'tick': {
      const run = model.runs.get(uavOf(record));
      const problem = run ? tickProblem(record) : `a tick for UAV ${uavOf(record)}, which has no header`;
      if (problem) {
        fail(model.problems, line, problem);
        return;
      }
      record.bb ??= {};
      run.ticks.push(record);
      return;
    }
    case 'error': {
      const run = model.runs.get(uavOf(record));
      if (run) run.errors.push(record);
      return;
    }
    case 'world':
      if (typeof record.t !== 'number') {
        fail(model.problems, line, 'a world record without a numeric "t"');
        return;
      }
      model.world.push(record);
      return;
    case 'event':
      model.events.push(record);
      return;
    default:
      // Newer writers may add record types; a viewer that knows them not still works.
      model.ignoredRecords += 1;
  }
}

// Runs are indexed when first asked about, so opening a trace of several UAVs costs one.
function indexed(run) {
  if (!run.history) indexRun(run);
  return run;
}

// Per node: the ticks in which it changed, what it showed in that tick (its last non-IDLE
// status, since finished nodes reset to IDLE before the tick ends) and where it ended.
// Per blackboard key: the ticks it was written in and the values. Both for binary search.
function indexRun(run) {
  run.history = new Map();
  for (const uid of run.nodes.keys()) run.history.set(uid, { at: [], shown: [], end: [] });
  run.blackboard = new Map();
  run.ticks.forEach((tick, k) => {
    const shownThisTick = new Map();
    for (const [uid, , to] of tick.changes) {
      const history = run.history.get(uid);
      if (!history) continue;
      if (history.at[history.at.length - 1] !== k) {
        history.at.push(k);
        history.shown.push('IDLE');
        history.end.push(to);
      }
      const last = history.at.length - 1;
      history.end[last] = to;
      if (to !== 'IDLE') shownThisTick.set(uid, to);
      history.shown[last] = shownThisTick.get(uid) ?? 'IDLE';
    }
    for (const [key, value] of Object.entries(tick.bb)) {
      if (!run.blackboard.has(key)) run.blackboard.set(key, { at: [], values: [] });
      const entry = run.blackboard.get(key);
      entry.at.push(k);
      entry.values.push(value);
    }
  });
}

/// The last index i with sorted[i] <= value, or -1.
export function lastAtOrBefore(sorted, value, key = (x) => x) {
  let low = 0;
  let high = sorted.length - 1;
  let found = -1;
  while (low <= high) {
    const middle = (low + high) >> 1;
    if (key(sorted[middle]) <= value) {
      found = middle;
      low = middle + 1;
    } else {
      high = middle - 1;
    }
  }
  return found;
}

/// What node `uid` showed at tick index k: the status it reached during that tick, or the
/// one it kept from before when it did not change.
export function statusAt(run, uid, k) {
  indexed(run);
  const history = run.history.get(uid);
  if (!history) return 'IDLE';
  const i = lastAtOrBefore(history.at, k);
  if (i < 0) return 'IDLE';
  return history.at[i] === k ? history.shown[i] : history.end[i];
}

export function statusesAt(run, k) {
  const statuses = new Map();
  for (const uid of run.nodes.keys()) statuses.set(uid, statusAt(run, uid, k));
  return statuses;
}

export function tickedAt(run, k) {
  return new Set(run.ticks[k]?.ticked ?? []);
}

/// The first tick index after k in which node `uid` changes to `status` (any status when
/// null), or -1 when it never does again.
export function nextChange(run, uid, k, status = null) {
  indexed(run);
  const history = run.history.get(uid);
  if (!history) return -1;
  for (let i = lastAtOrBefore(history.at, k) + 1; i < history.at.length; ++i) {
    const tick = run.ticks[history.at[i]];
    const changed = tick.changes.some(
        ([changedUid, , to]) => changedUid === uid && (status === null || to === status));
    if (changed) return history.at[i];
  }
  return -1;
}

/// The tick index shown at mission time t: the last tick at or before it (0 before the first).
export function tickIndexAtTime(run, t) {
  return Math.max(0, lastAtOrBefore(run.ticks, t, (tick) => tick.t));
}

/// Every blackboard entry's value as of the end of tick index k.
export function blackboardAt(run, k) {
  indexed(run);
  const values = {};
  for (const [key, entry] of run.blackboard) {
    const i = lastAtOrBefore(entry.at, k);
    if (i >= 0) values[key] = { value: entry.values[i], writtenNow: entry.at[i] === k };
  }
  return values;
}

export function isReactive(run, uid) {
  const parent = run.nodes.get(run.nodes.get(uid)?.parent);
  return parent !== undefined && kReactiveTypes.has(parent.type);
}

function reactiveChildren(run) {
  return new Set([...run.nodes.keys()].filter((uid) => isReactive(run, uid)));
}

/// Every status change in order. `flicker` marks IDLE<->SUCCESS changes of a node that a
/// reactive parent re-ticks, once it has already shown SUCCESS on its previous tick: the
/// first success stays in the log, the repeats do not.
export function changeLog(run) {
  const log = [];
  const lastShown = new Map();
  const reactive = reactiveChildren(run);
  run.ticks.forEach((tick, k) => {
    const shownNow = new Map();
    for (const [uid, from, to, reason] of tick.changes) {
      const idleSuccess = (from === 'IDLE' && to === 'SUCCESS') ||
          (from === 'SUCCESS' && to === 'IDLE');
      const flicker = idleSuccess && reactive.has(uid) && lastShown.get(uid) === 'SUCCESS';
      log.push({ k, tick: tick.tick, t: tick.t, uid, from, to, reason: reason ?? null, flicker });
      if (to !== 'IDLE') shownNow.set(uid, to);
    }
    for (const uid of tick.ticked) {
      if (reactive.has(uid)) lastShown.set(uid, shownNow.get(uid) ?? statusAt(run, uid, k));
    }
  });
  return log;
}

/// Per node: ticks it was visited in, changes to SUCCESS and to FAILURE, seconds spent
/// RUNNING (a span still open at the end is closed at the last tick), and never ticked.
export function nodeStatistics(run) {
  const stats = new Map();
  for (const uid of run.nodes.keys()) {
    stats.set(uid, { uid, ticks: 0, successes: 0, failures: 0, running_s: 0, neverTicked: true });
  }
  const runningSince = new Map();
  for (const tick of run.ticks) {
    for (const uid of tick.ticked) {
      const entry = stats.get(uid);
      if (!entry) continue;
      entry.ticks += 1;
      entry.neverTicked = false;
    }
    for (const [uid, from, to] of tick.changes) {
      const entry = stats.get(uid);
      if (!entry) continue;
      if (to === 'SUCCESS') entry.successes += 1;
      if (to === 'FAILURE') entry.failures += 1;
      if (to === 'RUNNING') runningSince.set(uid, tick.t);
      if (from === 'RUNNING' && runningSince.has(uid)) {
        entry.running_s += tick.t - runningSince.get(uid);
        runningSince.delete(uid);
      }
    }
  }
  const end_s = run.ticks.length ? run.ticks[run.ticks.length - 1].t : 0;
  for (const [uid, since_s] of runningSince) stats.get(uid).running_s += end_s - since_s;
  return stats;
}

/// The index of the last world snapshot at or before mission time t, or -1.
export function worldIndexAt(model, t) {
  return lastAtOrBefore(model.world, t, (record) => record.t);
}

/// Each UAV's true positions [x, y] over world snapshots 0..last, for drawing its path.
export function uavPaths(model, last) {
  const paths = new Map();
  for (let i = 0; i <= last && i < model.world.length; ++i) {
    for (const uav of model.world[i].uavs ?? []) {
      if (!Array.isArray(uav.p)) continue;
      if (!paths.has(uavOf(uav))) paths.set(uavOf(uav), []);
      paths.get(uavOf(uav)).push([uav.p[0], uav.p[1]]);
    }
  }
  return paths;
}

/// The rectangle [minX, minY, maxX, maxY] the map must show: the arena, else every point seen.
export function mapBounds(model) {
  const points = [];
  if (Array.isArray(model.arena?.polygon)) points.push(...model.arena.polygon);
  if (points.length === 0) {
    for (const world of model.world) {
      for (const item of [...(world.uavs ?? []), ...(world.balloons ?? [])]) {
        if (Array.isArray(item.p)) points.push(item.p);
      }
    }
  }
  if (points.length === 0) return null;
  // A loop, not Math.min(...xs): a long mission has more points than a call takes arguments.
  const bounds = [Infinity, Infinity, -Infinity, -Infinity];
  for (const [x, y] of points) {
    bounds[0] = Math.min(bounds[0], x);
    bounds[1] = Math.min(bounds[1], y);
    bounds[2] = Math.max(bounds[2], x);
    bounds[3] = Math.max(bounds[3], y);
  }
  return bounds;
}

/// The events (pops, crashes, ...) up to mission time t.
export function eventsUpTo(model, t) {
  return model.events.filter((event) => typeof event.t === 'number' && event.t <= t);
}

/// "SearchArea 'search'" as the terminal view prints it.
export function nodeLabel(node) {
  return node.name && node.name !== node.type ? `${node.type} '${node.name}'` : node.type;
}
