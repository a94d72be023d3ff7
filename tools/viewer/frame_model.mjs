// The page's logic for the kept camera frames (tools/frames/README.md): pure functions over
// the frame data `talon view` embeds (frame_page_data.hpp), no DOM. Inlined ahead of
// camera_panel.mjs and view.mjs; tests/viewer/trace_model.test.mjs imports it.

import { lastAtOrBefore } from './trace_model.mjs';

const kOverlayColours = {
  red: 'rgb(230,40,40)', green: 'rgb(60,220,60)', white: 'rgb(255,255,255)',
  blue: 'rgb(30,120,230)', yellow: 'rgb(230,230,0)',
};
export const kTargetColour = 'rgb(255,0,255)';
const kTentativeColour = 'rgb(160,160,160)';

/// The page's frame data (frame_page_data.hpp) as the page uses it: per UAV, frames sorted by
/// exposure time. Never throws: `error` says why there are none to show.
export function frameModel(data) {
  const model = {
    file: data?.file ?? '', error: data?.error ?? null, notes: data?.notes ?? [],
    problems: data?.problems ?? [], byUav: new Map(),
    imagesDir: typeof data?.images_dir === 'string' ? data.images_dir : null,
  };
  if (data !== null && data !== undefined && (typeof data !== 'object' || !Array.isArray(data.frames ?? []))) {
    model.error = 'the embedded frame data is not what talon view writes';
    return model;
  }
  for (const frame of data?.frames ?? []) {
    if (typeof frame?.t !== 'number') continue;
    const uav = Number.isInteger(frame.uav) ? frame.uav : 0;
    if (!model.byUav.has(uav)) model.byUav.set(uav, []);
    model.byUav.get(uav).push(frame);
  }
  for (const frames of model.byUav.values()) frames.sort((a, b) => a.t - b.t);
  return model;
}

/// The index of the frame nearest mission time t in `frames` (sorted by t), or -1.
export function nearestFrameIndex(frames, t) {
  if (!frames.length) return -1;
  const before = lastAtOrBefore(frames, t, (frame) => frame.t);
  if (before < 0) return 0;
  if (before + 1 >= frames.length) return before;
  return t - frames[before].t <= frames[before + 1].t - t ? before : before + 1;
}

/// The track drawn as the frame's target, or null.
export function targetTrack(frame) {
  const track = frame?.target?.track;
  if (!Number.isInteger(track) || track < 0) return null;
  return (frame.tracks ?? []).find((candidate) => candidate.id === track) ?? null;
}

/// What to draw over a frame, in its pixels, as frame_overlay.cpp draws it: detections thin in
/// their colour with their score; tracks 2 px outside, by id, grey while tentative; the target's
/// track magenta, "target N".
export function frameOverlay(frame) {
  const shapes = [];
  const isBox = (box) => Array.isArray(box) && box.length === 4 && box.every((v) => typeof v === 'number');
  for (const detection of frame?.detections ?? []) {
    if (!isBox(detection.box)) continue;
    shapes.push({
      kind: 'detection', box: detection.box, width: 1,
      colour: kOverlayColours[detection.colour] ?? 'rgb(255,200,0)',
      label: typeof detection.score === 'number' ? detection.score.toFixed(2) : '',
    });
  }
  const target = targetTrack(frame);
  for (const track of frame?.tracks ?? []) {
    if (!isBox(track.box)) continue;
    const [x, y, w, h] = track.box;
    const isTarget = track === target;
    shapes.push({
      kind: isTarget ? 'target' : 'track', box: [x - 2, y - 2, w + 4, h + 4], width: isTarget ? 3 : 2,
      track: track.id, confirmed: track.confirmed === true,
      colour: isTarget ? kTargetColour
          : track.confirmed ? (kOverlayColours[track.colour] ?? 'rgb(255,200,0)') : kTentativeColour,
      label: isTarget ? `target ${frame.target.id} #${track.id}` : `#${track.id}`,
    });
  }
  return shapes;
}
