// How long a viewer page takes to open in Debian's chromium, and to scrub: prints figures, asserts
// nothing (the machine's load decides them; the tests stay untimed).
//   node tests/viewer/measure_open.mjs PAGE.html [RUNS]
// Open time: from navigation start to the frame that shows the tree with its statuses, read in
// the page (performance.now() counts from navigation start); also to the frame that shows the
// statistics, which the page builds after showing the tree. Medians over RUNS fresh pages.
// Scrub: mean time of one slider step over the whole mission, up to the next frame.
// With kept camera frames: also to the frame that shows the first camera image, decoded.
import { pathToFileURL } from 'node:url';
import { chromium } from 'playwright-core';

const [pagePath, runsText = '5'] = process.argv.slice(2);
if (!pagePath) {
  console.error('usage: measure_open.mjs PAGE.html [RUNS]');
  process.exit(2);
}
const browser = await chromium.launch({
  executablePath: process.env.TALON_CHROMIUM ?? '/usr/bin/chromium',
  args: ['--no-sandbox'],
});
const opens_ms = [];
const settles_ms = [];
const cameras_ms = [];
let scrub_ms = null;
for (let run = 0; run < Number(runsText); ++run) {
  const page = await browser.newPage({ viewport: { width: 1400, height: 1000 } });
  // From before the page's own scripts: a frame-by-frame watch. A frame's callbacks run just
  // before it is painted, so the first one that finds the tree is the frame that shows it.
  await page.addInitScript(() => {
    const watch = () => {
      const now = performance.now();
      if (window.treeFrame_ms === undefined && document.querySelector('#tree g.node[data-status]')) {
        window.treeFrame_ms = now;
      }
      const image = document.getElementById('frame-image');
      if (window.camera_ms === undefined && image?.complete && image.naturalWidth > 0) {
        window.camera_ms = now;
      }
      if (window.settled_ms === undefined && document.querySelector('#stats tr[data-uid]')) {
        window.settled_ms = now;
      }
      const hasFrames = document.getElementById('frame-image-0') !== null;
      if (window.settled_ms !== undefined && (!hasFrames || window.camera_ms !== undefined)) return;
      requestAnimationFrame(watch);
    };
    requestAnimationFrame(watch);
  });
  await page.goto(pathToFileURL(pagePath).href, { waitUntil: 'commit' });
  await page.waitForFunction(() => window.settled_ms !== undefined &&
      (document.getElementById('frame-image-0') === null || window.camera_ms !== undefined),
  null, { timeout: 60000 });
  const [tree_ms, settled_ms, camera_ms] =
      await page.evaluate(() => [window.treeFrame_ms, window.settled_ms, window.camera_ms]);
  opens_ms.push(tree_ms);
  settles_ms.push(settled_ms);
  if (camera_ms !== undefined) cameras_ms.push(camera_ms);
  if (run === 0) {
    scrub_ms = await page.evaluate(async () => {
      const slider = document.getElementById('tick-slider');
      const steps = 200;
      const stride = Math.max(1, Math.floor(Number(slider.max) / steps));
      const start = performance.now();
      for (let i = 0; i < steps; ++i) {
        slider.value = i * stride;
        slider.dispatchEvent(new Event('input'));
        await new Promise((resolve) => requestAnimationFrame(resolve));
      }
      return (performance.now() - start) / steps;
    });
  }
  await page.close();
}
await browser.close();
const report = (what, times_ms) => {
  times_ms.sort((a, b) => a - b);
  const median_s = times_ms[Math.floor(times_ms.length / 2)] / 1000;
  console.log(`${what}: median ${median_s.toFixed(2)} s over ${times_ms.length} runs ` +
      `(${times_ms.map((ms) => (ms / 1000).toFixed(2)).join(', ')} s)`);
};
report('open (tree drawn)', opens_ms);
report('settled (change log and statistics drawn too)', settles_ms);
if (cameras_ms.length) report('camera (first frame image decoded and shown)', cameras_ms);
console.log(`scrub: ${scrub_ms.toFixed(1)} ms per slider step, up to the next frame`);
