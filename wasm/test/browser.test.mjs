// LodkitWorker in a real browser: Debian's chromium, headless, driven by playwright-core, loads
// wasm/test/browser/worker_page.html from the demo's static server (which sets COOP/COEP, so the page
// is cross-origin isolated and cancellation goes through the shared flag). Checks progress,
// transferred inputs, cancellation, a bad input's message and that the worker keeps working.

import assert from 'node:assert/strict';
import { existsSync } from 'node:fs';
import path from 'node:path';
import { test } from 'node:test';

import { loadLodkit } from './load.mjs';
import { REPO_ROOT } from './meshes.mjs';

const CHROMIUM = '/usr/bin/chromium';
const SERVER = path.join(REPO_ROOT, 'web_demo/serve.mjs');
const LAUNCH_ARGS = ['--headless', '--no-sandbox', '--disable-gpu', '--disable-background-networking', '--disable-component-update', '--no-first-run'];

function whyNot(moduleMissing) {
  if (moduleMissing) return moduleMissing;
  if (!existsSync(CHROMIUM)) return `${CHROMIUM} is absent`;
  if (!existsSync(SERVER)) return `${SERVER} (the demo's static server) is absent`;
  return false;
}
const skip = whyNot((await loadLodkit()).skip);

test('LodkitWorker runs in a browser module Worker: progress, transfer, cancel, bad input', { skip }, async () => {
  const { chromium } = await import('playwright-core');
  const { startServer } = await import(SERVER);
  const { server, port } = await startServer({ port: 0, alsoServe: ['wasm/test/browser'] });
  const browser = await chromium.launch({ executablePath: CHROMIUM, args: LAUNCH_ARGS });
  try {
    const page = await browser.newPage();
    const pageErrors = [];
    page.on('pageerror', (error) => pageErrors.push(error.message));
    await page.goto(`http://127.0.0.1:${port}/wasm/test/browser/worker_page.html`, { timeout: 0 });
    const outcome = await page.evaluate(() => window.lodkitWorkerTest, null, { timeout: 0 });
    assert.deepEqual(pageErrors, []);
    assert.equal(outcome.error, undefined, outcome.error);
    assert.equal(outcome.crossOriginIsolated, true);
    assert.ok(outcome.faces > 0 && outcome.faces < outcome.initialFaces, `${outcome.faces} of ${outcome.initialFaces} faces`);
    assert.ok(outcome.fractions.length >= 2, `only ${outcome.fractions.length} progress reports`);
    assert.equal(outcome.transferred, true);
    assert.equal(outcome.cancel, 'AbortError/Cancelled');
    assert.match(outcome.badInput, /^IndexOutOfRange: indices\[2\] = 9/);
    assert.ok(outcome.afterwards > 0);
  } finally {
    await browser.close();
    server.close();
  }
});
