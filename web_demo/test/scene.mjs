// scene.mjs — a generated .glb that holds what a real scene holds and the demo used to lose (issue 16,
// bugs 2 and 4): a node hierarchy, one mesh of two primitives with their own materials, tangents and
// TEXCOORD_1 (its red material's occlusion map reads TEXCOORD_1, as in Khronos' BoxTexcoords, so a
// primitive without it fails validation with MESH_PRIMITIVE_TOO_FEW_TEXCOORDS), and a skinned mesh with
// two joints and an animation.
//
//   assembly (translation 0, 0.5, 0)
//   ├── globe: mesh 'globe' — primitive 0 the northern half (material 'red', textured),
//   │                          primitive 1 the southern half (material 'blue')
//   ├── arm: mesh 'arm' (material 'green'), skinned to shoulder → elbow
//   └── shoulder (joint) └── elbow (joint; animation 'wave' turns it about z)

import path from 'node:path';
import { Document, NodeIO } from '@gltf-transform/core';
import { encodeSolidPng } from './png.mjs';

export const SCENE_NODES = ['assembly', 'globe', 'arm', 'shoulder', 'elbow'];
export const SCENE_MATERIALS = { red: [1, 0, 0], blue: [0, 0, 1], green: [0, 1, 0] };

// A unit sphere's rings first..last (of `rings`, pole to pole) × `segments`: positions, normals,
// tangents (along the parallels), two UV sets and indices; the seam's column is its own vertices.
function sphereBand(rings, segments, first, last) {
  const positions = [], normals = [], tangents = [], uv0 = [], uv1 = [], indices = [];
  const columns = segments + 1;
  for (let i = first; i <= last; i++) {
    const theta = (Math.PI * i) / rings;
    for (let j = 0; j <= segments; j++) {
      const phi = (2 * Math.PI * j) / segments;
      const p = [Math.sin(theta) * Math.cos(phi), Math.cos(theta), Math.sin(theta) * Math.sin(phi)];
      positions.push(...p);
      normals.push(...p);
      tangents.push(-Math.sin(phi), 0, Math.cos(phi), 1);
      uv0.push(j / segments, i / rings);
      uv1.push(0.5 * j / segments, 0.5 * i / rings);
    }
  }
  for (let i = 0; i < last - first; i++) {
    for (let j = 0; j < segments; j++) {
      const a = i * columns + j, b = a + 1, c = a + columns, d = c + 1;
      if (i + first > 0) indices.push(a, b, c);
      if (i + first < rings - 1) indices.push(b, d, c);
    }
  }
  return { positions, normals, tangents, uv0, uv1, indices };
}

// A tube of radius 0.25 from y = 0 to y = 2 at x = 2.5, skinned to two joints by height.
function armTube(rings, segments) {
  const positions = [], normals = [], joints = [], weights = [], indices = [];
  for (let i = 0; i <= rings; i++) {
    const y = (2 * i) / rings;
    const upper = Math.min(1, Math.max(0, (y - 0.5) / 1.0));
    for (let j = 0; j < segments; j++) {
      const phi = (2 * Math.PI * j) / segments;
      positions.push(2.5 + 0.25 * Math.cos(phi), y, 0.25 * Math.sin(phi));
      normals.push(Math.cos(phi), 0, Math.sin(phi));
      joints.push(0, 1, 0, 0);
      weights.push(1 - upper, upper, 0, 0);
    }
  }
  for (let i = 0; i < rings; i++) {
    for (let j = 0; j < segments; j++) {
      const a = i * segments + j, b = i * segments + ((j + 1) % segments), c = a + segments, d = b + segments;
      indices.push(a, c, b, b, c, d);
    }
  }
  return { positions, normals, joints, weights, indices };
}

export async function sceneGlb() {
  return Buffer.from(await new NodeIO().writeBinary(sceneDocument()));
}

// The same scene as a .gltf with its .bin and texture beside it, written into folder; resolves to the
// paths of the three files.
export async function writeSceneGltf(folder) {
  const document = sceneDocument();
  document.getRoot().listBuffers()[0].setURI('scene.bin');
  document.getRoot().listTextures()[0].setURI('white.png');
  await new NodeIO().write(path.join(folder, 'scene.gltf'), document);
  return ['scene.gltf', 'scene.bin', 'white.png'].map((name) => path.join(folder, name));
}

function sceneDocument() {
  const document = new Document();
  const buffer = document.createBuffer();
  const accessor = (type, array) => document.createAccessor().setType(type).setArray(array).setBuffer(buffer);
  const white = document.createTexture('white').setImage(encodeSolidPng(4, 4, [255, 255, 255, 255])).setMimeType('image/png');
  const material = (name) => document.createMaterial(name).setBaseColorFactor([...SCENE_MATERIALS[name], 1])
    .setMetallicFactor(0).setRoughnessFactor(0.6);
  const red = material('red').setBaseColorTexture(white).setOcclusionTexture(white);
  red.getOcclusionTextureInfo().setTexCoord(1);
  const globe = document.createMesh('globe');
  for (const [band, mat] of [[sphereBand(24, 48, 0, 12), red], [sphereBand(24, 48, 12, 24), material('blue')]]) {
    globe.addPrimitive(document.createPrimitive()
      .setAttribute('POSITION', accessor('VEC3', new Float32Array(band.positions)))
      .setAttribute('NORMAL', accessor('VEC3', new Float32Array(band.normals)))
      .setAttribute('TANGENT', accessor('VEC4', new Float32Array(band.tangents)))
      .setAttribute('TEXCOORD_0', accessor('VEC2', new Float32Array(band.uv0)))
      .setAttribute('TEXCOORD_1', accessor('VEC2', new Float32Array(band.uv1)))
      .setIndices(accessor('SCALAR', new Uint16Array(band.indices)))
      .setMaterial(mat));
  }
  const tube = armTube(16, 16);
  const arm = document.createMesh('arm').addPrimitive(document.createPrimitive()
    .setAttribute('POSITION', accessor('VEC3', new Float32Array(tube.positions)))
    .setAttribute('NORMAL', accessor('VEC3', new Float32Array(tube.normals)))
    .setAttribute('JOINTS_0', accessor('VEC4', new Uint8Array(tube.joints)))
    .setAttribute('WEIGHTS_0', accessor('VEC4', new Float32Array(tube.weights)))
    .setIndices(accessor('SCALAR', new Uint16Array(tube.indices)))
    .setMaterial(material('green')));
  const shoulder = document.createNode('shoulder').setTranslation([2.5, 0, 0]);
  const elbow = document.createNode('elbow').setTranslation([0, 1, 0]);
  shoulder.addChild(elbow);
  // Inverse bind matrices: the joints' rest transforms undone (column-major).
  const inverseBind = new Float32Array([1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, -2.5, 0, 0, 1, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, -2.5, -1, 0, 1]);
  const skin = document.createSkin('arm-skin').addJoint(shoulder).addJoint(elbow).setSkeleton(shoulder)
    .setInverseBindMatrices(accessor('MAT4', inverseBind));
  const root = document.createNode('assembly').setTranslation([0, 0.5, 0])
    .addChild(document.createNode('globe').setMesh(globe))
    .addChild(document.createNode('arm').setMesh(arm).setSkin(skin))
    .addChild(shoulder);
  document.createScene('scene').addChild(root);
  const turn = (degrees) => [0, 0, Math.sin((degrees * Math.PI) / 360), Math.cos((degrees * Math.PI) / 360)];
  const sampler = document.createAnimationSampler()
    .setInput(accessor('SCALAR', new Float32Array([0, 1])))
    .setOutput(accessor('VEC4', new Float32Array([...turn(0), ...turn(40)])))
    .setInterpolation('LINEAR');
  document.createAnimation('wave').addSampler(sampler)
    .addChannel(document.createAnimationChannel().setTargetNode(elbow).setTargetPath('rotation').setSampler(sampler));
  return document;
}

// What a .glb holds, for comparing an export with its input: nodes (name → parent's name), mesh
// primitives by node (attribute semantics, material name, triangles), skins (joint names), animations
// (name, channel targets).
export async function describeGlb(bytes) {
  const document = await new NodeIO().readBinary(new Uint8Array(bytes));
  const root = document.getRoot();
  const nodes = Object.fromEntries(root.listNodes().map((node) => {
    const parent = node.getParentNode();
    return [node.getName(), parent ? parent.getName() : null];
  }));
  const meshes = {};
  for (const node of root.listNodes()) {
    const mesh = node.getMesh();
    if (!mesh) continue;
    meshes[node.getName()] = mesh.listPrimitives().map((primitive) => ({
      attributes: primitive.listSemantics().sort(),
      material: primitive.getMaterial() ? primitive.getMaterial().getName() : null,
      triangles: primitive.getIndices() ? primitive.getIndices().getCount() / 3 : primitive.getAttribute('POSITION').getCount() / 3,
    }));
  }
  const skins = root.listSkins().map((skin) => skin.listJoints().map((joint) => joint.getName()));
  const animations = root.listAnimations().map((animation) => ({
    name: animation.getName(),
    channels: animation.listChannels().map((channel) => `${channel.getTargetNode().getName()}.${channel.getTargetPath()}`),
  }));
  return { nodes, meshes, skins, animations, document };
}
