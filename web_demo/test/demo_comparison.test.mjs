// demo_comparison.test.mjs — end-to-end tests of the browser demo's comparison, for the bugs of issue 16
// (each failed before its fix): a new model clears the previous plot. Same browser set-up as
// demo.test.mjs (browser.mjs).

import { test } from 'node:test';
import assert from 'node:assert/strict';
import path from 'node:path';
import { NO_BROWSER, TEST_DATA, openDemo, waitForRun } from './browser.mjs';

const BOX_GLB = path.join(TEST_DATA, 'gltf/BoxTextured.glb'); // 12 triangles

test('browser demo: comparison and input checks', { skip: NO_BROWSER }, async (t) => {
  const { page, pageErrors } = await openDemo(t);
  const initial = await waitForRun(page, 0);
  assert.equal(initial.phase, 'done', initial.messages.join('; '));

  await t.test('loading a 12-triangle box clears the previous model\'s plot', async () => {
    assert.ok(await page.locator('#plot .plot-point').count() > 0, 'the default model has a plot');
    await page.setInputFiles('#file-input', BOX_GLB);
    const run = await waitForRun(page, initial.runs);
    assert.equal(run.model, 'BoxTextured.glb');
    assert.equal(await page.locator('#plot .plot-point').count(), 0, 'points of the previous plot are still drawn');
    assert.equal(await page.locator('#plot polyline').count(), 0, 'curves of the previous plot are still drawn');
    assert.match(await page.textContent('#plot-caption'), /no plot: .*12 triangles/i);
    assert.equal(run.plot.status, 'skipped');
    assert.deepEqual(run.plot.series.map((s) => s.points.length), [0, 0]);
    assert.deepEqual(pageErrors, []);
  });
});
