// The viewer page's camera panel in a real browser (Debian's chromium, playwright-core), on a
// page made from a real short mission with frames (make_frame_pages.cmake):
//   node tests/viewer/frames_in_chromium.mjs PAGE.html MISSING.html DAMAGED.html SCREENSHOT.png \
//        [DIR_PAGE.html DIR_GONE_PAGE.html]   (talon view --frames-dir, and its folder deleted)
// Exits 77, which CTest reports as a skip, when chromium or playwright-core is missing.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { existsSync } from 'node:fs';
import { pathToFileURL } from 'node:url';

import { useChromium } from './chromium_session.mjs';

const [pagePath, missingPath, damagedPath, screenshotPath, dirPagePath, dirGonePath] = process.argv.slice(2);


if (!pagePath || !missingPath || !damagedPath || !screenshotPath) {
  console.error('usage: frames_in_chromium.mjs PAGE.html MISSING.html DAMAGED.html SCREENSHOT.png');
  process.exit(2);
}
const browser = await useChromium();

async function open(path, { waitForImages = true } = {}) {
  const page = await browser().newPage({ viewport: { width: 1400, height: 1000 } });
  const pageUrl = pathToFileURL(path).href;
  const requests = [];
  const errors = [];
  page.on('request', (request) => {
    if (request.url() !== pageUrl && !request.url().startsWith('data:')) requests.push(request.url());
  });
  page.on('pageerror', (error) => errors.push(error.message));
  page.on('console', (message) => {
    if (message.type() === 'error') errors.push(message.text());
  });
  await page.goto(pageUrl);
  await page.waitForSelector('#viewer:not([hidden]), #message:not([hidden])');
  // The tree shows first; the images, after the page's script, are parsed after it.
  if (waitForImages) await page.waitForFunction(() => document.readyState !== 'loading');
  return { page, requests, errors };
}

const selectTick = (page, k) => page.$eval('#tick-slider', (slider, value) => {
  slider.value = value;
  slider.dispatchEvent(new Event('input'));
}, k);

// The frames as the page embeds them, read as the test's own truth.
const embeddedFrames = (page) => page.$eval('#frame-data', (script) => JSON.parse(script.textContent).frames
    .map(({ t, uav, tracks, target, approaching }) => ({ t, uav, tracks, target, approaching })));

const tickTime = async (page) => Number(/t=([0-9.]+) s/.exec(await page.textContent('#tick-label'))[1]);

// Selects a tick just after the middle frame of the approach with the target in view.
async function selectEngagedTick(page) {
  const frames = await embeddedFrames(page);
  const engaged = frames.filter((frame) => frame.approaching && frame.target &&
      frame.tracks.some((track) => track.id === frame.target.track));
  assert.ok(engaged.length > 4, `only ${engaged.length} frames with the target in view while approaching`);
  const chosen = engaged[Math.floor(engaged.length / 2)];
  await selectTick(page, Math.round(chosen.t / 0.05) + 1);
}

test('a tick during an approach shows the nearest frame with the target boxed', async () => {
  const { page, requests, errors } = await open(pagePath);
  const frames = await embeddedFrames(page);
  const engaged = frames.filter((frame) => frame.approaching && frame.target &&
      frame.tracks.some((track) => track.id === frame.target.track));
  assert.ok(engaged.length > 4, `only ${engaged.length} frames with the target in view while approaching`);
  // A tick at 20 Hz near the middle of the engaged frames, 0.05 s past one of them.
  const chosen = engaged[Math.floor(engaged.length / 2)];
  await selectTick(page, Math.round(chosen.t / 0.05) + 1);
  const t = await tickTime(page);
  const nearest = frames.filter((frame) => frame.uav === 0)
      .reduce((best, frame) => (Math.abs(frame.t - t) < Math.abs(best.t - t) ? frame : best));
  assert.equal(Number(await page.getAttribute('#camera-panel', 'data-frame-t')), nearest.t);
  assert.equal(await page.isVisible('#frame-image'), true);
  assert.equal(await page.isHidden('#frame-message'), true);
  const target = nearest.tracks.find((track) => track.id === nearest.target?.track);
  assert.ok(target, `the frame at t=${nearest.t} has no target track`);
  const drawn = await page.$eval('#frame-overlay rect[data-kind="target"]', (rect) =>
    ['x', 'y', 'width', 'height'].map((name) => Number(rect.getAttribute(name))).concat(
        Number(rect.dataset.track)));
  const [x, y, w, h] = target.box;
  assert.deepEqual(drawn, [x - 2, y - 2, w + 4, h + 4, target.id]);
  assert.match(await page.textContent('#frame-note'), new RegExp(`target ${nearest.target.id}: track #${target.id}`));
  // The image is decoded, at the camera's size.
  await page.waitForFunction(() => document.getElementById('frame-image').naturalWidth > 0);
  assert.equal(await page.$eval('#frame-image', (image) => image.naturalWidth), 640);
  await page.screenshot({ path: screenshotPath, fullPage: true });
  assert.ok(existsSync(screenshotPath));
  assert.deepEqual(requests, []);
  assert.deepEqual(errors, []);
  await page.close();
});

// Untimed, as the other tests (the machine's load decides timings; measure_open.mjs prints them).
test('scrubbing shows each tick its nearest frame', async () => {
  const { page, errors } = await open(pagePath);
  const frames = (await embeddedFrames(page)).filter((frame) => frame.uav === 0);
  const ticks = Number(await page.getAttribute('#tick-slider', 'max'));
  for (let k = 0; k <= ticks; k += Math.max(1, Math.floor(ticks / 40))) {
    await selectTick(page, k);
    const t = await tickTime(page);
    const nearest = frames.reduce((best, frame) => (Math.abs(frame.t - t) < Math.abs(best.t - t) ? frame : best));
    assert.equal(Number(await page.getAttribute('#camera-panel', 'data-frame-t')), nearest.t, `tick ${k}`);
  }
  assert.deepEqual(errors, []);
  await page.close();
});

for (const [name, path, expected] of [
  ['missing', () => missingPath, /No camera frames can be shown: cannot read the frames file '[^']*missing\/frames_mission\.frames\.bin'/],
  ['damaged', () => damagedPath, /No camera frames can be shown: '[^']*damaged\/frames_mission\.frames\.bin' is not a talon-frames sidecar/],
]) {
  test(`a ${name} sidecar is said so in the camera panel, the rest is shown`, async () => {
    const { page, errors } = await open(path());
    await selectTick(page, 100);
    assert.equal(await page.isVisible('#viewer'), true);
    assert.equal(await page.isVisible('#frame-message'), true);
    assert.match(await page.textContent('#frame-message'), expected);
    assert.equal(await page.isHidden('#frame-views'), true);
    assert.ok((await page.$$('#tree g.node')).length > 5);
    assert.deepEqual(errors, []);
    await page.close();
  });
}

if (dirPagePath && dirGonePath) {
  test('with --frames-dir the page loads each frame from its folder beside it', async () => {
    const { page, requests, errors } = await open(dirPagePath);
    await selectEngagedTick(page);
    await page.waitForFunction(() => document.getElementById('frame-image').naturalWidth > 0);
    assert.equal(await page.$$eval('#frame-overlay rect[data-kind="target"]', (rects) => rects.length), 1);
    assert.ok(requests.length > 0);
    for (const url of requests) assert.match(url, /\/dir\/frames\/\d+\.jpg$/);
    assert.deepEqual(errors.filter((error) => !/Failed to load resource/.test(error)), []);
    await page.close();
  });

  test('a --frames-dir folder gone from beside the page is said so', async () => {
    const { page } = await open(dirGonePath);
    await selectEngagedTick(page);
    await page.waitForSelector('#frame-message:not([hidden])');
    assert.match(await page.textContent('#frame-message'),
        /could not be loaded from frames\/\d+\.jpg: talon view --frames-dir wrote the frames into frames\//);
    await page.close();
  });
}
