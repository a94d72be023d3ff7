// Decoding of the column-wise trace that `talon view` embeds (the encoding is described in
// tools/viewer/trace_columns.hpp): flat arrays parse many times faster than one object per
// record, and the records come back exactly as they were written. A column is read through
// a view, value i on demand, so a record can be built when it is first looked at.

/// The `n` values a column holds; `strings` is the embedded string table.
export function decodeColumn(column, n, strings) {
  const get = columnView(column, n, strings);
  return Array.from({ length: n }, (_, i) => get(i));
}

/// The `column.n` records of an object column, each field other than a scalar one decoded
/// when first read (then kept): the world snapshots a map never shows cost nothing.
export function lazyRecords(column, strings) {
  const n = column.n ?? 0;
  const proto = {};
  const records = Array.from({ length: n }, (_, row) => {
    const record = Object.create(proto);
    rowOf.set(record, row);
    return record;
  });
  for (const [name, field, presence] of column.f) {
    const index = presenceIndex(presence, n);
    const get = fieldView(field, index, n, strings);
    const at = (row) => (index ? index.of[row] : row);
    if (kScalarKinds.has(field.k)) {
      records.forEach((record, row) => { if (at(row) >= 0) record[name] = get(at(row)); });
      continue;
    }
    Object.defineProperty(proto, name, {
      enumerable: true,
      get() {
        const row = at(rowOf.get(this));
        const value = row < 0 ? undefined : get(row);
        Object.defineProperty(this, name, { value, writable: true, enumerable: true, configurable: true });
        return value;
      },
    });
  }
  return records;
}

const kScalarKinds = new Set(['c', 'n', 's', 'b']);
// A lazy record's row, kept off the record so that it has only the trace's fields.
const rowOf = new WeakMap();

// Where each row's value of a field is in the field's column (-1: the row lacks the field), and
// how many values the column holds. A value equal to the one before it is stored once.
function presenceIndex(presence, n) {
  if (!presence) return null;
  const of = new Int32Array(n);
  let count = 0;
  if (presence.has) {
    of.fill(-1);
    for (const row of presence.has) of[row] = count++;
  } else {
    for (const row of presence.miss ?? []) of[row] = -1;
    for (let row = 0; row < n; ++row) if (of[row] === 0) of[row] = count++;
  }
  if (presence.same || presence.fresh) {
    const repeats = new Uint8Array(count).fill(presence.fresh ? 1 : 0);
    for (const j of presence.same ?? []) repeats[j] = 1;
    for (const j of presence.fresh ?? []) repeats[j] = 0;
    const stored = new Int32Array(count);
    let kept = 0;
    for (let j = 0; j < count; ++j) stored[j] = repeats[j] && j > 0 ? stored[j - 1] : kept++;
    for (let row = 0; row < n; ++row) if (of[row] >= 0) of[row] = stored[of[row]];
    count = kept;
  }
  return { of, count };
}

// A field's view that gives a repeated value as the same object, built once: rows are mostly
// read in order, and the page never changes a record.
function fieldView(field, index, n, strings) {
  const get = columnView(field, index ? index.count : n, strings);
  let last = -1;
  let value;
  return (i) => {
    if (i !== last) {
      last = i;
      value = get(i);
    }
    return value;
  };
}

// Where each of `n` arrays starts among the concatenated elements; the last entry is their total.
function offsetsOf(column, n) {
  const offsets = new Int32Array(n + 1);
  for (let i = 0; i < n; ++i) offsets[i + 1] = offsets[i] + (column.len ? column.len[i] : column.w);
  return offsets;
}

/// A function giving value i of a column of `n` values.
export function columnView(column, n, strings) {
  switch (column.k) {
    case 'c':
      return () => column.v;
    case 'n':
    case 'j':
      return (i) => column.v[i];
    case 's':
      return (i) => strings[column.v[i]];
    case 'b':
      return (i) => column.v[i] === 1;
    case 'o':
      return objectView(column, n, strings);
    case 'l': {
      const offsets = offsetsOf(column, n);
      const element = columnView(column.e, offsets[n], strings);
      return (i) => {
        const list = [];
        for (let j = offsets[i]; j < offsets[i + 1]; ++j) list.push(element(j));
        return list;
      };
    }
    case 'p':
      return tupleView(column, n, strings);
    default:
      throw new Error(`unknown column kind ${JSON.stringify(column.k)}`);
  }
}

function objectView(column, n, strings) {
  const fields = column.f.map(([name, field, presence]) => {
    const index = presenceIndex(presence, n);
    return { name, index, get: fieldView(field, index, n, strings) };
  });
  return (i) => {
    const object = {};
    for (const { name, index, get } of fields) {
      const at = index ? index.of[i] : i;
      if (at >= 0) object[name] = get(at);
    }
    return object;
  };
}

// Position k of the tuples holds one value per tuple longer than k, in order.
function tupleView(column, n, strings) {
  const lengths = column.len ?? new Array(n).fill(column.w);
  const positions = column.at.map((position, k) => {
    const of = new Int32Array(n).fill(-1);
    let count = 0;
    for (let i = 0; i < n; ++i) if (lengths[i] > k) of[i] = count++;
    return { of, get: columnView(position, count, strings) };
  });
  return (i) => {
    const tuple = new Array(lengths[i]);
    for (let k = 0; k < lengths[i]; ++k) tuple[k] = positions[k].get(positions[k].of[i]);
    return tuple;
  };
}
