// demo_comparison.test.mjs — end-to-end tests of the browser demo's comparison, for the bugs of issue 16
// (each failed before its fix): a new model clears the previous plot; a simplifier that stops short of
// the target is flagged and both are compared at one triangle count. Same browser set-up as
// demo.test.mjs (browser.mjs).

import { test } from 'node:test';
import assert from 'node:assert/strict';
import path from 'node:path';
import { Document, NodeIO } from '@gltf-transform/core';
import { NO_BROWSER, TEST_DATA, openDemo, waitForRun } from './browser.mjs';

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

// The stats table as { label: [lodkit cell, meshoptimizer cell] }.
function statsTable(page) {
  return page.evaluate(() => Object.fromEntries([...document.querySelectorAll('#stats-body tr')].map((row) => {
    const cells = [...row.cells].map((cell) => cell.textContent);
    return [cells[0], cells.slice(1)];
  })));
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
});
