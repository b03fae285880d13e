// gltf-transform's simplify({simplifier: LodkitSimplifier}) takes our meshoptimizer-shaped object
// unchanged, and what it writes validates with the Khronos glTF validator.

import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { test } from 'node:test';

import { NodeIO } from '@gltf-transform/core';
import { simplify, weld } from '@gltf-transform/functions';
import validator from 'gltf-validator';

import { loadLodkit } from './load.mjs';
import { grid, sharedFile } from './meshes.mjs';

const { lodkit, skip } = await loadLodkit();

function triangleCount(document) {
  let triangles = 0;
  for (const mesh of document.getRoot().listMeshes()) {
    for (const primitive of mesh.listPrimitives()) {
      const indices = primitive.getIndices();
      if (primitive.getMode() === 4) triangles += (indices ? indices.getCount() : primitive.getAttribute('POSITION').getCount()) / 3;
    }
  }
  return triangles;
}

async function validate(bytes, name) {
  const report = await validator.validateBytes(bytes, { uri: name, maxIssues: 50 });
  const errors = report.issues.messages.filter((issue) => issue.severity === 0).map((issue) => `${issue.code} ${issue.pointer}: ${issue.message}`);
  assert.equal(report.issues.numErrors, 0, `${name}: gltf-validator errors:\n${errors.join('\n')}`);
}

for (const asset of ['2CylinderEngine.glb', 'BoxTextured.glb']) {
  test(`gltf-transform simplify with LodkitSimplifier on ${asset} validates`, { skip }, async (t) => {
    const file = sharedFile(`gltf/${asset}`);
    if (file === null) assert.fail(`tests/data/gltf/${asset} is missing`);
    await lodkit.ready;
    const io = new NodeIO();
    const document = await io.readBinary(new Uint8Array(readFileSync(file)));
    await document.transform(weld());
    const before = triangleCount(document);
    await document.transform(simplify({ simplifier: lodkit.LodkitSimplifier, ratio: 0.5, error: 0.01 }));
    const after = triangleCount(document);
    const glb = await io.writeBinary(document);
    await validate(glb, asset);
    assert.ok(after > 0, 'everything was removed');
    assert.ok(after <= before, `${after} triangles after, ${before} before`);
    if (asset === '2CylinderEngine.glb') assert.ok(after < 0.9 * before, `only ${before - after} of ${before} triangles removed`);
    t.diagnostic(`${asset}: ${before} → ${after} triangles`);
  });
}

test('LodkitSimplifier: output indices name input vertices, and an index-split seam stays split', { skip }, async () => {
  await lodkit.ready;
  // A 16 × 16 grid whose column x = 0.5 is split: faces left of it use the original vertices, faces
  // right of it use copies at the same positions — a UV seam as an index buffer shows it when
  // gltf-transform passes positions only. Every output face must stay on one side.
  const n = 16;
  const { indices, positions } = grid(n);
  const vertexCount = positions.length / 3;
  const column = n / 2;
  const copyOf = new Map();
  const extra = [];
  for (let y = 0; y <= n; ++y) {
    const original = y * (n + 1) + column;
    copyOf.set(original, vertexCount + extra.length / 3);
    extra.push(...positions.subarray(original * 3, original * 3 + 3));
  }
  const allPositions = new Float32Array([...positions, ...extra]);
  const split = indices.slice();
  for (let i = 0; i < split.length; i += 3) {
    const face = [...split.subarray(i, i + 3)];
    const onRight = face.some((v) => v % (n + 1) > column);
    if (onRight) for (let k = 0; k < 3; ++k) split[i + k] = copyOf.get(face[k]) ?? face[k];
  }
  const isRight = (v) => v >= vertexCount || v % (n + 1) > column;

  const [output, error] = lodkit.LodkitSimplifier.simplify(split, allPositions, 3, Math.floor(split.length / 5 / 3) * 3, 1, []);
  assert.equal(output.length % 3, 0);
  assert.ok(output.length < split.length / 2, `only ${split.length - output.length} of ${split.length} indices removed`);
  assert.ok(Number.isFinite(error) && error >= 0);
  for (let i = 0; i < output.length; i += 3) {
    const face = [...output.subarray(i, i + 3)];
    assert.ok(face.every((v) => v < allPositions.length / 3), `face ${face} names a vertex that does not exist`);
    assert.equal(new Set(face.map(isRight)).size, 1, `face ${face} mixes both sides of the seam`);
  }
});

test('LodkitSimplifier: compactMesh and getScale behave like meshoptimizer', async () => {
  const { MeshoptSimplifier } = await import('meshoptimizer');
  await MeshoptSimplifier.ready;
  const theirs = new Uint32Array([5, 9, 2, 2, 9, 7]);
  const ours = theirs.slice();
  const shaped = skip ? null : lodkit.LodkitSimplifier;
  if (shaped === null) return;
  assert.deepEqual(shaped.compactMesh(ours), MeshoptSimplifier.compactMesh(theirs));
  assert.deepEqual(ours, theirs);
  const positions = new Float32Array([0, 0, 0, 9, 9, 9, 3, -1, 2, 9, 9, 9]);
  assert.equal(shaped.getScale(positions, 6), MeshoptSimplifier.getScale(positions, 6));
  assert.throws(() => shaped.simplifyPoints(positions, 3, 1), { code: 'Unsupported' });
  assert.equal(shaped.supported, true);
});
