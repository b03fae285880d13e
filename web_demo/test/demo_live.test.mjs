// demo_live.test.mjs — issue 16, "features users expect", first bullet: the comparison is live and
// cancellable. Changing the ratio, the level or a weight re-runs by itself (debounced: a burst of changes
// starts one run), a new run cancels the one in flight (the comparison worker reports how many side calls
// it stopped), the Cancel button stops a run and the page keeps working, and the progress bars show what
// is known: meshoptimizer never has a fraction (its bar is indeterminate), LODkit's bar is indeterminate
// until its core reports and then has fractions and an estimate of the time left. Same browser set-up as
// demo.test.mjs (browser.mjs); the default model (65,536 triangles).

import { test } from 'node:test';
import assert from 'node:assert/strict';
import { NO_BROWSER, NO_TIMEOUT, openDemo, waitForRun } from './browser.mjs';

// Clicks startButton and, as soon as the run it starts has posted its calls to the workers, thenButton:
// in a microtask, before any answer of a worker can arrive (a task), so the run is surely in flight. (Not
// inside the listener: a button's click() while its own click is still being dispatched does nothing.)
async function clickWhenRunStarts(page, startButton, thenButton) {
  return page.evaluate(([start, then]) => new Promise((resolve) => {
    window.addEventListener('lodkit-demo:run-started', (event) => {
      queueMicrotask(() => document.getElementById(then).click());
      resolve(event.detail.run);
    }, { once: true });
    document.getElementById(start).click();
  }), [startButton, thenButton]);
}

function waitForCancels(page, count) {
  return page.waitForFunction((n) => window.lodkitDemo.cancels.length > n, count, NO_TIMEOUT);
}

test('the demo re-runs live and cancels what is in flight', { skip: NO_BROWSER }, async (t) => {
  const { page, pageErrors } = await openDemo(t);
  const first = await waitForRun(page, 0);
  assert.equal(first.phase, 'done', first.messages.join('; '));
  const lodkitAvailable = await page.evaluate(() => window.lodkitDemo.lodkitAvailable);
  const triangles = await page.evaluate(() => window.lodkitDemo.model.flat.triangleCount);

  await t.test('a new run cancels the run in flight', async () => {
    const before = await page.evaluate(() => ({ runs: window.lodkitDemo.runs, cancels: window.lodkitDemo.cancels.length }));
    await clickWhenRunStarts(page, 'simplify', 'simplify');
    const run = await waitForRun(page, before.runs + 1);
    assert.equal(run.phase, 'done', run.messages.join('; '));
    assert.equal(run.runs, before.runs + 2);
    const cancels = await page.evaluate((n) => window.lodkitDemo.cancels.slice(n), before.cancels);
    assert.equal(cancels.length, 1, JSON.stringify(cancels));
    assert.equal(cancels[0].why, 'new run');
    // Both sides' calls of the first run were in flight when the second started.
    assert.equal(cancels[0].calls, lodkitAvailable ? 2 : 1, JSON.stringify(cancels));
  });

  await t.test('the Cancel button stops the run, and the next run works', async () => {
    const before = await page.evaluate(() => ({ runs: window.lodkitDemo.runs, cancels: window.lodkitDemo.cancels.length }));
    await clickWhenRunStarts(page, 'simplify', 'cancel');
    await waitForCancels(page, before.cancels);
    const state = await page.evaluate((n) => ({
      phase: window.lodkitDemo.phase, cancels: window.lodkitDemo.cancels.slice(n), status: document.getElementById('run-status').textContent,
    }), before.cancels);
    assert.equal(state.phase, 'cancelled');
    assert.match(state.status, /cancelled/);
    assert.equal(state.cancels[0].why, 'cancel button');
    assert.ok(state.cancels[0].calls >= 1, JSON.stringify(state.cancels));
    // The cancelled workers were replaced (meshoptimizer's is terminated mid-call): a run completes.
    const again = await page.evaluate(() => window.lodkitDemo.runs);
    await page.click('#simplify');
    const run = await waitForRun(page, again);
    assert.equal(run.phase, 'done', run.messages.join('; '));
    assert.ok(run.stats.meshopt.triangles > 0);
    if (lodkitAvailable) assert.ok(run.stats.lodkit.triangles > 0);
  });

  await t.test('a burst of slider moves starts one run, at the last value', async () => {
    const runs = await page.evaluate(() => window.lodkitDemo.runs);
    await page.evaluate(() => {
      const slider = document.getElementById('ratio');
      for (const value of ['0.4', '0.35', '0.3']) {
        slider.value = value;
        slider.dispatchEvent(new Event('input', { bubbles: true }));
      }
    });
    const run = await waitForRun(page, runs);
    assert.equal(run.phase, 'done', run.messages.join('; '));
    assert.equal(run.runs, runs + 1, 'one run for the burst');
    assert.equal(run.stats.targetTriangles, Math.round(triangles * 0.3));
  });

  await t.test('changing the level or a weight re-runs without pressing Simplify', async () => {
    let runs = await page.evaluate(() => window.lodkitDemo.runs);
    await page.selectOption('#lod-level', '2');
    let run = await waitForRun(page, runs);
    assert.equal(run.phase, 'done', run.messages.join('; '));
    assert.equal(run.stats.targetTriangles, Math.round(triangles * 0.3 ** 2));
    runs = run.runs;
    await page.fill('#weight-normal', '0.5');
    run = await waitForRun(page, runs);
    assert.equal(run.phase, 'done', run.messages.join('; '));
    assert.equal(run.runs, runs + 1);
  });

  await t.test('progress shows what is known: a fraction and time left for LODkit, none for meshoptimizer', async () => {
    const log = await page.evaluate(() => window.lodkitDemo.progressLog);
    const meshopt = log.filter((entry) => entry.side === 'meshopt');
    assert.ok(meshopt.some((entry) => entry.stage === 'simplify' && entry.indeterminate), JSON.stringify(meshopt));
    assert.ok(meshopt.every((entry) => entry.fraction === null), 'meshoptimizer reports no fraction');
    assert.ok(meshopt.some((entry) => entry.stage === 'measure' && entry.indeterminate));
    assert.equal(meshopt.at(-1).stage, 'done');
    if (!lodkitAvailable) return;
    const lodkit = log.filter((entry) => entry.side === 'lodkit');
    assert.ok(lodkit[0].indeterminate && lodkit[0].fraction === null, 'LODkit starts with no fraction known');
    const fractions = lodkit.filter((entry) => entry.fraction !== null);
    assert.ok(fractions.length >= 2, JSON.stringify(lodkit));
    assert.ok(fractions.every((entry) => !entry.indeterminate));
    for (let i = 1; i < fractions.length; i++) assert.ok(fractions[i].fraction >= fractions[i - 1].fraction);
    const estimated = fractions.filter((entry) => entry.etaMs !== null);
    assert.ok(estimated.length > 0, 'no estimate of the time left');
    assert.ok(estimated.every((entry) => entry.etaMs >= 0 && /left/.test(entry.text)));
    assert.equal(lodkit.at(-1).stage, 'done');
    assert.deepEqual(pageErrors, []);
  });
});
