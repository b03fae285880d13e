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

// Two one-triangle primitives, each with its own material: a at the origin, b under a node turned 90°
// about z (x → y). b has tangents (+x, handedness −1) and a second UV set, a has neither.
//
//   a: (0,0,0) (1,0,0) (0,1,0)        b: the same triangle, turned
test('each primitive keeps its vertices, its ranges and its material; tangents turn, TEXCOORD_1 is kept', () => {
  const triangle = () => {
    const geometry = new THREE.BufferGeometry();
    geometry.setAttribute('position', new THREE.Float32BufferAttribute([0, 0, 0, 1, 0, 0, 0, 1, 0], 3));
    geometry.setAttribute('normal', new THREE.Float32BufferAttribute([0, 0, 1, 0, 0, 1, 0, 0, 1], 3));
    geometry.setAttribute('uv', new THREE.Float32BufferAttribute([0, 0, 1, 0, 0, 1], 2));
    geometry.setIndex([0, 1, 2]);
    return geometry;
  };
  const red = new THREE.MeshStandardMaterial({ name: 'red' });
  const blue = new THREE.MeshStandardMaterial({ name: 'blue' });
  const a = new THREE.Mesh(triangle(), red);
  const b = new THREE.Mesh(triangle(), blue);
  b.geometry.setAttribute('tangent', new THREE.Float32BufferAttribute([1, 0, 0, -1, 1, 0, 0, -1, 1, 0, 0, -1], 4));
  b.geometry.setAttribute('uv1', new THREE.Float32BufferAttribute([0.5, 0.5, 0.75, 0.5, 0.5, 0.75], 2));
  const turned = new THREE.Group();
  turned.rotation.z = Math.PI / 2;
  turned.add(b);
  const scene = new THREE.Group();
  scene.add(a, turned);
  const flat = flattenScene(scene);
  assert.deepEqual(flat.layout.map((group) => group.name), ['normal', 'tangent', 'uv', 'uv1']);
  assert.deepEqual(flat.materials.map((material) => material.name), ['red', 'blue']);
  assert.deepEqual(flat.primitives.map(({ object, ...range }) => range), [
    { vertexStart: 0, vertexCount: 3, indexStart: 0, indexCount: 3, material: 0 },
    { vertexStart: 3, vertexCount: 3, indexStart: 3, indexCount: 3, material: 1 },
  ]);
  assert.deepEqual([...flat.indices], [0, 1, 2, 3, 4, 5]);
  const vertex = (v) => [...flat.attributes.subarray(v * flat.attributeStride, (v + 1) * flat.attributeStride)];
  // normal 3, tangent 4, uv 2, uv1 2. a: tangent +x, +1 and uv1 0 (neutral); b: tangent turned to +y, w −1.
  close(vertex(1).slice(3, 6), [1, 0, 0], 1e-7, 'a tangent');
  assert.equal(vertex(1)[6], 1);
  assert.deepEqual(vertex(1).slice(9), [0, 0]);
  close(vertex(4).slice(3, 6), [0, 1, 0], 1e-7, 'b tangent');
  assert.equal(vertex(4)[6], -1);
  assert.deepEqual(vertex(4).slice(7, 11), [1, 0, 0.75, 0.5]);
  close([...flat.positions.subarray(12, 15)], [0, 1, 0], 1e-7, 'b vertex 1');
});
