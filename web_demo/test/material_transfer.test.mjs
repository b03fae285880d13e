// material_transfer.test.mjs — materials sent as plain values and built again (the model worker → the
// page): every value three keeps, including those behind accessors ('_alphaTest' behind alphaTest),
// colours, vectors and texture references with their sampling fields.

import { test } from 'node:test';
import assert from 'node:assert/strict';
import * as THREE from 'three';
import { receiveMaterials, sendMaterials } from '../src/material_transfer.mjs';

test('a physical material comes back with its values, colours, vectors and textures', async () => {
  const texture = new THREE.Texture();
  texture.channel = 1;
  texture.colorSpace = THREE.SRGBColorSpace;
  texture.repeat.set(2, 3);
  texture.flipY = false;
  const material = new THREE.MeshPhysicalMaterial({
    name: 'coat', color: new THREE.Color(0.25, 0.5, 1), roughness: 0.3, metalness: 0.7, alphaTest: 0.4,
    clearcoat: 0.8, transmission: 0.2, side: THREE.DoubleSide, map: texture, aoMap: texture,
    normalScale: new THREE.Vector2(0.5, -0.5),
  });
  const sent = await sendMaterials([material, new THREE.MeshBasicMaterial({ name: 'plain' })]);
  const copy = structuredClone({ materials: sent.materials, textures: sent.textures });
  const [coat, plain] = receiveMaterials(copy);
  assert.ok(coat.isMeshPhysicalMaterial);
  assert.equal(coat.name, 'coat');
  assert.deepEqual(coat.color.toArray(), [0.25, 0.5, 1]);
  for (const key of ['roughness', 'metalness', 'alphaTest', 'clearcoat', 'transmission', 'side']) {
    assert.equal(coat[key], material[key], key);
  }
  assert.deepEqual(coat.normalScale.toArray(), [0.5, -0.5]);
  assert.equal(coat.map, coat.aoMap, 'one texture used twice stays one');
  assert.equal(coat.map.channel, 1);
  assert.equal(coat.map.colorSpace, THREE.SRGBColorSpace);
  assert.equal(coat.map.flipY, false);
  assert.deepEqual(coat.map.repeat.toArray(), [2, 3]);
  assert.ok(plain.isMeshBasicMaterial);
  assert.equal(plain.name, 'plain');
});
