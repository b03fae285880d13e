// demo_comparison.test.mjs — end-to-end tests of the browser demo's comparison, for the bugs of issue 16
// (each failed before its fix): a new model clears the previous plot; a simplifier that stops short of
// the target is flagged and both are compared at one triangle count; bad weights and Draco files get
// plain messages; the error rows say their units; a skinned model is simplified in the shape it is drawn
// in. Same browser set-up as demo.test.mjs (browser.mjs).

import { test } from 'node:test';
import assert from 'node:assert/strict';
import path from 'node:path';
import { Document, NodeIO } from '@gltf-transform/core';
import { NO_BROWSER, NO_TIMEOUT, TEST_DATA, openDemo, waitForRun } from './browser.mjs';
import { CUBE_CORNERS, CUBE_INDICES } from './cube.mjs';

const BOX_GLB = path.join(TEST_DATA, 'gltf/BoxTextured.glb'); // 12 triangles

// Points of a unit sphere at (cx, 0, 0): `rings` × `segments` quads, the poles' quads as triangles.
function sphereTriangles(rings, segments, cx) {
  const point = (i, j) => {
    const theta = (Math.PI * i) / rings;
    const phi = (2 * Math.PI * j) / segments;
    return [cx + Math.sin(theta) * Math.cos(phi), Math.cos(theta), Math.sin(theta) * Math.sin(phi)];
  };
  const triangles = [];
  for (let i = 0; i < rings; i++) {
    for (let j = 0; j < segments; j++) {
      if (i > 0) triangles.push([[i, j], [i + 1, j], [i, j + 1]]);
      if (i < rings - 1) triangles.push([[i + 1, j], [i + 1, j + 1], [i, j + 1]]);
    }
  }
  return { point, triangles };
}

// Two spheres side by side: a smooth one (vertices shared, normals radial) and a faceted one (three
// vertices of its own per face, the face's normal). meshoptimizer cannot collapse a vertex with more than
// two attribute wedges, so it keeps the faceted sphere whole and stops short of a quarter of the
// triangles; LODkit's wedge mesh collapses it.
function twoSpheres() {
  const positions = [];
  const normals = [];
  const indices = [];
  const smooth = sphereTriangles(24, 48, -1.5);
  const vertexOf = new Map();
  for (const triangle of smooth.triangles) {
    for (const [i, j] of triangle) {
      // Every point of a pole, and the seam's j = segments, is one vertex.
      const key = i === 0 || i === 24 ? `${i}` : `${i},${j % 48}`;
      if (!vertexOf.has(key)) {
        const p = smooth.point(i, j);
        vertexOf.set(key, positions.length / 3);
        positions.push(...p);
        normals.push(p[0] + 1.5, p[1], p[2]);
      }
      indices.push(vertexOf.get(key));
    }
  }
  const faceted = sphereTriangles(16, 32, 1.5);
  for (const triangle of faceted.triangles) {
    const [a, b, c] = triangle.map(([i, j]) => faceted.point(i, j));
    const u = [b[0] - a[0], b[1] - a[1], b[2] - a[2]];
    const v = [c[0] - a[0], c[1] - a[1], c[2] - a[2]];
    const n = [u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]];
    const length = Math.hypot(...n);
    for (const p of [a, b, c]) {
      indices.push(positions.length / 3);
      positions.push(...p);
      normals.push(n[0] / length, n[1] / length, n[2] / length);
    }
  }
  return { positions: new Float32Array(positions), normals: new Float32Array(normals), indices: new Uint32Array(indices) };
}

async function glbOf(name, { positions, normals, indices }) {
  const document = new Document();
  const buffer = document.createBuffer();
  const accessor = (type, array) => document.createAccessor().setType(type).setArray(array).setBuffer(buffer);
  const primitive = document.createPrimitive()
    .setAttribute('POSITION', accessor('VEC3', positions))
    .setAttribute('NORMAL', accessor('VEC3', normals))
    .setIndices(accessor('SCALAR', indices));
  const mesh = document.createMesh(name).addPrimitive(primitive);
  document.createScene().addChild(document.createNode(name).setMesh(mesh));
  return Buffer.from(await new NodeIO().writeBinary(document));
}

// A .gltf whose one triangle is Draco-compressed (the extension's JSON; the data is never decoded).
function dracoGltf() {
  return Buffer.from(JSON.stringify({
    asset: { version: '2.0' },
    extensionsUsed: ['KHR_draco_mesh_compression'],
    extensionsRequired: ['KHR_draco_mesh_compression'],
    buffers: [{ byteLength: 4, uri: 'data:application/octet-stream;base64,AAAAAA==' }],
    bufferViews: [{ buffer: 0, byteLength: 4 }],
    accessors: [{ componentType: 5126, count: 3, type: 'VEC3', min: [0, 0, 0], max: [1, 1, 0] }],
    meshes: [{ primitives: [{ attributes: { POSITION: 0 },
      extensions: { KHR_draco_mesh_compression: { bufferView: 0, attributes: { POSITION: 0 } } } }] }],
    nodes: [{ mesh: 0 }],
    scenes: [{ nodes: [0] }],
    scene: 0,
  }));
}

// The 0.1-unit cube of cube.mjs skinned to two joints, as a .glb: a root joint scaled 20× and a tip 0.05 above it,
// both with identity inverse bind matrices; the bottom corners follow the root, the top ones the tip. As
// drawn it spans (0, 0, 0)–(2, 3, 2): ×20, the top also raised by 20 × 0.05.
async function skinnedCubeGlb() {
  const document = new Document();
  const buffer = document.createBuffer();
  const accessor = (type, array) => document.createAccessor().setType(type).setArray(array).setBuffer(buffer);
  const primitive = document.createPrimitive()
    .setAttribute('POSITION', accessor('VEC3', new Float32Array(CUBE_CORNERS.flat())))
    .setAttribute('JOINTS_0', accessor('VEC4', new Uint16Array(CUBE_CORNERS.flatMap((c) => [c[1] > 0 ? 1 : 0, 0, 0, 0]))))
    .setAttribute('WEIGHTS_0', accessor('VEC4', new Float32Array(CUBE_CORNERS.flatMap(() => [1, 0, 0, 0]))))
    .setIndices(accessor('SCALAR', new Uint16Array(CUBE_INDICES)));
  const root = document.createNode('root').setScale([20, 20, 20]);
  const tip = document.createNode('tip').setTranslation([0, 0.05, 0]);
  root.addChild(tip);
  const identity = [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1];
  const skin = document.createSkin('skin').addJoint(root).addJoint(tip).setSkeleton(root)
    .setInverseBindMatrices(accessor('MAT4', new Float32Array([...identity, ...identity])));
  const body = document.createNode('body').setMesh(document.createMesh('cube').addPrimitive(primitive)).setSkin(skin);
  document.createScene().addChild(body).addChild(root);
  return Buffer.from(await new NodeIO().writeBinary(document));
}

// The stats table as { label: [lodkit cell, meshoptimizer cell] }.
function statsTable(page) {
  return page.evaluate(() => Object.fromEntries([...document.querySelectorAll('#stats-body tr')].map((row) => {
    const cells = [...row.cells].map((cell) => cell.textContent);
    return [cells[0], cells.slice(1)];
  })));
}

// Sets the page's files and waits for the message that follows.
async function loadAndReadMessage(page, files) {
  const count = await page.evaluate(() => window.lodkitDemo.messages.length);
  await page.setInputFiles('#file-input', files);
  await page.waitForFunction((n) => window.lodkitDemo.messages.length > n, count, NO_TIMEOUT);
  return page.evaluate(() => window.lodkitDemo.messages.at(-1));
}

test('browser demo: comparison and input checks', { skip: NO_BROWSER }, async (t) => {
  const { page, pageErrors } = await openDemo(t);
  const initial = await waitForRun(page, 0);
  assert.equal(initial.phase, 'done', initial.messages.join('; '));
  const lodkitAvailable = await page.evaluate(() => window.lodkitDemo.lodkitAvailable);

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

  await t.test('a missed target is flagged and both sides are compared at one triangle count', { skip: !lodkitAvailable && 'needs the LODkit wasm package' }, async (t) => {
    const runs = await page.evaluate(() => window.lodkitDemo.runs);
    await page.setInputFiles('#file-input', { name: 'two-spheres.glb', mimeType: 'model/gltf-binary', buffer: await glbOf('two-spheres', twoSpheres()) });
    const run = await waitForRun(page, runs);
    assert.equal(run.phase, 'done', run.messages.join('; '));
    const { stats } = run;
    t.diagnostic(`target ${stats.targetTriangles}: LODkit ${stats.lodkit.triangles}, meshoptimizer ${stats.meshopt.triangles}; ` +
      `equal count ${JSON.stringify(stats.equalCount)}`);
    assert.ok(stats.meshopt.triangles > 1.05 * stats.targetTriangles, 'meshoptimizer was expected to stop short here');
    assert.ok(stats.lodkit.triangles <= stats.targetTriangles);
    assert.equal(stats.meshopt.missedTarget, true);
    assert.equal(stats.lodkit.missedTarget, false);
    const table = await statsTable(page);
    const [lodkitCell, meshoptCell] = table['triangles (target ' + stats.targetTriangles.toLocaleString('en-US') + ')'];
    assert.match(meshoptCell, /missed/);
    assert.doesNotMatch(lodkitCell, /missed/);
    // Equal count: meshoptimizer's own count; LODkit's error there on its curve, below its error at the
    // (smaller) target.
    const { equalCount } = stats;
    assert.equal(equalCount.triangles, stats.meshopt.triangles);
    const rms = (side) => side.measure.geometricRms / side.measure.diagonal;
    assert.ok(Math.abs(equalCount.meshopt - rms(stats.meshopt)) <= 1e-12 * rms(stats.meshopt));
    assert.ok(equalCount.lodkit > 0 && equalCount.lodkit < rms(stats.lodkit), `LODkit at ${equalCount.triangles}: ${equalCount.lodkit}`);
    const lodkitCurve = run.plot.series[0].points.map((p) => p.triangles);
    assert.ok(lodkitCurve.some((n) => n <= equalCount.triangles && n >= 0.99 * equalCount.triangles),
      `the LODkit curve has no point at ${equalCount.triangles}: ${lodkitCurve}`);
    const label = Object.keys(table).find((key) => key.includes(`at ${equalCount.triangles.toLocaleString('en-US')} triangles`));
    assert.ok(label, `no row compares at ${equalCount.triangles} triangles: ${Object.keys(table).join(' | ')}`);
    assert.match(table[label][0], /%/);
    assert.match(table[label][1], /%/);
  });

  await t.test('a negative weight is refused with a message naming it, before anything runs', async () => {
    const before = await page.evaluate(() => ({ runs: window.lodkitDemo.runs, messages: window.lodkitDemo.messages.length }));
    await page.fill('#weight-normal', '-1');
    await page.click('#simplify');
    await page.waitForFunction((n) => window.lodkitDemo.messages.length > n, before.messages, NO_TIMEOUT);
    const messages = await page.evaluate((n) => window.lodkitDemo.messages.slice(n), before.messages);
    assert.equal(messages.length, 1, messages.join(' | '));
    assert.match(messages[0], /normal weight.*-1.*(number ≥ 0|at least 0)/i);
    assert.equal(await page.evaluate(() => window.lodkitDemo.runs), before.runs, 'a run started with a negative weight');
    assert.equal(await page.getAttribute('#weight-normal', 'aria-invalid'), 'true');
    await page.fill('#weight-normal', '1');
    await page.click('#simplify');
    const run = await waitForRun(page, before.runs);
    assert.equal(run.phase, 'done');
    assert.equal(await page.getAttribute('#weight-normal', 'aria-invalid'), null);
  });

  await t.test('a Draco-compressed file is refused in plain words, with how to decompress it', async () => {
    const message = await loadAndReadMessage(page, { name: 'draco.gltf', mimeType: 'model/gltf+json', buffer: dracoGltf() });
    assert.match(message, /draco\.gltf/);
    assert.match(message, /Draco/);
    assert.match(message, /not supported/);
    assert.match(message, /gltf-transform/);
    assert.doesNotMatch(message, /DRACOLoader/);
  });

  await t.test('errors are shown with their units: normals in degrees, own estimates relative to the diagonal', async () => {
    const runs = await page.evaluate(() => window.lodkitDemo.runs);
    await page.click('#load-default');
    const run = await waitForRun(page, runs);
    assert.equal(run.phase, 'done');
    const table = await statsTable(page);
    const labels = Object.keys(table);
    const own = labels.find((label) => label.startsWith('own error estimate'));
    assert.match(own, /% of diagonal/);
    for (const cell of table[own]) assert.match(cell, /^\d[\d.e+-]* %$/);
    if (!lodkitAvailable) return;
    const normal = labels.find((label) => label.startsWith('normal'));
    assert.ok(normal, labels.join(' | '));
    for (const cell of table[normal]) {
      assert.match(cell, /\d+(\.\d+)?° mean/);
      assert.match(cell, /\d+(\.\d+)?° max/);
      assert.doesNotMatch(cell, /2\.000/);
    }
  });

  await t.test('a skinned model is simplified in the shape it is drawn in, not at its raw positions', async () => {
    const runs = await page.evaluate(() => window.lodkitDemo.runs);
    await page.setInputFiles('#file-input', { name: 'skinned-cube.glb', mimeType: 'model/gltf-binary', buffer: await skinnedCubeGlb() });
    const run = await waitForRun(page, runs);
    assert.equal(run.phase, 'done', run.messages.join('; '));
    assert.equal(run.model, 'skinned-cube.glb');
    const box = await page.evaluate(() => window.lodkitDemo.model.box);
    [[0, 0, 0], [2, 3, 2]].forEach((corner, end) => corner.forEach((value, k) => {
      const got = end === 0 ? box.min[k] : box.max[k];
      assert.ok(Math.abs(got - value) < 1e-5, `bounding box ${JSON.stringify(box)}, expected (0, 0, 0)–(2, 3, 2)`);
    }));
    assert.deepEqual(pageErrors, []);
  });
});
