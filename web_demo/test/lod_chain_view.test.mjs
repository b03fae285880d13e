// lod_chain_view.test.mjs — the LOD chain's reading and level choice on hand-written glTF JSON, with
// exact answers.

import { test } from 'node:test';
import assert from 'node:assert/strict';
import { activeEntry, chainHosts, entryBytes, jsonAtEntry, parseGlb, screenCoverage, writeGlb } from '../src/lod_chain_view.mjs';

// A host node 0 (mesh 0, 12 triangles) in the scene, with levels 2 and 5 written as nodes 1 and 2
// (meshes 1 and 2, 4 and 1 triangles), as pipeline/src/gltf_writer.cpp writes them.
function chainJson() {
  const accessor = (count, type, componentType) => ({ count, type, componentType });
  return {
    asset: { version: '2.0' },
    extensionsUsed: ['MSFT_lod'],
    scene: 0,
    scenes: [{ nodes: [0] }],
    nodes: [
      { name: 'hull', mesh: 0, extensions: { MSFT_lod: { ids: [1, 2] } }, extras: { MSFT_screencoverage: [0.5, 0.1, 0] } },
      { name: 'hull_LOD2', mesh: 1 },
      { name: 'hull_LOD5', mesh: 2 },
    ],
    meshes: [0, 1, 2].map((m) => ({ primitives: [{ indices: 2 * m, attributes: { POSITION: 2 * m + 1 } }] })),
    accessors: [
      accessor(36, 'SCALAR', 5123), accessor(8, 'VEC3', 5126),
      accessor(12, 'SCALAR', 5123), accessor(5, 'VEC3', 5126),
      accessor(3, 'SCALAR', 5121), accessor(3, 'VEC3', 5126),
    ],
  };
}

test('a host lists its entries with their level numbers and thresholds', () => {
  assert.deepEqual(chainHosts(chainJson()), [{
    node: 0, name: 'hull', mesh: 0,
    entries: [
      { level: 0, node: 0, mesh: 0, threshold: 0.5 },
      { level: 2, node: 1, mesh: 1, threshold: 0.1 },
      { level: 5, node: 2, mesh: 2, threshold: 0 },
    ],
  }]);
});

test('each entry is drawn by the host, without MSFT_lod, and counts its accessors\' bytes', () => {
  const json = chainJson();
  const atOne = jsonAtEntry(json, 1);
  assert.equal(atOne.nodes[0].mesh, 1);
  assert.equal(atOne.nodes[0].extensions.MSFT_lod, undefined);
  assert.equal(atOne.extensionsUsed, undefined);
  assert.equal(json.nodes[0].mesh, 0, 'the input is left alone');
  assert.equal(jsonAtEntry(json, 7).nodes[0].mesh, 2, 'past its last entry a host stays at its last');
  assert.equal(entryBytes(json, 0), 36 * 2 + 8 * 12);
  assert.equal(entryBytes(json, 1), 12 * 2 + 5 * 12);
  assert.equal(entryBytes(json, 2), 3 * 1 + 3 * 12);
});

test('a GLB written and read again has the same JSON and binary chunk', () => {
  const bin = new Uint8Array([1, 2, 3, 4, 5, 6]);
  const bytes = writeGlb(chainJson(), bin);
  assert.equal(bytes.byteLength % 4, 0);
  assert.equal(new DataView(bytes.buffer).getUint32(8, true), bytes.byteLength);
  const read = parseGlb(bytes);
  assert.deepEqual(read.json, chainJson());
  assert.deepEqual([...read.bin.subarray(0, 6)], [...bin]);
});

test('the entry shown is the first whose threshold the coverage exceeds', () => {
  const thresholds = [0.5, 0.1, 0];
  assert.equal(activeEntry(thresholds, 2), 0);
  assert.equal(activeEntry(thresholds, 0.51), 0);
  assert.equal(activeEntry(thresholds, 0.5), 1, 'at the threshold itself the next entry is good enough');
  assert.equal(activeEntry(thresholds, 0.2), 1);
  assert.equal(activeEntry(thresholds, 0.1), 2);
  assert.equal(activeEntry(thresholds, 0), 2, 'the last entry is never culled');
  // Issue 16's colour grid: thresholds [1, 1, 1, 1, 1, 0] show the last level at any coverage up to 1.
  assert.equal(activeEntry([1, 1, 1, 1, 1, 0], 1), 5);
});

test('screen coverage of a sphere: its silhouette against the field of view', () => {
  const fov = Math.PI / 2; // tan(fov / 2) = 1
  assert.ok(Math.abs(screenCoverage(3, 5, fov) - 0.75) < 1e-12); // r / √(d² − r²) = 3 / 4
  assert.equal(screenCoverage(1, 1, fov), Infinity);
  assert.ok(screenCoverage(1, 10, fov) > screenCoverage(1, 20, fov));
});
