// WASM = native: the module's output equals the native build's (the same C layer, g++ instead of em++)
// byte for byte, for the same input and options, on the shared meshes; bad inputs are refused with the
// same codes and messages.

import assert from 'node:assert/strict';
import { test } from 'node:test';

import { loadLodkit } from './load.mjs';
import { grid, readObj, readOff, sharedFile, withNormalsAndColors } from './meshes.mjs';
import { NATIVE_VECTORIZES_EIGEN, bytesOf, referenceHelper, runReference } from './reference.mjs';

const { lodkit, skip: moduleMissing } = await loadLodkit();
const helper = referenceHelper();
const skip = moduleMissing ?? (helper === null ? 'build/native/wasm/lodkit_wasm_reference is absent: run the native build' : false);

// Status names in lodkit::StatusCode order (core/include/lodkit/status.h).
const STATUS_NAMES = ['Ok', 'InvalidArgument', 'SizeMismatch', 'IndexOutOfRange', 'NonFinite', 'TooManyAttributes', 'Cancelled', 'EmptyMesh'];

function loadMesh(name) {
  const file = sharedFile(`meshes/${name}`);
  if (file === null) return null;
  return name.endsWith('.obj') ? readObj(file) : withNormalsAndColors(readOff(file));
}

function nativeSimplify(mesh, options) {
  return runReference(helper, 'simplify', options, {
    indices: mesh.indices,
    positions: mesh.positions,
    attributes: options.attributeLayout ? mesh.attributes : null,
  });
}

function assertSameSimplification(wasm, native, label) {
  assert.equal(native.status, 0, `${label}: native failed: ${native.message}`);
  assert.deepEqual(bytesOf(wasm.indices), native.arrays.indices, `${label}: indices differ`);
  assert.deepEqual(bytesOf(wasm.positions), native.arrays.positions, `${label}: positions differ`);
  assert.deepEqual(wasm.attributes ? bytesOf(wasm.attributes) : new Uint8Array(0), native.arrays.attributes, `${label}: attributes differ`);
  assert.deepEqual(bytesOf(wasm.sourceVertex), native.arrays.sourceVertex, `${label}: sourceVertex differs`);
  assert.equal(wasm.error, native.error, `${label}: error differs`);
  assert.deepEqual(wasm.report, native.report, `${label}: report differs`);
}

const CASES = [
  { mesh: 'bunny00.off', options: { ratio: 0.1 } },
  { mesh: 'bunny00.off', options: { ratio: 0.01, metric: 'gh98', memoryless: false } },
  { mesh: 'fandisk.off', options: { ratio: 0.1, preserveVolume: false } },
  { mesh: 'armadillo.off', options: { ratio: 0.05 } },
  { mesh: 'cow.off', options: { ratio: 0.1, metric: 'gh97' } },
  { mesh: 'mesh_with_border.off', options: { ratio: 0.2, lockBorder: true } },
  { mesh: 'mesh_with_border.off', options: { ratio: 0.05, keepStraightBorders: false } },
  { mesh: 'pirate.obj', options: { ratio: 0.1 } },
  { mesh: 'pirate.obj', options: { ratio: 0.25, placement: 'endpoints', keepInputVertices: true } },
  { mesh: 'cow.off', options: { ratio: 0.02, placement: 'endpoints' } },
  { mesh: 'cow.off', options: { ratio: 0.02, placement: 'endpoints', refineEndpoints: false } },
  { mesh: 'fandisk.off', options: { ratio: 0.1, placement: 'endpoints', keepInputVertices: true, weights: { normal: 1, color: 1 }, meshoptWeights: true } },
  { mesh: 'bunny00.off', options: { ratio: 0.1, attributeFit: true } },
  { mesh: 'pirate.obj', options: { ratio: 0.05, attributeFit: true, keepInputVertices: true } },
];

for (const { mesh: name, options } of CASES) {
  for (const withAttributes of [false, true]) {
    const label = `${name} ${JSON.stringify(options)}${withAttributes ? ' with attributes' : ' geometry only'}`;
    test(`simplify equals native: ${label}`, { skip, todo: NATIVE_VECTORIZES_EIGEN }, async (t) => {
      await lodkit.ready; // reloaded if an earlier case aborted the module
      const mesh = loadMesh(name);
      if (mesh === null) assert.fail(`tests/data/meshes/${name} is missing`);
      const fullOptions = withAttributes ? { ...options, attributeLayout: mesh.attributeLayout } : options;
      const wasm = lodkit.simplify(mesh.indices, mesh.positions, withAttributes ? mesh.attributes : null, fullOptions);
      const native = nativeSimplify(mesh, fullOptions);
      assertSameSimplification(wasm, native, label);
      assert.ok(wasm.indices.length > 0 && wasm.indices.length < mesh.indices.length, `${label}: nothing was simplified`);
    });
  }
}

// Meshes of 200,000 faces and more go through the region path (core/src/region_simplify.h): its
// partition, passes and stitching must give WASM's single thread the bytes of native's threads.
test('simplify equals native on a 211,250-face bumpy grid with normals and colours (the region path)', { skip, todo: NATIVE_VECTORIZES_EIGEN }, async () => {
  await lodkit.ready;
  const mesh = withNormalsAndColors(grid(325, 0.05));
  for (const ratio of [0.1, 0.01]) {
    const options = { ratio, attributeLayout: mesh.attributeLayout };
    const wasm = lodkit.simplify(mesh.indices, mesh.positions, mesh.attributes, options);
    assertSameSimplification(wasm, nativeSimplify(mesh, options), `bumpy grid at ${ratio}`);
  }
});

test('measure equals native on bunny00 at 10 % with normals and colours', { skip }, async (t) => {
  await lodkit.ready;
  const mesh = loadMesh('bunny00.off');
  if (mesh === null) assert.fail('tests/data/meshes/bunny00.off is missing');
  const simplified = lodkit.simplify(mesh.indices, mesh.positions, mesh.attributes, { ratio: 0.1, attributeLayout: mesh.attributeLayout });
  const a = { indices: mesh.indices, positions: mesh.positions, attributes: mesh.attributes, attributeLayout: mesh.attributeLayout };
  const b = { indices: simplified.indices, positions: simplified.positions, attributes: simplified.attributes, attributeLayout: mesh.attributeLayout };
  const options = { samples: 50000, seed: 7 };
  const wasm = lodkit.measure(a, b, options);
  const native = runReference(helper, 'measure', { ...options, originalLayout: a.attributeLayout, simplifiedLayout: b.attributeLayout }, {
    originalIndices: a.indices, originalPositions: a.positions, originalAttributes: a.attributes,
    simplifiedIndices: b.indices, simplifiedPositions: b.positions, simplifiedAttributes: b.attributes,
  });
  assert.equal(native.status, 0, native.message);
  // measure.h: angles go through the C library's atan2, whose last bit may differ between platforms
  // (glibc natively, musl in WASM); every other figure is plain IEEE arithmetic and must be identical.
  const withoutAngles = (report) => ({
    ...report,
    attributes: report.attributes.map(({ meanAngleDeg, maxAngleDeg, ...rest }) => rest),
  });
  assert.deepEqual(withoutAngles(wasm), withoutAngles(native.report));
  wasm.attributes.forEach((deviation, i) => {
    if (deviation.meanAngleDeg === undefined) return;
    const other = native.report.attributes[i];
    assert.ok(Math.abs(deviation.meanAngleDeg - other.meanAngleDeg) <= 1e-12 * Math.max(1, other.meanAngleDeg), 'mean angle');
    assert.ok(Math.abs(deviation.maxAngleDeg - other.maxAngleDeg) <= 1e-12 * Math.max(1, other.maxAngleDeg), 'max angle');
  });
  assert.ok(wasm.geometricRms > 0 && wasm.geometricRms < 0.01 * wasm.diagonal);
});

// Each bad input: what the caller passes, and the code both builds must answer with.
const square = { indices: new Uint32Array([0, 1, 2, 0, 2, 3]), positions: new Float32Array([0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0]) };
const BAD_INPUTS = [
  { name: 'an index out of range', indices: new Uint32Array([0, 1, 2, 0, 2, 4]), positions: square.positions, code: 'IndexOutOfRange' },
  { name: 'an index count not a multiple of 3', indices: new Uint32Array([0, 1, 2, 0]), positions: square.positions, code: 'SizeMismatch' },
  { name: 'a NaN position', indices: square.indices, positions: new Float32Array([0, 0, 0, 1, NaN, 0, 1, 1, 0, 0, 1, 0]), code: 'NonFinite' },
  { name: 'an infinite attribute', indices: square.indices, positions: square.positions, attributes: new Float32Array([0, 0, 1, 0, Infinity, 0, 1, 1]),
    options: { attributeLayout: [{ kind: 'texcoord', width: 2 }] }, code: 'NonFinite' },
  { name: 'positions not a multiple of 3', indices: square.indices, positions: new Float32Array(11), code: 'SizeMismatch' },
  { name: 'attributes of the wrong length', indices: square.indices, positions: square.positions, attributes: new Float32Array(7),
    options: { attributeLayout: [{ kind: 'texcoord', width: 2 }] }, code: 'SizeMismatch' },
  { name: 'a ratio above 1', indices: square.indices, positions: square.positions, options: { ratio: 1.5 }, code: 'InvalidArgument' },
  { name: 'an unknown metric', indices: square.indices, positions: square.positions, options: { metric: 'qslim' }, code: 'InvalidArgument' },
  { name: 'an unknown attribute kind', indices: square.indices, positions: square.positions, attributes: new Float32Array(8),
    options: { attributeLayout: [{ kind: 'uv', width: 2 }] }, code: 'InvalidArgument' },
  { name: 'more attributes than GH98 takes', indices: square.indices, positions: square.positions, attributes: new Float32Array(4 * 17),
    options: { metric: 'gh98', attributeLayout: [{ kind: 'generic', width: 16 }, { kind: 'generic', width: 1 }] }, code: 'TooManyAttributes' },
];

for (const bad of BAD_INPUTS) {
  test(`bad input refused like native: ${bad.name}`, { skip }, async () => {
    await lodkit.ready;
    const options = bad.options ?? {};
    let thrown = null;
    try {
      lodkit.simplify(bad.indices, bad.positions, bad.attributes ?? null, options);
    } catch (error) {
      thrown = error;
    }
    const native = runReference(helper, 'simplify', options, { indices: bad.indices, positions: bad.positions, attributes: bad.attributes ?? null });
    assert.ok(thrown instanceof lodkit.LodkitError, `WASM accepted ${bad.name}`);
    assert.equal(STATUS_NAMES[native.status], bad.code, `native: ${native.message}`);
    assert.equal(thrown.code, bad.code);
    assert.equal(thrown.message, native.message);
    assert.ok(thrown.message.length > 10, 'the message says something');
  });
}

test('refineEndpoints moves vertices with endpoint placement only, and can be turned off', { skip }, async (t) => {
  await lodkit.ready;
  const mesh = loadMesh('cow.off');
  if (mesh === null) assert.fail('tests/data/meshes/cow.off is missing');
  const run = (options) => lodkit.simplify(mesh.indices, mesh.positions, null, { ratio: 0.02, ...options }).report.refinedVertices;
  assert.ok(run({ placement: 'endpoints' }) > 0);
  assert.equal(run({ placement: 'endpoints', refineEndpoints: false }), 0);
  assert.equal(run({}), 0);
});

test('meshoptWeights scales the given weights and reports the α used', { skip }, async (t) => {
  await lodkit.ready;
  const mesh = loadMesh('cow.off');
  if (mesh === null) assert.fail('tests/data/meshes/cow.off is missing');
  const layout = mesh.attributeLayout;
  const run = (options) => lodkit.simplify(mesh.indices, mesh.positions, mesh.attributes, { ratio: 0.1, attributeLayout: layout, ...options }).report.attributeWeights;
  const given = layout.map(() => 1);
  const scaled = run({ weights: given, meshoptWeights: true });
  assert.ok(scaled.every((alpha) => alpha > 0 && alpha < 1), `α ${scaled} should be below the weight 1 on a fine mesh`);
  assert.ok(scaled.every((alpha) => alpha === scaled[0]), 'one factor for every group');
  assert.deepEqual(run({ weights: given }), given);
  assert.deepEqual(run({ meshoptWeights: true }), run({}), 'the defaults are α and stay as they are');
});

test('attributeFit changes the attributes only; allowSloppy and permissive reach the core', { skip }, async (t) => {
  await lodkit.ready;
  const mesh = loadMesh('cow.off');
  if (mesh === null) assert.fail('tests/data/meshes/cow.off is missing');
  const run = (options) =>
    lodkit.simplify(mesh.indices, mesh.positions, mesh.attributes, { ratio: 0.05, attributeLayout: mesh.attributeLayout, ...options });
  const placed = run({});
  const fitted = run({ attributeFit: true });
  assert.equal(placed.report.attributesFitted, false);
  assert.equal(fitted.report.attributesFitted, true);
  assert.deepEqual(bytesOf(fitted.indices), bytesOf(placed.indices));
  assert.deepEqual(bytesOf(fitted.positions), bytesOf(placed.positions));
  assert.notDeepEqual(bytesOf(fitted.attributes), bytesOf(placed.attributes));
  assert.equal(run({ attributeFit: true, placement: 'endpoints' }).report.attributesFitted, false, 'endpoint placement keeps input vertices');

  // A grid with locked borders cannot reach 1/20 by collapses: allowSloppy finishes it by clustering.
  const square = grid(33);
  const sloppy = (allowSloppy) =>
    lodkit.simplify(square.indices, square.positions, null, { ratio: 0.05, lockBorder: true, allowSloppy }).report;
  assert.equal(sloppy(false).clustered, false);
  assert.equal(sloppy(true).clustered, true);
  // permissive is read (a wrong type is refused by the C layer, so it got there).
  assert.throws(() => run({ permissive: 'yes' }), /permissive/);
});
