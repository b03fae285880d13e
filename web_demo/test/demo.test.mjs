// demo.test.mjs — end-to-end test of the browser demo in Debian's Chromium (headless, software WebGL),
// driven by playwright-core. Run by tools/test.sh (node --test).
//
// Loads the page, drops tests/data/gltf/2CylinderEngine.glb (the embedded default model when it is
// absent), waits for both simplifications, checks the stats, the screenshot, the downloads
// (gltf-validator: 0 errors), bad files, and that no main-thread long task over 100 ms overlapped a
// simplification.

import { test } from 'node:test';
import assert from 'node:assert/strict';
import { existsSync } from 'node:fs';
import path from 'node:path';
import { NO_BROWSER, NO_TIMEOUT, TEST_DATA, WASM_MODULE, download, openDemo, validateGlb, waitForRun } from './browser.mjs';
import { decodePng, luminanceVariance } from './png.mjs';

const ENGINE_GLB = path.join(TEST_DATA, 'gltf/2CylinderEngine.glb');
const LONG_TASK_LIMIT_MS = 100;
// "Near target": meshoptimizer and LODkit both stop at or just under the target unless vetoes stall
// them; 10 % (at least 16 triangles) leaves room for that on CAD models with many small parts.
const TARGET_TOLERANCE = 0.1;

function assertNearTarget(name, triangles, target) {
  const tolerance = Math.max(16, Math.ceil(TARGET_TOLERANCE * target));
  assert.ok(Math.abs(triangles - target) <= tolerance,
    `${name}: ${triangles} triangles, target ${target} (allowed ±${tolerance})`);
}

function assertPositiveFinite(name, value) {
  assert.ok(Number.isFinite(value) && value > 0, `${name} should be finite and > 0, got ${value}`);
}

// A GLB header that declares 4096 bytes on a 64-byte file: the loader must name the file and the defect.
function truncatedGlb() {
  const bytes = Buffer.alloc(64);
  bytes.write('glTF', 0, 'latin1');
  bytes.writeUInt32LE(2, 4);
  bytes.writeUInt32LE(4096, 8);
  bytes.writeUInt32LE(40, 12);
  bytes.write('JSON', 16, 'latin1');
  return bytes;
}

test('browser demo end to end', { skip: NO_BROWSER }, async (t) => {
  const { browser, page, url, pageErrors } = await openDemo(t);
  const initial = await waitForRun(page, 0);
  assert.equal(initial.phase, 'done', `the default model did not simplify: ${initial.messages.join('; ')}`);

  const wasmBuilt = existsSync(WASM_MODULE);
  const lodkitAvailable = await page.evaluate(() => window.lodkitDemo.lodkitAvailable);
  const engineStatus = await page.textContent('#engine-status');
  if (wasmBuilt) {
    assert.ok(lodkitAvailable, `the wasm package is built but the page could not use it: ${engineStatus}`);
  } else {
    assert.match(engineStatus, /not built/, 'without the wasm package the page must say so visibly');
    t.diagnostic(`LODkit wasm package not built (${WASM_MODULE} missing): LODkit-side checks skipped`);
  }

  let result = initial;
  const useEngine = existsSync(ENGINE_GLB);
  await t.test('drop 2CylinderEngine.glb (or keep the embedded default) and simplify both', async () => {
    if (useEngine) {
      await page.setInputFiles('#file-input', ENGINE_GLB);
      result = await waitForRun(page, initial.runs);
      assert.equal(result.model, '2CylinderEngine.glb');
    } else {
      t.diagnostic(`${ENGINE_GLB} absent: checking the embedded default model`);
    }
    assert.equal(result.phase, 'done', result.messages.join('; '));
    assert.deepEqual(pageErrors, []);
  });

  await t.test('stats: triangle counts near target, errors finite and > 0', (t) => {
    const { stats } = result;
    t.diagnostic(`stats: ${JSON.stringify(stats)}`);
    const target = stats.targetTriangles;
    assert.ok(target > 0 && target < stats.originalTriangles);
    assertNearTarget('meshoptimizer', stats.meshopt.triangles, target);
    assertPositiveFinite('meshoptimizer heat-map RMS', stats.meshopt.heat.rms);
    assertPositiveFinite('meshoptimizer heat-map max', stats.meshopt.heat.max);
    assert.ok(Number.isFinite(stats.meshopt.reportedError));
    if (!lodkitAvailable) return;
    assertNearTarget('LODkit', stats.lodkit.triangles, target);
    assertPositiveFinite('LODkit heat-map RMS', stats.lodkit.heat.rms);
    for (const side of ['lodkit', 'meshopt']) {
      const { measure } = stats[side];
      assertPositiveFinite(`${side} geometric RMS (our measure)`, measure.geometricRms);
      assertPositiveFinite(`${side} Hausdorff (our measure)`, measure.hausdorff);
      for (const attribute of measure.attributes) {
        assert.ok(Number.isFinite(attribute.rms) && attribute.rms >= 0, `${side} ${attribute.kind} rms ${attribute.rms}`);
      }
      assert.ok(measure.attributes.some((a) => a.rms > 0), `${side}: every attribute error is 0`);
    }
  });

  await t.test('error plot has a point per target for each simplifier', () => {
    assert.equal(result.plot.status, 'done');
    const series = lodkitAvailable ? result.plot.series : result.plot.series.slice(1);
    for (const { name, points } of series) {
      assert.ok(points.length >= 4, `${name}: ${points.length} plot points`);
      for (const point of points) assertPositiveFinite(`${name} plot error at ${point.triangles}`, point.error);
    }
  });

  await t.test('no main-thread long task over 100 ms while simplifying', async () => {
    const { longTasks, busyWindows, timeline } = await page.evaluate(() => ({
      longTasks: window.lodkitDemo.longTasks,
      timeline: window.lodkitDemo.timeline,
      busyWindows: window.lodkitDemo.busyWindows.filter((w) => w.label === 'simplify' || w.label === 'plot'),
    }));
    assert.ok(busyWindows.length >= 2 && busyWindows.every((w) => w.end !== null));
    const offending = longTasks.filter((task) => task.duration > LONG_TASK_LIMIT_MS &&
      busyWindows.some((w) => task.start < w.end && task.start + task.duration > w.start));
    const busyMs = busyWindows.reduce((sum, w) => sum + (w.end - w.start), 0);
    t.diagnostic(`${busyWindows.length} simplification windows, ${busyMs.toFixed(0)} ms in total; ` +
      `${longTasks.length} long tasks on the page in all`);
    for (const task of offending) {
      const near = timeline.filter((e) => e.at >= task.start - 50 && e.at <= task.start + task.duration).map((e) => e.what);
      t.diagnostic(`long task ${task.duration} ms at ${task.start.toFixed(0)} ms; page steps in it: ${near.join(', ') || 'none'}`);
    }
    assert.deepEqual(offending, [], 'long tasks overlapping a simplification');
  });

  await t.test('screenshot is not blank in either pane', async () => {
    await page.check('#heatmap');
    await page.uncheck('#heatmap');
    await page.evaluate(() => new Promise((resolve) => requestAnimationFrame(() => requestAnimationFrame(resolve))));
    const png = await page.locator('#viewport').screenshot();
    const image = decodePng(png);
    const half = image.width >> 1;
    const left = luminanceVariance(image, 0, half);
    const right = luminanceVariance(image, half, image.width);
    t.diagnostic(`luminance variance: left ${left.toFixed(1)}, right ${right.toFixed(1)}`);
    assert.ok(left > 20 && right > 20, `a pane looks blank (variance ${left}, ${right})`);
  });

  await t.test('downloads validate with gltf-validator (0 errors)', async () => {
    const meshopt = await download(page, 'download-meshopt');
    await validateGlb(meshopt.bytes, meshopt.name);
    if (!lodkitAvailable) return;
    const single = await download(page, 'download-lodkit');
    await validateGlb(single.bytes, single.name);
    const chain = await download(page, 'download-lods');
    const report = await validateGlb(chain.bytes, chain.name);
    assert.ok(report.info.extensionsUsed && report.info.extensionsUsed.includes('MSFT_lod'),
      `${chain.name} does not use MSFT_lod`);
  });

  await t.test('a malformed file gives a specific message and the page keeps working', async () => {
    const modelBefore = await page.evaluate(() => window.lodkitDemo.model.name);
    await page.setInputFiles('#file-input', { name: 'broken.glb', mimeType: 'model/gltf-binary', buffer: truncatedGlb() });
    await page.waitForFunction(() => !document.getElementById('message').hidden, null, NO_TIMEOUT);
    const message = await page.textContent('#message');
    assert.match(message, /broken\.glb/);
    assert.match(message, /declares 4096 bytes but the file has 64/);
    const bad = path.join(TEST_DATA, 'bad/IndexOutOfRange');
    if (existsSync(bad)) {
      await page.setInputFiles('#file-input', [path.join(bad, 'IndexOutOfRange.gltf'), path.join(bad, 'IndexOutOfRange.bin')]);
      await page.waitForFunction(() => /out of range/.test(document.getElementById('message').textContent), null, NO_TIMEOUT);
    }
    assert.equal(await page.evaluate(() => window.lodkitDemo.model.name), modelBefore);
    const runs = await page.evaluate(() => window.lodkitDemo.runs);
    await page.click('#simplify');
    const again = await waitForRun(page, runs);
    assert.equal(again.phase, 'done');
    assert.ok(again.stats.meshopt.triangles > 0);
    assert.deepEqual(pageErrors, []);
  });

  await t.test('without the wasm module the page says so and meshoptimizer still runs', async () => {
    const context = await browser.newContext({ viewport: { width: 1280, height: 900 } });
    // As on a checkout where the wasm package was never built: its compiled module is not found.
    await context.route('**/wasm/dist/**', (route) => route.fulfill({ status: 404, body: 'not built' }));
    const bare = await context.newPage();
    await bare.goto(url);
    const run = await waitForRun(bare, 0);
    assert.equal(run.phase, 'done');
    assert.equal(await bare.evaluate(() => window.lodkitDemo.lodkitAvailable), false);
    assert.match(await bare.textContent('#engine-status'), /not built: \/wasm\/dist\/lodkit_wasm\.mjs is missing/);
    assert.match(run.stats.lodkit.unavailable, /not available/);
    assertNearTarget('meshoptimizer alone', run.stats.meshopt.triangles, run.stats.targetTriangles);
    await context.close();
  });
});
