// demo_chain.test.mjs — issue 16, "features users expect", second bullet: the LOD chain as it will be
// used. On the default model (one mesh, one chain): the table has one row per level of the chain the
// demo downloads, each row's triangles, screen coverage and bytes read off that .glb; stepping through
// the levels draws each in the left pane; in distance mode the level shown follows the chain's own
// MSFT_screencoverage thresholds (the first entry whose threshold the coverage exceeds, as
// pipeline/README.md defines them), so moving the camera away only ever switches to coarser levels and
// coming back returns. Same browser set-up as demo.test.mjs (browser.mjs).

import { test } from 'node:test';
import assert from 'node:assert/strict';
import { NO_BROWSER, NO_TIMEOUT, download, openDemo, waitForRun } from './browser.mjs';
import { activeEntry, chainHosts, entryBytes, entryCount, parseGlb } from '../src/lod_chain_view.mjs';

async function chooseMode(page, mode) {
  await page.selectOption('#chain-mode', mode);
  await page.waitForFunction((wanted) => {
    const chain = window.lodkitDemo.chain;
    return chain.status === 'failed' || (chain.mode === wanted && chain.status === 'built' && (wanted === 'comparison' || chain.active));
  }, mode, NO_TIMEOUT);
  const chain = await page.evaluate(() => window.lodkitDemo.chain);
  assert.notEqual(chain.status, 'failed', await page.textContent('#chain-caption'));
  return chain;
}

function trianglesOfMesh(json, mesh) {
  return json.meshes[mesh].primitives.reduce((sum, primitive) => sum + json.accessors[primitive.indices].count / 3, 0);
}

test('the LOD chain as it will be used: table, levels, distance mode', { skip: NO_BROWSER }, async (t) => {
  const { page, pageErrors } = await openDemo(t);
  const first = await waitForRun(page, 0);
  assert.equal(first.phase, 'done', first.messages.join('; '));
  if (!(await page.evaluate(() => window.lodkitDemo.lodkitAvailable))) {
    t.diagnostic('the LODkit wasm package is not built: no LOD chain');
    assert.equal(await page.isDisabled('#chain-mode'), true);
    return;
  }

  let json;
  let rows;
  await t.test('the table has a row per level of the downloaded chain, read off the file', async () => {
    const chain = await chooseMode(page, 'step');
    const file = await download(page, 'download-lods');
    json = parseGlb(new Uint8Array(file.bytes)).json;
    const hosts = chainHosts(json);
    assert.equal(hosts.length, 1, 'the default model has one mesh, so one chain');
    const [host] = hosts;
    rows = chain.rows;
    assert.equal(rows.length, entryCount(hosts));
    assert.equal(rows.length, host.entries.length);
    const cells = await page.$$eval('#chain-body tr', (trs) => trs.map((tr) => [...tr.cells].map((td) => td.textContent)));
    assert.equal(cells.length, rows.length);
    rows.forEach((row, i) => {
      const entry = host.entries[i];
      assert.equal(row.level, entry.level);
      assert.equal(row.triangles, trianglesOfMesh(json, entry.mesh));
      assert.equal(row.threshold, entry.threshold);
      assert.equal(row.bytes, entryBytes(json, i));
      assert.deepEqual(cells[i].slice(0, 2), [String(entry.level), row.triangles.toLocaleString('en-US')]);
      assert.equal(cells[i][4], entry.threshold.toPrecision(3));
      assert.equal(cells[i][5], row.bytes.toLocaleString('en-US'));
      if (i > 0) {
        assert.ok(row.triangles < rows[i - 1].triangles && row.bytes < rows[i - 1].bytes);
        assert.ok(row.threshold <= rows[i - 1].threshold, 'thresholds do not increase');
        assert.ok(row.relativeMaxError > 0 && Number.isFinite(row.relativeMaxError));
      }
    });
    assert.equal(rows.at(-1).threshold, 0);
  });

  await t.test('stepping through the levels draws each in the left pane', async () => {
    for (let i = rows.length - 1; i >= 0; i--) {
      await page.evaluate((value) => {
        const slider = document.getElementById('chain-entry');
        slider.value = String(value);
        slider.dispatchEvent(new Event('input', { bubbles: true }));
      }, i);
      const shown = await page.evaluate(() => ({
        active: window.lodkitDemo.chain.active,
        drawn: window.lodkitDemo.views.lodkit.groups.reduce((sum, group) => sum + group.triangles, 0),
        original: window.lodkitDemo.views.meshopt.groups.reduce((sum, group) => sum + group.triangles, 0),
        activeRow: document.querySelector('#chain-body tr.active')?.dataset.entry,
        overlay: document.getElementById('overlay-lodkit').textContent,
        label: document.getElementById('chain-active').textContent,
      }));
      assert.equal(shown.active.entry, i);
      assert.equal(shown.drawn, rows[i].triangles);
      assert.equal(shown.original, rows[0].triangles, 'the right pane shows level 0');
      assert.equal(shown.activeRow, String(i));
      assert.match(shown.overlay, new RegExp(`level ${rows[i].level} · ${rows[i].triangles.toLocaleString('en-US')} triangles`));
      assert.match(shown.label, new RegExp(`level ${rows[i].level} · ${rows[i].triangles.toLocaleString('en-US')} triangles`));
    }
  });

  await t.test('in distance mode moving the camera away switches to coarser levels by the thresholds', async () => {
    await chooseMode(page, 'distance');
    const thresholds = rows.map((row) => row.threshold);
    const seen = [];
    for (const radii of [1.2, 2, 4, 10, 30, 100, 300, 1000, 3000]) {
      const active = await page.evaluate((r) => window.lodkitDemo.viewFrom(r), radii);
      const drawn = await page.evaluate(() => window.lodkitDemo.views.lodkit.groups.reduce((sum, group) => sum + group.triangles, 0));
      assert.equal(drawn, active.triangles);
      // The rule, spelled out: the coverage exceeds the entry's threshold and not the one before's.
      assert.ok(active.coverage > thresholds[active.entry] || active.entry === thresholds.length - 1, JSON.stringify(active));
      if (active.entry > 0) assert.ok(active.coverage <= thresholds[active.entry - 1], JSON.stringify(active));
      assert.equal(active.entry, activeEntry(thresholds, active.coverage));
      seen.push(active);
    }
    for (let i = 1; i < seen.length; i++) {
      assert.ok(seen[i].coverage < seen[i - 1].coverage);
      assert.ok(seen[i].entry >= seen[i - 1].entry, `moving away went back from level ${seen[i - 1].level} to ${seen[i].level}`);
      assert.ok(seen[i].triangles <= seen[i - 1].triangles);
    }
    assert.ok(seen.at(-1).entry > seen[0].entry, `the level never changed: ${JSON.stringify(seen)}`);
    assert.equal(seen.at(-1).entry, rows.length - 1, 'far away the last level is shown');
    // The wheel (OrbitControls' dolly) towards the model switches back to finer levels.
    // (OrbitControls handles each wheel event as it is dispatched, and the page switches in its 'change'.)
    await page.locator('#viewport').scrollIntoViewIfNeeded();
    const box = await page.locator('#viewport').boundingBox();
    await page.mouse.move(box.x + box.width / 4, box.y + box.height / 2);
    for (let k = 0; k < 40; k++) await page.mouse.wheel(0, -400);
    const closer = await page.evaluate(() => window.lodkitDemo.chain.active);
    assert.ok(closer.coverage > seen.at(-1).coverage, `the wheel did not move the camera closer: ${JSON.stringify(closer)}`);
    assert.ok(closer.entry <= seen.at(-1).entry);
    assert.equal(closer.entry, activeEntry(thresholds, closer.coverage));
    const near = await page.evaluate(() => window.lodkitDemo.viewFrom(1.2));
    assert.equal(near.entry, seen[0].entry);
    assert.match(await page.textContent('#chain-active'), /active: level \d+ · [\d,]+ triangles · screen coverage/);
  });

  await t.test('back to the comparison, the panes show both simplifiers again', async () => {
    await chooseMode(page, 'comparison');
    const views = await page.evaluate(() => window.lodkitDemo.views);
    const stats = await page.evaluate(() => window.lodkitDemo.publicStats);
    assert.equal(views.lodkit.groups.reduce((sum, group) => sum + group.triangles, 0), stats.lodkit.triangles);
    assert.equal(views.meshopt.groups.reduce((sum, group) => sum + group.triangles, 0), stats.meshopt.triangles);
    assert.deepEqual(pageErrors, []);
  });
});
