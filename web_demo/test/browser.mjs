// browser.mjs — what the demo's end-to-end tests share: Debian's Chromium (headless, SwiftShader WebGL)
// through playwright-core, the demo's own server, and waiting for a run of the page to finish.

import assert from 'node:assert/strict';
import { existsSync, readFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import validator from 'gltf-validator';
import { chromium } from 'playwright-core';
import { startServer } from '../serve.mjs';

export const REPO_ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../..');
export const TEST_DATA = path.resolve(REPO_ROOT, 'tests/data');
export const CHROMIUM = '/usr/bin/chromium';
export const WASM_MODULE = path.join(REPO_ROOT, 'wasm/dist/lodkit_wasm.mjs');
// The reason to skip a browser test, or false.
export const NO_BROWSER = !existsSync(CHROMIUM) && `no ${CHROMIUM} on this machine`;

const LAUNCH_ARGS = [
  '--headless', '--no-sandbox', '--disable-gpu', '--disable-background-networking',
  '--disable-component-update', '--no-first-run', '--use-gl=swiftshader', '--enable-unsafe-swiftshader',
];

// No time limits anywhere (playwright's default 30 s is turned off): the page finishes or reports an error.
// Polling every 250 ms rather than every animation frame (playwright's default), which would make the
// page produce frames — main-thread work of the test's own — for the whole run.
export const NO_TIMEOUT = { timeout: 0, polling: 250 };

// Starts the server and the browser (both closed after test t) and opens the demo in a page; resolves
// to { browser, page, url, pageErrors } once the page has started.
export async function openDemo(t) {
  const { server, url } = await startServer({ port: 0 });
  const browser = await chromium.launch({ executablePath: CHROMIUM, args: LAUNCH_ARGS });
  t.after(async () => {
    await browser.close();
    server.close();
  });
  const page = await browser.newPage({ viewport: { width: 1280, height: 900 }, acceptDownloads: true });
  const pageErrors = [];
  page.on('pageerror', (error) => pageErrors.push(error.message));
  await page.goto(url);
  return { browser, page, url, pageErrors };
}

// Waits until the page has finished a run after `previousRuns` (both simplifications, then the plot done,
// failed or skipped) or has failed; resolves to what the page says of it.
export async function waitForRun(page, previousRuns) {
  await page.waitForFunction(
    (runs) => {
      const demo = window.lodkitDemo;
      return demo && (demo.phase === 'error' || (demo.runs > runs && demo.phase === 'done' &&
        ['done', 'failed', 'skipped'].includes(demo.plot.status)));
    },
    previousRuns, NO_TIMEOUT,
  );
  return page.evaluate(() => ({
    phase: window.lodkitDemo.phase,
    runs: window.lodkitDemo.runs,
    model: window.lodkitDemo.model && window.lodkitDemo.model.name,
    stats: window.lodkitDemo.publicStats,
    plot: window.lodkitDemo.plot,
    messages: window.lodkitDemo.messages,
  }));
}

// Validates .glb bytes with gltf-validator: fails the test on any error; returns the report.
export async function validateGlb(bytes, name) {
  const report = await validator.validateBytes(new Uint8Array(bytes), { uri: name });
  const errors = report.issues.messages.filter((m) => m.severity === 0).map((m) => `${m.code} ${m.pointer || ''}: ${m.message}`);
  assert.equal(report.issues.numErrors, 0, `${name}: gltf-validator errors:\n${errors.join('\n')}`);
  return report;
}

// Clicks a download button and returns the file, or fails with the page's message when the page
// reports an error instead of offering a download.
export async function download(page, buttonId) {
  await page.waitForFunction((id) => !document.getElementById(id).disabled, buttonId, NO_TIMEOUT);
  const before = await page.evaluate(() => ({ downloads: window.lodkitDemo.downloads.length, messages: window.lodkitDemo.messages.length }));
  const offered = page.waitForEvent('download', NO_TIMEOUT);
  offered.catch(() => {});
  await page.click(`#${buttonId}`);
  await page.waitForFunction((counts) => window.lodkitDemo.downloads.length > counts.downloads ||
    window.lodkitDemo.messages.length > counts.messages, before, NO_TIMEOUT);
  const messages = await page.evaluate((count) => window.lodkitDemo.messages.slice(count), before.messages);
  assert.deepEqual(messages, [], `${buttonId}: the page reported an error instead of a download`);
  const file = await offered;
  const target = path.join(tmpdir(), `lodkit-demo-${process.pid}-${file.suggestedFilename()}`);
  await file.saveAs(target);
  return { name: file.suggestedFilename(), bytes: readFileSync(target) };
}
