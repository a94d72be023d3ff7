// What the browser tests share: Debian's chromium driven by playwright-core, or a skip (exit
// 77, which CTest reports as skipped) when either is missing or chromium will not start.
import { after, before } from 'node:test';
import { existsSync } from 'node:fs';

export const kSkip = 77;
const chromiumPath = process.env.TALON_CHROMIUM ?? '/usr/bin/chromium';

export function skip(reason) {
  console.log(`SKIP: ${reason}`);
  process.exit(kSkip);
}

// Registers hooks that start chromium before the file's tests and close it after them;
// returns a function that gives the running browser.
export async function useChromium() {
  if (!existsSync(chromiumPath)) skip(`no chromium at ${chromiumPath} (tools/setup installs it)`);
  let chromium;
  try {
    ({ chromium } = await import('playwright-core'));
  } catch {
    skip('playwright-core is not installed (tools/setup runs npm ci in tests/viewer)');
  }
  let browser;
  before(async () => {
    try {
      // No sandbox: CI runs as root, where chromium refuses its sandbox.
      browser = await chromium.launch({ executablePath: chromiumPath, args: ['--no-sandbox'] });
    } catch (error) {
      skip(`chromium would not start: ${error.message.split('\n')[0]}`);
    }
  });
  after(async () => browser?.close());
  return () => browser;
}
