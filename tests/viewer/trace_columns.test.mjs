// The column-wise trace `talon view` embeds (tools/viewer/trace_columns.hpp), decoded by the
// page (trace_columns.mjs, parseEmbedded). fixtures/*.columns.json are talon's encodings of
// the fixtures next to them; viewer_cli_test.cpp checks that talon still writes exactly those.
//   node --test tests/viewer/
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';

import { decodeColumn, lazyRecords } from '../../tools/viewer/trace_columns.mjs';
import { parseEmbedded, parseTrace, statusAt } from '../../tools/viewer/trace_model.mjs';

const read = (name) => readFileSync(new URL(`fixtures/${name}`, import.meta.url), 'utf8');

// A record with its lazy fields read, as a plain object.
function plain(record) {
  const copy = {};
  for (const key in record) if (record[key] !== undefined) copy[key] = record[key];
  return copy;
}

// A model with every run's ticks and world record decoded, to compare two models field by field.
function settled(model) {
  const runs = [...model.runs].map(([uav, run]) => [uav, { ...run, ticks: run.ticks }]);
  return { ...model, runs, world: model.world.map(plain) };
}

for (const name of ['two_uav_mission', 'damaged']) {
  test(`${name}: the embedded columns decode to the model of the file's lines`, () => {
    const fromLines = parseTrace(read(`${name}.jsonl`).split('\n'));
    const embedded = JSON.parse(read(`${name}.columns.json`));
    assert.equal(embedded.encoding, 'talon-columns');
    assert.deepEqual(settled(parseEmbedded(embedded)), settled(fromLines));
  });
}

test("a UAV's ticks are decoded when first asked for, once", () => {
  const model = parseEmbedded(JSON.parse(read('two_uav_mission.columns.json')));
  const run = model.runs.get(1);
  assert.equal(typeof Object.getOwnPropertyDescriptor(run, 'ticks').get, 'function');
  assert.equal(statusAt(run, 2, 2), 'SUCCESS');  // search ends its run at tick 3
  assert.equal(Object.getOwnPropertyDescriptor(run, 'ticks').value.length, 3);
  assert.equal(run.ticks, run.ticks);
});

test('each kind of column', () => {
  const strings = ['IDLE', 'RUNNING'];
  assert.deepEqual(decodeColumn({ k: 'c', v: 'tick' }, 2, strings), ['tick', 'tick']);
  assert.deepEqual(decodeColumn({ k: 'n', v: [0.5, 1] }, 2, strings), [0.5, 1]);
  assert.deepEqual(decodeColumn({ k: 's', v: [1, 0] }, 2, strings), ['RUNNING', 'IDLE']);
  assert.deepEqual(decodeColumn({ k: 'b', v: [1, 0] }, 2, strings), [true, false]);
  assert.deepEqual(decodeColumn({ k: 'j', v: [null, 'x'] }, 2, strings), [null, 'x']);
  assert.deepEqual(decodeColumn({ k: 'l', w: 2, e: { k: 'n', v: [1, 2, 3, 4] } }, 2, strings),
      [[1, 2], [3, 4]]);
  assert.deepEqual(decodeColumn({ k: 'l', len: [0, 1], e: { k: 'n', v: [7] } }, 2, strings),
      [[], [7]]);
  const tuples = { k: 'p', len: [2, 3], at: [{ k: 'n', v: [4, 5] }, { k: 's', v: [0, 1] }, { k: 'c', v: 'why' }] };
  assert.deepEqual(decodeColumn(tuples, 2, strings), [[4, 'IDLE'], [5, 'RUNNING', 'why']]);
  const objects = { k: 'o', n: 3, f: [['a', { k: 'n', v: [1] }, { has: [1] }], ['b', { k: 'n', v: [2, 3] }, { miss: [0] }]] };
  assert.deepEqual(decodeColumn(objects, 3, strings), [{}, { a: 1, b: 2 }, { b: 3 }]);
  // Row 1 lacks the field; of the values of rows 0, 2, 3, the third repeats the second.
  const repeats = { k: 'o', n: 4, f: [['p', { k: 'l', w: 1, e: { k: 'n', v: [5, 6] } }, { miss: [1], same: [2] }]] };
  const decoded = decodeColumn(repeats, 4, strings);
  assert.deepEqual(decoded, [{ p: [5] }, {}, { p: [6] }, { p: [6] }]);
  assert.equal(decoded[2].p, decoded[3].p);  // one array, built once
  const fresh = { k: 'o', n: 3, f: [['q', { k: 'l', w: 1, e: { k: 'n', v: [1] } }, { fresh: [0] }]] };
  assert.deepEqual(decodeColumn(fresh, 3, strings), [{ q: [1] }, { q: [1] }, { q: [1] }]);
  assert.throws(() => decodeColumn({ k: '?' }, 1, strings), /unknown column kind/);
});

test('lazy records: scalars at once, other fields decoded when first read, absent ones absent', () => {
  const column = { k: 'o', n: 2, f: [['t', { k: 'n', v: [0, 1] }],
    ['uavs', { k: 'l', len: [1, 0], e: { k: 'o', n: 1, f: [['uav', { k: 'c', v: 2 }]] } }],
    ['note', { k: 's', v: [0] }, { has: [1] }]] };
  const [first, second] = lazyRecords(column, ['windy']);
  assert.deepEqual(Object.keys(first), ['t']);
  assert.deepEqual(first.uavs, [{ uav: 2 }]);
  assert.deepEqual(Object.keys(first), ['t', 'uavs']);
  assert.deepEqual(plain(second), { t: 1, uavs: [], note: 'windy' });
});
