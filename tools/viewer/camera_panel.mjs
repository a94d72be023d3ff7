// The viewer page's camera panel: the kept frame nearest the selected tick, the overlay drawn
// over it in SVG, the depth image, and the camera's view on the map. Inlined ahead of view.mjs,
// whose state, $, element and kSvg it uses when called (after view.mjs has run to its end).

// Decoded frames kept for scrubbing back and forth: about a minute of approach at 8 Hz.
const kFrameCacheSize = 96;

function readFrames() {
  try {
    return frameModel(JSON.parse($('frame-data').textContent));
  } catch (error) {
    return frameModel({ error: `the embedded frame data is damaged: ${error.message}` });
  }
}

// A frame's JPEG as a data URI, from its own element (frame_page_data.hpp); '' if none.
// With talon view --frames-dir, a file k.jpg in that folder beside the page.
function embeddedImage(k) {
  if (!Number.isInteger(k)) return '';
  const dir = state.frames.imagesDir;
  if (typeof dir === 'string') return `${dir.split('/').map(encodeURIComponent).join('/')}/${k}.jpg`;
  return document.getElementById(`frame-image-${k}`)?.textContent ?? '';
}

// The images come after the script in the page: until they are parsed the panel waits for them.
function framesStillLoading() {
  if (document.readyState !== 'loading') return false;
  if (!state.waitingForFrames) {
    state.waitingForFrames = true;
    document.addEventListener('DOMContentLoaded', () => drawFrame(), { once: true });
  }
  return true;
}

function showFrameMessage(text) {
  $('frame-message').textContent = text;
  $('frame-message').hidden = text === null;
}

// An Image per frame, made when first shown or when near the one shown, so the browser decodes
// each once and scrubbing swaps decoded images; the oldest are let go past kFrameCacheSize.
function frameImage(frame) {
  let image = state.frameImages.get(frame);
  if (image) {
    state.frameImages.delete(frame);
  } else {
    image = new Image();
    image.src = embeddedImage(frame.image);
    image.decode().catch(() => {});
  }
  state.frameImages.set(frame, image);
  if (state.frameImages.size > kFrameCacheSize) {
    state.frameImages.delete(state.frameImages.keys().next().value);
  }
  return image;
}

function drawFrame() {
  const frames = state.frames;
  const panel = $('camera-panel');
  const view = $('frame-views');
  const t = state.run.ticks[state.k]?.t ?? 0;
  const list = frames.byUav.get(state.run.uav) ?? [];
  const i = nearestFrameIndex(list, t);
  const frame = i >= 0 ? list[i] : null;
  panel.dataset.frameT = frame ? frame.t : '';
  state.shownFrame = frame && !frames.error && !frame.error ? frame : null;
  if (frames.error) {
    view.hidden = true;
    showFrameMessage(`No camera frames can be shown: ${frames.error}`);
    $('frame-note').textContent = '';
    return;
  }
  if (!frame) {
    view.hidden = true;
    showFrameMessage(null);
    $('frame-time').textContent = '';
    $('frame-note').textContent = frames.file
      ? `The trace keeps no frames of UAV ${state.run.uav}.`
      : 'This trace keeps no camera frames (talon run --trace keeps them unless --frames-hz 0).';
    return;
  }
  $('frame-time').textContent = `frame at t=${frame.t.toFixed(3)} s (${(frame.t - t >= 0 ? '+' : '')}` +
      `${(frame.t - t).toFixed(3)} s from the tick)`;
  if (frame.error || !Number.isInteger(frame.image)) {
    view.hidden = true;
    showFrameMessage(`This frame cannot be shown: ${frame.error ?? 'it has no image'}`);
    $('frame-note').textContent = '';
    return;
  }
  if (typeof frames.imagesDir !== 'string' && framesStillLoading()) {
    view.hidden = true;
    $('frame-note').textContent = 'The frames are still loading...';
    return;
  }
  view.hidden = false;
  showFrameMessage(null);
  const shown = $('frame-image');
  const image = frameImage(frame);
  for (const near of [list[i + 1], list[i - 1], list[i + 2]]) {
    if (Number.isInteger(near?.image)) frameImage(near);
  }
  shown.onerror = () => showFrameMessage(typeof frames.imagesDir === 'string'
    ? `The frame at t=${frame.t.toFixed(3)} s could not be loaded from ${embeddedImage(frame.image)}: ` +
      `talon view --frames-dir wrote the frames into ${frames.imagesDir}/, which must stay beside the page.`
    : `The frame at t=${frame.t.toFixed(3)} s is not an image the browser can decode: ${frames.file} is damaged.`);
  if (shown.dataset.k !== `${frame.image}`) {
    shown.dataset.k = frame.image;
    shown.src = image.src;
  }
  const depth = $('depth-image');
  depth.hidden = !Number.isInteger(frame.depth);
  if (!depth.hidden && depth.dataset.k !== `${frame.depth}`) {
    depth.dataset.k = frame.depth;
    depth.src = embeddedImage(frame.depth);
  }
  drawFrameOverlay(frame);
  const target = targetTrack(frame);
  const confirmed = (frame.tracks ?? []).filter((track) => track.confirmed).length;
  $('frame-note').textContent = `${(frame.detections ?? []).length} detection(s) (thin, with score), ` +
      `${(frame.tracks ?? []).length} track(s), ${confirmed} confirmed (#id; grey: tentative)` +
      (frame.target ? `; target ${frame.target.id}: ${target ? `track #${target.id}, magenta` : 'not in view'}` : '') +
      (frame.approaching ? '; approaching' : '') + (frame.depth ? '. Right: depth, red near, blue 10 m.' : '.') +
      (frames.notes.length ? `\n${frames.notes.join('\n')}` : '');
}

function drawFrameOverlay(frame) {
  const svg = $('frame-overlay');
  const [width, height] = Array.isArray(frame.size_px) ? frame.size_px : [640, 480];
  svg.setAttribute('viewBox', `0 0 ${width} ${height}`);
  svg.setAttribute('preserveAspectRatio', 'none');
  svg.replaceChildren();
  for (const shape of frameOverlay(frame)) {
    const [x, y, w, h] = shape.box;
    const attributes = {
      x, y, width: w, height: h, stroke: shape.colour, 'stroke-width': shape.width,
      'data-kind': shape.kind,
    };
    if (shape.track !== undefined) attributes['data-track'] = shape.track;
    svg.append(element('rect', attributes, null, kSvg));
    if (shape.label) {
      const above = shape.kind !== 'detection';
      svg.append(element('text', { x, y: above ? Math.max(10, y - 3) : y + h + 11, fill: shape.colour },
          shape.label, kSvg));
    }
  }
}

// The camera's horizontal field of view from the shown UAV, out to the depth camera's range:
// where the frame in the camera panel looks (the header's run.frames.hfov_rad).
function drawCameraWedge(context, toCanvas, uav, colour) {
  const hfov_rad = state.run.header.run?.frames?.hfov_rad;
  if (typeof hfov_rad !== 'number' || !Array.isArray(uav.p)) return;
  const kRange_m = 10;
  const yaw = uav.yaw ?? 0;
  const corner = (angle) => [uav.p[0] + kRange_m * Math.cos(angle), uav.p[1] + kRange_m * Math.sin(angle)];
  context.beginPath();
  [uav.p, corner(yaw + hfov_rad / 2), corner(yaw - hfov_rad / 2)].map(toCanvas)
      .forEach(([x, y], i) => (i ? context.lineTo(x, y) : context.moveTo(x, y)));
  context.closePath();
  context.globalAlpha = 0.15;
  context.fillStyle = colour;
  context.fill();
  context.globalAlpha = 1;
}
