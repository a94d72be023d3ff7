// The trace viewer's DOM: reads the embedded trace, draws the tree, the map, the panels and
// keeps them on the selected tick. `talon view` inlines trace_columns.mjs, trace_model.mjs,
// frame_model.mjs and camera_panel.mjs ahead of this file in one script, so their functions
// (parseEmbedded, statusAt, drawFrame, ...) are in scope here.

const kSvg = 'http://www.w3.org/2000/svg';
const kRowHeight_px = 22;
const kIndent_px = 22;
const kLogWindow = 120;
const kUavColours = ['#1565c0', '#6a1b9a', '#ef6c00', '#00838f', '#2e7d32'];

const state = {
  model: null,
  run: null,
  k: 0,
  selectedUid: null,
  collapsed: new Set(),
  playing: false,
  log: [],
  stats: null,
  nodeElements: new Map(),
  frames: null,
  frameImages: new Map(),
  shownFrame: null,
};

const $ = (id) => document.getElementById(id);

function element(tag, attributes = {}, text = null, namespace = null) {
  const made = namespace ? document.createElementNS(namespace, tag) : document.createElement(tag);
  for (const [name, value] of Object.entries(attributes)) made.setAttribute(name, value);
  if (text !== null) made.textContent = text;
  return made;
}

function showMessage(text, warning) {
  const message = $('message');
  message.textContent = text;
  message.className = warning ? 'warning' : '';
  message.hidden = false;
}

function start() {
  let data;
  try {
    data = JSON.parse($('trace-data').textContent);
  } catch (error) {
    showMessage(`The embedded trace data is damaged: ${error.message}`);
    return;
  }
  // Column-wise from `talon view`; a page of older talons embedded the lines as they were.
  const model = data.encoding === 'talon-columns' ? parseEmbedded(data)
      : parseTrace(Array.isArray(data.lines) ? data.lines : []);
  document.title = `Talon trace: ${data.source ?? ''}`;
  if (model.fatal) {
    showMessage(`Cannot show this trace (${data.source ?? 'embedded data'}): ${model.fatal}`);
    return;
  }
  if (model.problems.length) {
    const shown = model.problems.slice(0, 8).map((p) => `line ${p.line}: ${p.message}`);
    if (model.problems.length > shown.length) shown.push(`... ${model.problems.length - 8} more`);
    showMessage(`${model.problems.length} damaged line(s) of ${data.source ?? 'the trace'} were ` +
        `skipped; the rest is shown.\n${shown.join('\n')}`, true);
  }
  state.model = model;
  state.frames = readFrames();
  const select = $('uav-select');
  for (const uav of [...model.runs.keys()].sort((a, b) => a - b)) {
    select.append(element('option', { value: uav }, `${uav}`));
  }
  $('uav-choice').hidden = model.runs.size < 2;
  $('viewer').hidden = false;
  wireControls();
  chooseRun(Number(select.value));
}

function chooseRun(uav) {
  const previous_t = state.run?.ticks[state.k]?.t ?? 0;
  state.run = state.model.runs.get(uav);
  state.collapsed = new Set();
  state.selectedUid = null;
  const header = state.run.header;
  const scenario = header.run?.scenario ? `, scenario ${header.run.scenario}` : '';
  $('run-info').textContent = `${header.tree?.main_tree_id ?? ''} (${header.tree?.file ?? ''})` +
      `${scenario}, ${state.run.ticks.length} ticks, talon ${header.talon_version ?? '?'}`;
  const slider = $('tick-slider');
  slider.max = Math.max(0, state.run.ticks.length - 1);
  state.log = [];
  drawTree();
  selectTick(tickIndexAtTime(state.run, previous_t));
  // The log and the statistics read every tick: after the first paint, so the tree shows first
  // (a timeout alone runs before the frame is drawn; one set from the frame runs after it).
  requestAnimationFrame(() => setTimeout(() => {
    state.stats = nodeStatistics(state.run);
    rebuildLog();
    drawStatistics();
    drawLog();
    drawNodeDetails();
  }, 0));
}

function rebuildLog() {
  const all = changeLog(state.run);
  state.log = $('show-flicker').checked ? all : all.filter((entry) => !entry.flicker);
}

function wireControls() {
  $('uav-select').addEventListener('change', (event) => chooseRun(Number(event.target.value)));
  $('tick-slider').addEventListener('input', (event) => selectTick(Number(event.target.value)));
  $('step-back').addEventListener('click', () => selectTick(state.k - 1));
  $('step-forward').addEventListener('click', () => selectTick(state.k + 1));
  $('play').addEventListener('click', togglePlay);
  $('next-change').addEventListener('click', jumpToNextChange);
  $('show-flicker').addEventListener('change', () => {
    rebuildLog();
    drawLog();
  });
  document.addEventListener('keydown', (event) => {
    if (event.target.tagName === 'SELECT' || event.target.tagName === 'INPUT') return;
    if (event.key === 'ArrowLeft') selectTick(state.k - 1);
    if (event.key === 'ArrowRight') selectTick(state.k + 1);
    if (event.key === ' ') {
      event.preventDefault();
      togglePlay();
    }
  });
}

function selectTick(k) {
  const last = state.run.ticks.length - 1;
  state.k = Math.min(Math.max(0, k), Math.max(0, last));
  $('tick-slider').value = state.k;
  const tick = state.run.ticks[state.k];
  $('tick-label').textContent = tick
    ? `tick ${tick.tick}  t=${tick.t.toFixed(2)} s  root ${tick.root ?? ''}`
    : 'no ticks in this trace';
  paintTree();
  drawFrame();
  drawMap();
  drawBlackboard();
  drawNodeDetails();
  drawLog();
}

function togglePlay() {
  state.playing = !state.playing;
  $('play').innerHTML = state.playing ? '&#10074;&#10074;' : '&#9654;';
  if (!state.playing) return;
  let previousFrame_ms = null;
  let time_s = state.run.ticks[state.k]?.t ?? 0;
  const frame = (now_ms) => {
    if (!state.playing) return;
    if (previousFrame_ms !== null) time_s += ((now_ms - previousFrame_ms) / 1000) * Number($('speed').value);
    previousFrame_ms = now_ms;
    const k = Math.max(state.k, tickIndexAtTime(state.run, time_s));
    if (k !== state.k) selectTick(k);
    if (state.k >= state.run.ticks.length - 1) {
      togglePlay();
      return;
    }
    requestAnimationFrame(frame);
  };
  requestAnimationFrame(frame);
}

function jumpToNextChange() {
  if (state.selectedUid === null) return;
  const status = $('next-status').value || null;
  const k = nextChange(state.run, state.selectedUid, state.k, status);
  const node = state.run.nodes.get(state.selectedUid);
  if (k < 0) {
    $('jump-note').textContent = `${nodeLabel(node)} does not change to ${status ?? 'anything'} after this tick`;
    return;
  }
  $('jump-note').textContent = '';
  selectTick(k);
}

function selectNode(uid) {
  state.selectedUid = uid;
  $('selected-label').textContent = nodeLabel(state.run.nodes.get(uid));
  $('next-change').disabled = false;
  $('jump-note').textContent = '';
  for (const [elementUid, group] of state.nodeElements) {
    group.classList.toggle('selected', elementUid === uid);
  }
  drawNodeDetails();
}

// ---- the tree -------------------------------------------------------------------------

function visibleRows() {
  const rows = [];
  const visit = (uid) => {
    const node = state.run.nodes.get(uid);
    if (!node) return;
    rows.push(node);
    if (!state.collapsed.has(uid)) node.children.forEach(visit);
  };
  visit(state.run.rootUid);
  return rows;
}

function drawTree() {
  const svg = $('tree');
  svg.replaceChildren();
  state.nodeElements = new Map();
  const rows = visibleRows();
  const rowOf = new Map(rows.map((node, row) => [node.uid, row]));
  let width_px = 0;
  rows.forEach((node, row) => {
    const x = 8 + node.depth * kIndent_px;
    const y = 4 + row * kRowHeight_px;
    const parentRow = rowOf.get(node.parent);
    if (parentRow !== undefined) {
      const parentX = 8 + (node.depth - 1) * kIndent_px + 8;
      const parentY = 4 + parentRow * kRowHeight_px + kRowHeight_px - 4;
      svg.append(element('path', {
        class: 'edge',
        d: `M${parentX},${parentY} V${y + kRowHeight_px / 2 - 2} H${x}`,
      }, null, kSvg));
    }
    const hidden = state.collapsed.has(node.uid) ? ` (+${countBelow(node)} folded)` : '';
    const label = `${nodeLabel(node)}${hidden}`;
    const boxWidth_px = 34 + label.length * 7;
    width_px = Math.max(width_px, x + boxWidth_px + 10);
    const group = element('g', { class: 'node', 'data-uid': node.uid }, null, kSvg);
    group.append(element('rect', { x, y, width: boxWidth_px, height: kRowHeight_px - 4, rx: 4 }, null, kSvg));
    if (node.children.length) {
      const fold = element('text', { class: 'fold', x: x + 4, y: y + 9 },
          state.collapsed.has(node.uid) ? '\u25b8' : '\u25be', kSvg);
      fold.addEventListener('click', (event) => {
        event.stopPropagation();
        toggleFold(node.uid);
      });
      group.append(fold);
    }
    group.append(element('circle', { class: 'ticked-mark', cx: x + boxWidth_px - 8, cy: y + 9, r: 4 }, null, kSvg));
    const text = element('text', { x: x + 16, y: y + 9 }, label, kSvg);
    text.append(element('title', {}, `${node.path} (uid ${node.uid}, ${node.kind})`, kSvg));
    group.append(text);
    group.addEventListener('click', () => selectNode(node.uid));
    svg.append(group);
    state.nodeElements.set(node.uid, group);
  });
  svg.setAttribute('width', width_px);
  svg.setAttribute('height', 8 + rows.length * kRowHeight_px);
  if (state.selectedUid !== null) selectNode(state.selectedUid);
}

function countBelow(node) {
  return node.children.reduce((sum, uid) => sum + 1 + countBelow(state.run.nodes.get(uid)), 0);
}

function toggleFold(uid) {
  if (state.collapsed.has(uid)) state.collapsed.delete(uid);
  else state.collapsed.add(uid);
  drawTree();
  paintTree();
}

// Only classes change from tick to tick, so scrubbing touches no layout.
function paintTree() {
  const ticked = tickedAt(state.run, state.k);
  for (const [uid, group] of state.nodeElements) {
    const status = statusAt(state.run, uid, state.k);
    group.setAttribute('data-status', status);
    group.setAttribute('class', `node status-${status}${ticked.has(uid) ? ' ticked' : ''}` +
        `${uid === state.selectedUid ? ' selected' : ''}`);
  }
}

// ---- the panels -----------------------------------------------------------------------

function drawNodeDetails() {
  const details = $('node-details');
  if (state.selectedUid === null) {
    details.textContent = 'none (click a node in the tree)';
    return;
  }
  const node = state.run.nodes.get(state.selectedUid);
  const stats = state.stats?.get(node.uid);
  const bb = blackboardAt(state.run, state.k);
  const table = element('table');
  const addRow = (name, value) => {
    const row = element('tr');
    row.append(element('th', {}, name), element('td', {}, value));
    table.append(row);
  };
  addRow('node', `${nodeLabel(node)}, uid ${node.uid}, ${node.kind}`);
  addRow('path', node.path);
  addRow('status', statusAt(state.run, node.uid, state.k));
  for (const [port, text] of Object.entries(node.ports ?? {})) {
    const key = /^\{(.+)\}$/.exec(text)?.[1];
    const value = key !== undefined && bb[key] ? ` = ${JSON.stringify(bb[key].value)}` : '';
    addRow(`port ${port}`, `${text}${value}`);
  }
  if (stats) addRow('ticked', `${stats.ticks} ticks, ${stats.successes} successes, ${stats.failures} failures, ` +
      `${stats.running_s.toFixed(2)} s running`);
  details.replaceChildren(table);
}

function drawBlackboard() {
  const table = $('blackboard');
  table.replaceChildren();
  const entries = Object.entries(blackboardAt(state.run, state.k)).sort(([a], [b]) => a.localeCompare(b));
  if (entries.length === 0) table.append(element('tr', {}, 'nothing written yet'));
  for (const [key, { value, writtenNow }] of entries) {
    const row = element('tr', { class: writtenNow ? 'written' : '' });
    row.append(element('td', {}, key), element('td', {}, JSON.stringify(value)));
    table.append(row);
  }
}

function drawLog() {
  const table = $('change-log');
  table.replaceChildren();
  const head = element('tr');
  for (const title of ['tick', 't (s)', 'node', 'from', 'to', 'reason']) head.append(element('th', {}, title));
  table.append(head);
  const at = lastAtOrBefore(state.log, state.k, (entry) => entry.k);
  const first = Math.max(0, at - kLogWindow / 2);
  for (const entry of state.log.slice(first, first + kLogWindow)) {
    const row = element('tr', { class: `clickable${entry.k === state.k ? ' current' : ''}` });
    const node = state.run.nodes.get(entry.uid);
    row.append(element('td', {}, entry.tick), element('td', {}, entry.t.toFixed(2)),
        element('td', {}, node ? nodeLabel(node) : `uid ${entry.uid}`), element('td', {}, entry.from),
        element('td', { class: `status-${entry.to}-text` }, entry.to), element('td', {}, entry.reason ?? ''));
    row.addEventListener('click', () => {
      selectNode(entry.uid);
      selectTick(entry.k);
    });
    table.append(row);
  }
}

function drawStatistics() {
  const table = $('stats');
  table.replaceChildren();
  const head = element('tr');
  for (const title of ['uid', 'node', 'ticks', 'successes', 'failures', 'running (s)']) {
    head.append(element('th', {}, title));
  }
  table.append(head);
  let ticked = 0;
  for (const node of state.run.nodes.values()) {
    const stats = state.stats.get(node.uid);
    if (!stats.neverTicked) ++ticked;
    const row = element('tr', { class: `clickable${stats.neverTicked ? ' never-ticked' : ''}`, 'data-uid': node.uid });
    row.append(element('td', {}, node.uid), element('td', {}, nodeLabel(node)),
        element('td', {}, stats.neverTicked ? 'never' : stats.ticks), element('td', {}, stats.successes),
        element('td', {}, stats.failures), element('td', {}, stats.running_s.toFixed(2)));
    row.addEventListener('click', () => selectNode(node.uid));
    table.append(row);
  }
  const total = state.run.nodes.size;
  $('coverage').textContent = `coverage: ${ticked} of ${total} nodes ticked ` +
      `(${Math.round((100 * ticked) / total)}%); never ticked in red`;
}

// ---- the map --------------------------------------------------------------------------

function drawMap() {
  const canvas = $('map');
  const context = canvas.getContext('2d');
  context.clearRect(0, 0, canvas.width, canvas.height);
  const model = state.model;
  const t = state.run.ticks[state.k]?.t ?? 0;
  const bounds = mapBounds(model);
  const index = worldIndexAt(model, t);
  $('map-time').textContent = index >= 0 ? `world at t=${model.world[index].t.toFixed(2)} s` : '';
  if (!bounds) {
    $('map-note').textContent = 'This trace has no world records (a dry run has none): no map.';
    return;
  }
  const margin_px = 14;
  const scale = Math.min((canvas.width - 2 * margin_px) / Math.max(1e-6, bounds[2] - bounds[0]),
      (canvas.height - 2 * margin_px) / Math.max(1e-6, bounds[3] - bounds[1]));
  // ENU: x east to the right, y north up.
  const toCanvas = ([x, y]) => [margin_px + (x - bounds[0]) * scale, canvas.height - margin_px - (y - bounds[1]) * scale];
  const polygon = (points, stroke, dash = []) => {
    if (!Array.isArray(points) || points.length < 2) return;
    context.beginPath();
    context.setLineDash(dash);
    points.map(toCanvas).forEach(([x, y], i) => (i ? context.lineTo(x, y) : context.moveTo(x, y)));
    context.closePath();
    context.strokeStyle = stroke;
    context.stroke();
    context.setLineDash([]);
  };
  polygon(model.arena?.polygon, '#333');
  const world = index >= 0 ? model.world[index] : null;
  const colourOf = (uav) => kUavColours[uav % kUavColours.length];
  for (const area of world?.search_areas ?? []) polygon(area.polygon, colourOf(area.uav ?? 0), [6, 4]);
  for (const [uav, path] of uavPaths(model, index)) {
    context.beginPath();
    path.map(toCanvas).forEach(([x, y], i) => (i ? context.lineTo(x, y) : context.moveTo(x, y)));
    context.strokeStyle = colourOf(uav);
    context.stroke();
  }
  const believedPopped = new Set((world?.beliefs ?? []).filter((b) => b.popped).map((b) => b.id));
  for (const balloon of world?.balloons ?? []) drawBalloon(context, toCanvas(balloon.p), balloon, believedPopped.has(balloon.id));
  for (const belief of world?.beliefs ?? []) {
    const [x, y] = toCanvas(belief.p);
    context.beginPath();
    context.setLineDash([2, 2]);
    context.arc(x, y, Math.max(4, (belief.sigma_m ?? 0.3) * scale), 0, 2 * Math.PI);
    context.strokeStyle = colourOf(belief.uav ?? 0);
    context.stroke();
    context.setLineDash([]);
  }
  for (const detection of world?.detections ?? []) {
    const [x, y] = toCanvas(detection.p);
    context.strokeStyle = detection.confirmed ? '#000' : '#999';
    context.beginPath();
    context.moveTo(x - 4, y - 4); context.lineTo(x + 4, y + 4);
    context.moveTo(x + 4, y - 4); context.lineTo(x - 4, y + 4);
    context.stroke();
  }
  for (const target of world?.targets ?? []) {
    const belief = (world.beliefs ?? []).find((b) => b.id === target.id && (b.uav ?? 0) === (target.uav ?? 0)) ??
        (world.balloons ?? []).find((b) => b.id === target.id);
    if (!belief) continue;
    const [x, y] = toCanvas(belief.p);
    context.strokeStyle = colourOf(target.uav ?? 0);
    context.lineWidth = 2;
    context.beginPath();
    context.arc(x, y, 11, 0, 2 * Math.PI);
    context.stroke();
    context.lineWidth = 1;
  }
  const camera = world?.uavs?.find((uav) => (uav.uav ?? 0) === state.run.uav);
  if (camera && state.shownFrame) drawCameraWedge(context, toCanvas, camera, colourOf(state.run.uav));
  for (const uav of world?.uavs ?? []) drawUav(context, toCanvas(uav.p), uav, colourOf(uav.uav ?? 0));
  const events = eventsUpTo(model, t);
  const last = events[events.length - 1];
  $('map-note').textContent = `UAV paths to t=${t.toFixed(2)} s; balloons: filled intact, grey popped, ` +
      `ringed when believed popped; dashed circles: beliefs; x: detections; thick ring: target` +
      `${state.shownFrame ? '; shaded: the camera\'s view (10 m)' : ''}.` +
      (last ? ` Last event: ${last.kind} at ${last.t.toFixed(2)} s${last.text ? ` (${last.text})` : ''}.` : '');
}

function drawBalloon(context, [x, y], balloon, believedPopped) {
  context.beginPath();
  context.arc(x, y, 5, 0, 2 * Math.PI);
  context.fillStyle = balloon.popped ? '#9e9e9e' : (balloon.colour ?? 'red');
  context.fill();
  if (believedPopped) {
    context.strokeStyle = '#000';
    context.beginPath();
    context.arc(x, y, 8, 0, 2 * Math.PI);
    context.stroke();
  }
}

function drawUav(context, [x, y], uav, colour) {
  const yaw = uav.yaw ?? 0;
  context.save();
  context.translate(x, y);
  context.rotate(-yaw);  // canvas y points down, so a counter-clockwise yaw turns the other way
  context.beginPath();
  context.moveTo(9, 0); context.lineTo(-6, 5); context.lineTo(-6, -5); context.closePath();
  context.fillStyle = uav.state === 'crashed' ? '#000' : colour;
  context.fill();
  context.restore();
}

start();
