// The viewer page in a real browser: Debian's chromium driven by playwright-core.
//   node tests/viewer/page_in_chromium.mjs PAGE.html DAMAGED_PAGE.html SCREENSHOT.png
// The pages are written by `talon view` from tests/viewer/fixtures/ (CTest does so first).
// Exits 77, which CTest reports as a skip, when chromium or playwright-core is missing.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { existsSync } from 'node:fs';
import { pathToFileURL } from 'node:url';

import { useChromium } from './chromium_session.mjs';

const [pagePath, damagedPagePath, screenshotPath] = process.argv.slice(2);


if (!pagePath || !damagedPagePath || !screenshotPath) {
  console.error('usage: page_in_chromium.mjs PAGE.html DAMAGED_PAGE.html SCREENSHOT.png');
  process.exit(2);
}
const browser = await useChromium();

// Opens a page, recording every request other than the page's own file and every error.
async function open(path) {
  const page = await browser().newPage({ viewport: { width: 1400, height: 1000 } });
  const pageUrl = pathToFileURL(path).href;
  const requests = [];
  const errors = [];
  page.on('request', (request) => {
    if (request.url() !== pageUrl) requests.push(request.url());
  });
  page.on('pageerror', (error) => errors.push(error.message));
  page.on('console', (message) => {
    if (message.type() === 'error') errors.push(message.text());
  });
  await page.goto(pageUrl);
  await page.waitForSelector('#viewer:not([hidden]), #message:not([hidden])');
  return { page, requests, errors };
}

const selectTick = (page, k) => page.$eval('#tick-slider', (slider, value) => {
  slider.value = value;
  slider.dispatchEvent(new Event('input'));
}, k);

const statuses = (page) => page.$$eval('#tree g.node', (nodes) =>
  Object.fromEntries(nodes.map((node) => [node.dataset.uid, node.dataset.status])));

test('the page makes no network request and raises no error', async () => {
  const { page, requests, errors } = await open(pagePath);
  await selectTick(page, 2);
  await page.click('#play');
  await page.waitForTimeout(300);
  assert.deepEqual(requests, []);
  assert.deepEqual(errors, []);
  await page.close();
});

test('selecting a tick shows the statuses of that tick', async () => {
  const { page } = await open(pagePath);
  await selectTick(page, 2);
  assert.match(await page.textContent('#tick-label'), /tick 3 +t=1\.00 s/);
  assert.deepEqual(await statuses(page),
      { 1: 'RUNNING', 2: 'SUCCESS', 3: 'RUNNING', 4: 'FAILURE', 5: 'RUNNING', 6: 'IDLE' });
  assert.equal(await page.getAttribute('#tree g.node[data-uid="4"]', 'class'),
      'node status-FAILURE ticked');
  await selectTick(page, 3);
  assert.equal((await statuses(page))[4], 'IDLE');
  await page.close();
});

test("jumping to a node's next failure lands on that tick", async () => {
  const { page } = await open(pagePath);
  await selectTick(page, 0);
  await page.click('#tree g.node[data-uid="4"] text:not(.fold)');
  await page.selectOption('#next-status', 'FAILURE');
  await page.click('#next-change');
  assert.equal(await page.inputValue('#tick-slider'), '2');
  assert.match(await page.textContent('#tick-label'), /tick 3 /);
  assert.match(await page.textContent('#node-details'), /\{target\} = 1/);
  await page.click('#next-change');
  assert.match(await page.textContent('#jump-note'), /does not change to FAILURE/);
  await page.close();
});

test('each UAV has its own tree, chosen in the page', async () => {
  const { page } = await open(pagePath);
  await page.selectOption('#uav-select', '1');
  assert.deepEqual(Object.keys(await statuses(page)), ['1', '2']);
  assert.match(await page.textContent('#run-info'), /Sweep/);
  await page.close();
});

test('a screenshot of the page at the failure', async () => {
  const { page } = await open(pagePath);
  await selectTick(page, 2);
  await page.screenshot({ path: screenshotPath, fullPage: true });
  assert.ok(existsSync(screenshotPath));
  await page.close();
});

test('a damaged trace says which lines were skipped and shows the rest', async () => {
  const { page, errors } = await open(damagedPagePath);
  assert.equal(await page.isVisible('#message'), true);
  const message = await page.textContent('#message');
  assert.match(message, /2 damaged line\(s\)/);
  assert.match(message, /line 3: not JSON/);
  assert.match(await page.textContent('#map-note'), /no world records/);
  assert.deepEqual(errors, []);
  await page.close();
});
