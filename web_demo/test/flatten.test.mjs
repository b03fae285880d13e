// flatten.test.mjs — flattenScene on hand-built three.js scenes: a skinned mesh is baked with its skin
// applied, as three.js itself places its vertices (SkinnedMesh.applyBoneTransform), not at its raw
// positions.

import { test } from 'node:test';
import assert from 'node:assert/strict';
import * as THREE from 'three';
import { flattenScene } from '../src/flatten.mjs';
import { CUBE_CORNERS, CUBE_INDICES } from './cube.mjs';

// The cube of cube.mjs, each corner with the normal pointing away from the cube's centre.
function cubeGeometry() {
  const geometry = new THREE.BufferGeometry();
  geometry.setAttribute('position', new THREE.Float32BufferAttribute(CUBE_CORNERS.flat(), 3));
  const normals = CUBE_CORNERS.map((c) => new THREE.Vector3(c[0] - 0.05, c[1] - 0.05, c[2] - 0.05).normalize().toArray());
  geometry.setAttribute('normal', new THREE.Float32BufferAttribute(normals.flat(), 3));
  geometry.setIndex(CUBE_INDICES);
  return geometry;
}

// The cube skinned to two joints: a root scaled 20× and turned 90° about y, and a tip 0.05 above it
// turned 30° about z. Corners 0–3 follow the root, 4–6 the tip, 7 half each. Inverse bind matrices:
// identity for the root, the tip's rest offset undone for the tip.
function skinnedCube() {
  const geometry = cubeGeometry();
  geometry.setAttribute('skinIndex', new THREE.Uint16BufferAttribute([0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0,
    1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0], 4));
  geometry.setAttribute('skinWeight', new THREE.Float32BufferAttribute([1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0,
    1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 0.5, 0.5, 0, 0], 4));
  const root = new THREE.Bone();
  root.scale.setScalar(20);
  root.rotation.y = Math.PI / 2;
  const tip = new THREE.Bone();
  tip.position.set(0, 0.05, 0);
  tip.rotation.z = Math.PI / 6;
  root.add(tip);
  const mesh = new THREE.SkinnedMesh(geometry, new THREE.MeshStandardMaterial());
  const scene = new THREE.Group();
  scene.add(mesh, root);
  scene.updateMatrixWorld(true);
  mesh.bind(new THREE.Skeleton([root, tip], [new THREE.Matrix4(), new THREE.Matrix4().makeTranslation(0, -0.05, 0)]), new THREE.Matrix4());
  return { scene, mesh };
}

function close(actual, expected, tolerance, what) {
  for (let k = 0; k < 3; k++) {
    assert.ok(Math.abs(actual[k] - expected[k]) <= tolerance, `${what}: got ${actual.join(', ')}, expected ${expected.join(', ')}`);
  }
}

test('a skinned mesh is baked where three.js draws it, not at its raw positions', () => {
  const { scene, mesh } = skinnedCube();
  const flat = flattenScene(scene);
  assert.equal(flat.vertexCount, 8);
  const position = mesh.geometry.getAttribute('position');
  for (let v = 0; v < 8; v++) {
    const drawn = mesh.applyBoneTransform(v, new THREE.Vector3().fromBufferAttribute(position, v)).applyMatrix4(mesh.matrixWorld);
    close([...flat.positions.subarray(3 * v, 3 * v + 3)], drawn.toArray(), 1e-5, `vertex ${v}`);
  }
  // Corner 0 stays at the origin; corner 2 (0.1, 0, 0.1) follows the root: ×20, then x → −z, z → x.
  close([...flat.positions.subarray(6, 9)], [2, 0, -2], 1e-5, 'corner 2');
});

test('a skinned mesh\'s normals turn with its joints', () => {
  const { scene, mesh } = skinnedCube();
  const flat = flattenScene(scene);
  assert.deepEqual(flat.layout, [{ kind: 'normal', width: 3, name: 'normal' }]);
  const normal = mesh.geometry.getAttribute('normal');
  const rootTurn = new THREE.Matrix4().makeRotationY(Math.PI / 2);
  const tipTurn = new THREE.Matrix4().makeRotationY(Math.PI / 2).multiply(new THREE.Matrix4().makeRotationZ(Math.PI / 6));
  for (let v = 0; v < 7; v++) {
    const expected = new THREE.Vector3().fromBufferAttribute(normal, v).transformDirection(v < 4 ? rootTurn : tipTurn);
    close([...flat.attributes.subarray(3 * v, 3 * v + 3)], expected.toArray(), 1e-6, `normal ${v}`);
  }
  const blended = new THREE.Vector3(...flat.attributes.subarray(21, 24));
  assert.ok(Math.abs(blended.length() - 1) < 1e-6, `normal 7 has length ${blended.length()}`);
});

test('a mesh without a skin is baked with its world matrix', () => {
  const mesh = new THREE.Mesh(cubeGeometry(), new THREE.MeshStandardMaterial());
  mesh.position.set(1, 2, 3);
  mesh.scale.setScalar(10);
  const flat = flattenScene(mesh);
  close([...flat.positions.subarray(18, 21)], [2, 3, 4], 1e-6, 'corner 6');
});
