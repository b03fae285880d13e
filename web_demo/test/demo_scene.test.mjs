// demo_scene.test.mjs — end-to-end tests of the browser demo on a real scene's structure (issue 16,
// bugs 2, 4 and 8; each failed before its fix): every primitive is drawn with its own material on both
// sides; the per-side downloads keep the scene (nodes, hierarchy, materials, skin, animation, tangents,
// TEXCOORD_1) and validate; the model is parsed and flattened in a worker, not on the page's thread. The scene is
// generated (scene.mjs); same browser set-up as demo.test.mjs (browser.mjs).

import { test } from 'node:test';
import assert from 'node:assert/strict';
import { mkdtempSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import path from 'node:path';
import { NO_BROWSER, NO_TIMEOUT, download, openDemo, validateGlb, waitForRun } from './browser.mjs';
import { decodePng } from './png.mjs';
import { SCENE_MATERIALS, describeGlb, sceneGlb, writeSceneGltf } from './scene.mjs';

// Pixels of image columns [x0, x1) whose colour is clearly one material's: that channel above 90 and
// the other two below half of it (lit, the colour keeps its hue).
function pixelsOf(image, x0, x1, rgb) {
  const channel = rgb.indexOf(1);
  let count = 0;
  for (let y = 0; y < image.height; y++) {
    for (let x = x0; x < x1; x++) {
      const o = (y * image.width + x) * image.channels;
      const value = image.pixels[o + channel];
      const others = [0, 1, 2].filter((k) => k !== channel).map((k) => image.pixels[o + k]);
      if (value > 90 && others.every((other) => other < value / 2)) count++;
    }
  }
  return count;
}

test('browser demo: a scene of several meshes, materials, a skin and an animation', { skip: NO_BROWSER }, async (t) => {
  const { page, pageErrors } = await openDemo(t);
  const initial = await waitForRun(page, 0);
  assert.equal(initial.phase, 'done', initial.messages.join('; '));
  const lodkitAvailable = await page.evaluate(() => window.lodkitDemo.lodkitAvailable);
  const input = await sceneGlb();
  const source = await describeGlb(input);
  await page.setInputFiles('#file-input', { name: 'scene.glb', mimeType: 'model/gltf-binary', buffer: input });
  const run = await waitForRun(page, initial.runs);
  assert.equal(run.phase, 'done', run.messages.join('; '));
  assert.equal(run.model, 'scene.glb');
  const sides = lodkitAvailable ? ['lodkit', 'meshopt'] : ['meshopt'];

  await t.test('the model is parsed and flattened in a worker, not on the page\'s thread', async () => {
    // (The page's resource timing lists the worker's module imports too, so it cannot tell where
    // GLTFLoader ran: the worker reports its own global scope with each step.)
    const load = await page.evaluate(() => window.lodkitDemo.loads.at(-1));
    assert.equal(load.name, 'scene.glb');
    assert.equal(load.parsedIn, 'DedicatedWorkerGlobalScope');
    assert.deepEqual(load.steps.map((step) => step.what), ['parse', 'flatten', 'materials']);
  });

  await t.test('every primitive keeps its own material on both sides', async () => {
    const views = await page.evaluate(() => window.lodkitDemo.views);
    for (const side of sides) {
      const groups = views[side].groups;
      assert.deepEqual(groups.map((group) => group.material).sort(), ['blue', 'green', 'red'], JSON.stringify(groups));
      for (const group of groups) {
        assert.deepEqual(group.color.map((c) => Math.round(c)), SCENE_MATERIALS[group.material], `${side} ${group.material}`);
        assert.ok(group.triangles > 0, `${side}: no triangles left with material ${group.material}`);
      }
      assert.equal(groups.reduce((sum, group) => sum + group.triangles, 0), run.stats[side].triangles);
      assert.equal(views[side].textured, true, `${side}: the red material lost its texture`);
    }
    await page.evaluate(() => new Promise((resolve) => requestAnimationFrame(() => requestAnimationFrame(resolve))));
    const image = decodePng(await page.locator('#viewport').screenshot());
    const half = image.width >> 1;
    for (const [side, x0, x1] of [['lodkit', 0, half], ['meshopt', half, image.width]]) {
      if (!sides.includes(side)) continue;
      for (const [name, rgb] of Object.entries(SCENE_MATERIALS)) {
        const count = pixelsOf(image, x0, x1, rgb);
        t.diagnostic(`${side}: ${count} ${name} pixels`);
        assert.ok(count > 200, `${side}: ${count} ${name} pixels, the primitive is not drawn in its material`);
      }
    }
  });

  await t.test('each side\'s download keeps the scene and validates', async () => {
    for (const side of sides) {
      const file = await download(page, `download-${side}`);
      await validateGlb(file.bytes, file.name);
      const out = await describeGlb(file.bytes);
      assert.deepEqual(out.nodes, source.nodes, `${file.name}: nodes or hierarchy changed`);
      assert.deepEqual(out.skins, source.skins);
      assert.deepEqual(out.animations, source.animations);
      for (const node of Object.keys(source.meshes)) {
        const before = source.meshes[node];
        const after = out.meshes[node];
        assert.equal(after.length, before.length, `${node}: primitives`);
        after.forEach((primitive, p) => {
          assert.deepEqual(primitive.attributes, before[p].attributes, `${node} primitive ${p}: attributes`);
          assert.equal(primitive.material, before[p].material);
          assert.ok(primitive.triangles > 0 && primitive.triangles < before[p].triangles,
            `${node} primitive ${p}: ${primitive.triangles} of ${before[p].triangles} triangles`);
        });
      }
      const total = Object.values(out.meshes).flat().reduce((sum, primitive) => sum + primitive.triangles, 0);
      assert.equal(total, run.stats[side].triangles, `${file.name}: not the triangles the page showed`);
      // Local space, not the page's world space: the globe is within the unit sphere (its node is moved
      // up 0.5; 2 % for the bulge of optimal placement), the arm in its bind pose within x 2.25 … 2.75.
      const position = (node) => out.document.getRoot().listNodes().find((n) => n.getName() === node).getMesh()
        .listPrimitives().map((primitive) => primitive.getAttribute('POSITION'));
      for (const accessor of position('globe')) {
        assert.ok(accessor.getMax([]).every((v) => v <= 1.02) && accessor.getMin([]).every((v) => v >= -1.02),
          `globe: ${accessor.getMin([])} … ${accessor.getMax([])}`);
      }
      const [arm] = position('arm');
      assert.ok(arm.getMin([])[0] >= 2.24 && arm.getMax([])[0] <= 2.76 && arm.getMin([])[1] >= -0.02,
        `arm: ${arm.getMin([])} … ${arm.getMax([])}`);
    }
    assert.deepEqual(pageErrors, []);
  });

  await t.test('GH98 simplifies a model of several primitives too (its quadric refuses a weight of 0)', { skip: !lodkitAvailable && 'needs the LODkit wasm package' }, async () => {
    await page.selectOption('#metric', 'gh98');
    const before = await page.evaluate(() => ({ runs: window.lodkitDemo.runs, messages: window.lodkitDemo.messages.length }));
    await page.click('#simplify');
    const again = await waitForRun(page, before.runs);
    assert.deepEqual(await page.evaluate((n) => window.lodkitDemo.messages.slice(n), before.messages), []);
    assert.ok(again.stats.lodkit.triangles > 0, JSON.stringify(again.stats.lodkit));
    const views = await page.evaluate(() => window.lodkitDemo.views);
    assert.deepEqual(views.lodkit.groups.map((group) => group.material).sort(), ['blue', 'green', 'red']);
    await page.selectOption('#metric', 'hoppe99');
  });

  await t.test('the same scene as a .gltf with its .bin and texture: loaded, drawn and exported alike', async () => {
    const folder = mkdtempSync(path.join(tmpdir(), 'lodkit-scene-'));
    t.after(() => rmSync(folder, { recursive: true, force: true }));
    const runs = await page.evaluate(() => window.lodkitDemo.runs);
    const files = await writeSceneGltf(folder);
    await page.setInputFiles('#file-input', files);
    const again = await waitForRun(page, runs);
    assert.equal(again.phase, 'done', again.messages.join('; '));
    assert.equal(again.model, 'scene.gltf');
    const views = await page.evaluate(() => window.lodkitDemo.views);
    assert.deepEqual(views.meshopt.groups.map((group) => group.material).sort(), ['blue', 'green', 'red']);
    assert.equal(views.meshopt.textured, true);
    const file = await download(page, 'download-meshopt');
    await validateGlb(file.bytes, file.name);
    const out = await describeGlb(file.bytes);
    assert.deepEqual(out.nodes, source.nodes);
    assert.deepEqual(out.animations, source.animations);
    assert.equal(out.document.getRoot().listTextures().length, 1, 'the texture was not carried over');
    // Without its texture (a warning on the page): the download leaves the texture out, as the view
    // does, instead of writing an image without data (gltf-validator: ONE_OF_MISMATCH /images/0).
    const runsWithout = await page.evaluate(() => window.lodkitDemo.runs);
    await page.setInputFiles('#file-input', files.slice(0, 2));
    assert.equal((await waitForRun(page, runsWithout)).phase, 'done');
    assert.match(await page.textContent('#warnings'), /white\.png.*was not dropped/);
    const without = await download(page, 'download-meshopt');
    await validateGlb(without.bytes, without.name);
    assert.equal((await describeGlb(without.bytes)).document.getRoot().listTextures().length, 0);
    assert.deepEqual(pageErrors, []);
  });
});
