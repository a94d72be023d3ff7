// The page's logic (tools/viewer/trace_model.mjs, frame_model.mjs) on the hand-made fixtures.
//   node --test tests/viewer/
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';

import {
  blackboardAt, changeLog, mapBounds, nextChange, nodeStatistics, parseTrace, statusAt,
  tickIndexAtTime, tickedAt, uavPaths, worldIndexAt,
} from '../../tools/viewer/trace_model.mjs';
import {
  frameModel, frameOverlay, kTargetColour, nearestFrameIndex, targetTrack,
} from '../../tools/viewer/frame_model.mjs';

const fixture = (name) =>
  readFileSync(new URL(`fixtures/${name}`, import.meta.url), 'utf8').split('\n');

test('a two-UAV mission: one run per header, world snapshots, events; unknown types ignored', () => {
  const model = parseTrace(fixture('two_uav_mission.jsonl'));
  assert.equal(model.fatal, null);
  assert.deepEqual(model.problems, []);
  assert.deepEqual([...model.runs.keys()], [0, 1]);
  assert.equal(model.runs.get(0).ticks.length, 5);
  assert.equal(model.runs.get(1).ticks.length, 3);
  assert.equal(model.world.length, 3);
  assert.equal(model.events[0].kind, 'pop');
  assert.equal(model.ignoredRecords, 1);  // the "weather" record
  assert.equal(model.runs.get(0).errors.length, 1);
  assert.deepEqual(mapBounds(model), [0, 0, 100, 40]);
});

test('status at a tick: what the node reached during it, else where it stayed', () => {
  const run = parseTrace(fixture('two_uav_mission.jsonl')).runs.get(0);
  // tick:        1        2        3        4        5
  // hunt         RUNNING  RUNNING  RUNNING  RUNNING  SUCCESS
  // inside_fence SUCCESS  SUCCESS  SUCCESS  SUCCESS  SUCCESS (IDLE again at each tick's end)
  // approach     RUNNING  RUNNING  FAILURE  IDLE     IDLE
  // search       IDLE     IDLE     RUNNING  RUNNING  SUCCESS
  // land         IDLE throughout, never ticked
  const column = (k) => [1, 2, 4, 5, 6].map((uid) => statusAt(run, uid, k));
  assert.deepEqual(column(0), ['RUNNING', 'SUCCESS', 'RUNNING', 'IDLE', 'IDLE']);
  assert.deepEqual(column(1), ['RUNNING', 'SUCCESS', 'RUNNING', 'IDLE', 'IDLE']);
  assert.deepEqual(column(2), ['RUNNING', 'SUCCESS', 'FAILURE', 'RUNNING', 'IDLE']);
  assert.deepEqual(column(3), ['RUNNING', 'SUCCESS', 'IDLE', 'RUNNING', 'IDLE']);
  assert.deepEqual(column(4), ['SUCCESS', 'SUCCESS', 'IDLE', 'SUCCESS', 'IDLE']);
  assert.deepEqual([...tickedAt(run, 3)], [1, 2, 3, 5]);
});

test('the next change of a node to a status, or -1', () => {
  const run = parseTrace(fixture('two_uav_mission.jsonl')).runs.get(0);
  assert.equal(nextChange(run, 4, 0, 'FAILURE'), 2);
  assert.equal(nextChange(run, 4, 2, 'FAILURE'), -1);
  assert.equal(nextChange(run, 5, 0, null), 2);
  assert.equal(nextChange(run, 5, 2, 'SUCCESS'), 4);
  assert.equal(nextChange(run, 6, 0, null), -1);
});

test('mission time maps to the last tick at or before it', () => {
  const run = parseTrace(fixture('two_uav_mission.jsonl')).runs.get(0);
  assert.equal(tickIndexAtTime(run, -1), 0);
  assert.equal(tickIndexAtTime(run, 1.2), 2);
  assert.equal(tickIndexAtTime(run, 99), 4);
});

test('blackboard values as of a tick, marking those written in it', () => {
  const run = parseTrace(fixture('two_uav_mission.jsonl')).runs.get(0);
  assert.deepEqual(blackboardAt(run, 1), {
    target: { value: 1, writtenNow: false },
    speed: { value: 2.0, writtenNow: true },
  });
  assert.equal(blackboardAt(run, 3).target.value, 2);
});

test('statistics: ticks, successes, failures, seconds RUNNING, never ticked', () => {
  const stats = nodeStatistics(parseTrace(fixture('two_uav_mission.jsonl')).runs.get(0));
  assert.deepEqual(stats.get(4), { uid: 4, ticks: 3, successes: 0, failures: 1, running_s: 1.0, neverTicked: false });
  assert.deepEqual(stats.get(5), { uid: 5, ticks: 3, successes: 1, failures: 0, running_s: 1.0, neverTicked: false });
  assert.equal(stats.get(2).successes, 5);
  assert.equal(stats.get(6).neverTicked, true);
});

test('a RUNNING span still open at the end counts up to the last tick', () => {
  const stats = nodeStatistics(parseTrace(fixture('two_uav_mission.jsonl')).runs.get(1));
  assert.equal(stats.get(2).running_s, 2.0);
});

test('the flicker filter hides the repeated IDLE<->SUCCESS of a reactive child only', () => {
  const log = changeLog(parseTrace(fixture('two_uav_mission.jsonl')).runs.get(0));
  const fence = log.filter((entry) => entry.uid === 2);
  assert.equal(fence.length, 10);
  // Its first success and return to IDLE are shown; every later tick repeats them.
  assert.deepEqual(fence.map((entry) => entry.flicker),
      [false, false, true, true, true, true, true, true, true, true]);
  assert.ok(log.filter((entry) => entry.uid !== 2).every((entry) => !entry.flicker));
  const failure = log.find((entry) => entry.to === 'FAILURE');
  assert.deepEqual([failure.tick, failure.uid, failure.reason], [3, 4, 'target lost']);
});

test('world snapshots: the one at a time, and each UAV path up to it', () => {
  const model = parseTrace(fixture('two_uav_mission.jsonl'));
  assert.equal(worldIndexAt(model, 0.5), 0);
  assert.equal(worldIndexAt(model, 1.5), 1);
  assert.equal(worldIndexAt(model, -1), -1);
  assert.deepEqual(uavPaths(model, 1).get(0), [[10, 5], [20, 8]]);
});

test('a dry run has no world records and no map', () => {
  const model = parseTrace(fixture('damaged.jsonl'));
  assert.equal(model.world.length, 0);
  assert.equal(mapBounds(model), null);
});

test('damaged lines are listed with their line numbers and skipped', () => {
  const model = parseTrace(fixture('damaged.jsonl'));
  assert.equal(model.fatal, null);
  assert.deepEqual(model.problems.map((p) => p.line), [3, 4]);
  assert.match(model.problems[0].message, /not JSON/);
  assert.match(model.problems[1].message, /not \[uid, from, to\]/);
  const run = model.runs.get(0);
  assert.equal(run.ticks.length, 2);
  assert.equal(statusAt(run, 4, 1), 'FAILURE');
});

test('an unknown version is refused with a message naming it', () => {
  const model = parseTrace(fixture('unknown_version.jsonl'));
  assert.match(model.fatal, /version 2 is not one this viewer knows/);
});

test('a file that is not a trace is refused', () => {
  assert.match(parseTrace(['{"type":"tick","tick":1}']).fatal, /not a talon-trace/);
  assert.match(parseTrace(['{"type":"header","format":"other"}']).fatal, /not a talon-trace/);
  assert.match(parseTrace(['']).fatal, /empty/);
  assert.match(parseTrace(['# hello', '{"type":"header"}']).fatal, /line 1: not a talon-trace/);
});

// Kept camera frames, as frame_page_data.hpp embeds them.
const frameData = {
  file: 'trace.frames.bin', error: null, notes: [], problems: [],
  frames: [
    { t: 1.0, uav: 0, image: 'data:a', detections: [], tracks: [] },
    { t: 0.5, uav: 0, image: 'data:b', detections: [{ box: [99.5, 49.5, 40, 30], colour: 'green', score: 0.912 }],
      tracks: [{ id: 7, box: [99, 49, 41, 31], colour: 'green', score: 0.9, confirmed: true },
        { id: 8, box: [10, 10, 5, 5], colour: 'green', score: 0.5, confirmed: false }],
      target: { id: 3, track: 7 } },
    { t: 0.7, uav: 1, image: 'data:c' },
  ],
};

test('frames are per UAV, sorted by exposure time; the nearest is found either side', () => {
  const model = frameModel(frameData);
  assert.equal(model.error, null);
  const frames = model.byUav.get(0);
  assert.deepEqual(frames.map((f) => f.t), [0.5, 1.0]);
  assert.equal(model.byUav.get(1).length, 1);
  assert.equal(nearestFrameIndex(frames, 0.0), 0);
  assert.equal(nearestFrameIndex(frames, 0.74), 0);
  assert.equal(nearestFrameIndex(frames, 0.76), 1);
  assert.equal(nearestFrameIndex(frames, 9.0), 1);
  assert.equal(nearestFrameIndex([], 1.0), -1);
});

test('the overlay: detections on their pixels, tracks 2 px outside, the target magenta', () => {
  const frame = frameModel(frameData).byUav.get(0)[0];
  assert.equal(targetTrack(frame).id, 7);
  const shapes = frameOverlay(frame);
  assert.deepEqual(shapes.map((s) => s.kind), ['detection', 'target', 'track']);
  assert.deepEqual(shapes[0].box, [99.5, 49.5, 40, 30]);
  assert.equal(shapes[0].label, '0.91');
  assert.deepEqual(shapes[1].box, [97, 47, 45, 35]);
  assert.equal(shapes[1].colour, kTargetColour);
  assert.equal(shapes[1].label, 'target 3 #7');
  assert.equal(shapes[2].colour, 'rgb(160,160,160)');  // tentative
});

test('frame data that says why there are no frames, or is not frame data, gives an error', () => {
  assert.match(frameModel({ error: "cannot read the frames file 'x'", frames: [] }).error, /cannot read/);
  assert.match(frameModel('nonsense').error, /not what talon view writes/);
  assert.equal(frameModel(null).error, null);
  assert.equal(frameModel(null).byUav.size, 0);
});
