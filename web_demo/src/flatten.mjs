// flatten.mjs — turns a loaded three.js scene into the one indexed triangle mesh both simplifiers take:
// world-space positions, plus an interleaved attribute vector per vertex described by a layout
// [{ kind: 'normal' | 'tangent' | 'texcoord' | 'color', width, name }] (the wasm package's
// attributeLayout; name is the three.js attribute it comes from: normal, tangent, uv, uv1, color).
//
// Every triangle mesh of the scene is baked with its world transform (normals with the normal matrix,
// tangents as directions), so a CAD model of many nodes and primitives becomes one mesh; lines and points
// are skipped. Each three.js mesh (a glTF primitive) keeps its vertices apart and its range of vertices
// and indices in `primitives`, with its material, so that a simplified result can be split back into
// the primitives and drawn (and exported) each with its own material. A skinned
// mesh is baked with its skin applied, in the pose the scene's nodes give its skeleton as loaded (no
// animation frame): the shape three.js draws. Its raw positions can be another size altogether (the
// fox's are about 1/40 of it: its joints scale them up), and so would the glTF bind pose, which by
// definition gives the raw positions back. An attribute present on some primitives only is filled with a
// neutral value elsewhere (normals are computed, tangent +x, UV 0, colour white). Non-indexed primitives
// are welded on exactly equal vertices so the simplifiers see connectivity. Bad data raises a
// FlattenError naming the mesh, primitive and vertex.

import * as THREE from 'three';

export class FlattenError extends Error {}

function describe(mesh, primitiveIndex) {
  return `mesh '${mesh.name || '(unnamed)'}'${primitiveIndex > 0 ? ` (part ${primitiveIndex + 1})` : ''}`;
}

// Sequential indices for a non-indexed geometry, welding vertices whose every component is bitwise
// equal (the key is the exact float values; Map iteration order is insertion order, so the output is
// deterministic).
function weldIndices(attributes, count) {
  const indices = new Uint32Array(count);
  const firstOf = new Map();
  const parts = [];
  for (let i = 0; i < count; i++) {
    parts.length = 0;
    for (const attribute of attributes) {
      for (let k = 0; k < attribute.itemSize; k++) parts.push(attribute.getComponent(i, k));
    }
    const key = parts.join(',');
    const existing = firstOf.get(key);
    if (existing === undefined) {
      firstOf.set(key, i);
      indices[i] = i;
    } else {
      indices[i] = existing;
    }
  }
  return indices;
}

// For a skinned mesh, (v, out) => out set to the matrix taking its vertex v to world space as three.js
// renders it (linear blend skinning, as SkinnedMesh.applyBoneTransform and the skinning shader):
// matrixWorld · bindMatrixInverse · Σ_i w_i (bone_i.matrixWorld · boneInverse_i) · bindMatrix over the
// vertex's four joints — a sum of matrices, because the blend is linear in them, so that one matrix
// serves the position and (through its normal matrix) the normal. Null for a mesh without a skin: its
// world matrix is every vertex's.
export function skinTransform(mesh) {
  const geometry = mesh.geometry;
  const skinIndex = geometry.getAttribute('skinIndex');
  const skinWeight = geometry.getAttribute('skinWeight');
  if (!mesh.isSkinnedMesh || !mesh.skeleton || !skinIndex || !skinWeight) return null;
  const { bones, boneInverses } = mesh.skeleton;
  const boneMatrices = bones.map((bone, i) => new THREE.Matrix4().multiplyMatrices(bone.matrixWorld, boneInverses[i]));
  const before = new THREE.Matrix4().multiplyMatrices(mesh.matrixWorld, mesh.bindMatrixInverse);
  const blend = new THREE.Matrix4();
  return (v, out) => {
    blend.elements.fill(0);
    for (let k = 0; k < 4; k++) {
      const weight = skinWeight.getComponent(v, k);
      if (weight === 0) continue;
      const bone = boneMatrices[skinIndex.getComponent(v, k)];
      for (let e = 0; e < 16; e++) blend.elements[e] += weight * bone.elements[e];
    }
    return out.multiplyMatrices(before, blend).multiply(mesh.bindMatrix);
  };
}

function collectPrimitives(root) {
  const primitives = [];
  root.updateMatrixWorld(true);
  root.traverse((object) => {
    if (!object.isMesh || !object.geometry || !object.geometry.getAttribute('position')) return;
    primitives.push(object);
  });
  return primitives;
}

// Returns { indices: Uint32Array, positions: Float32Array, attributes: Float32Array | null, layout,
// attributeStride, vertexCount, triangleCount, materials: THREE.Material[] (distinct, in scene order),
// primitives: [{ object (the three.js mesh), vertexStart, vertexCount, indexStart, indexCount,
// material (index into materials, -1 for none) }] in vertex order, warnings: string[] }. Throws FlattenError when the scene has no triangles or holds invalid data.
export function flattenScene(root) {
  const meshes = collectPrimitives(root);
  if (meshes.length === 0) throw new FlattenError('the model contains no triangle meshes');
  const warnings = [];
  const present = (name) => meshes.some((mesh) => mesh.geometry.getAttribute(name));
  const hasNormal = present('normal');
  let colorWidth = 0;
  for (const mesh of meshes) {
    const color = mesh.geometry.getAttribute('color');
    if (color) colorWidth = Math.max(colorWidth, color.itemSize === 4 ? 4 : 3);
  }
  const layout = [];
  if (hasNormal) layout.push({ kind: 'normal', width: 3, name: 'normal' });
  // Tangents only with normals (a tangent frame needs both), as glTF requires.
  if (hasNormal && present('tangent')) layout.push({ kind: 'tangent', width: 4, name: 'tangent' });
  if (present('uv')) layout.push({ kind: 'texcoord', width: 2, name: 'uv' });
  if (present('uv1')) layout.push({ kind: 'texcoord', width: 2, name: 'uv1' });
  if (colorWidth > 0) layout.push({ kind: 'color', width: colorWidth, name: 'color' });
  const stride = layout.reduce((sum, group) => sum + group.width, 0);

  let vertexTotal = 0;
  let indexTotal = 0;
  const plans = [];
  for (const mesh of meshes) {
    const geometry = mesh.geometry;
    const position = geometry.getAttribute('position');
    let indexArray;
    if (geometry.index) {
      indexArray = geometry.index.array;
      const drawStart = geometry.drawRange.start;
      const drawCount = Math.min(geometry.drawRange.count, indexArray.length - drawStart);
      if (drawStart > 0 || drawCount < indexArray.length) indexArray = indexArray.subarray(drawStart, drawStart + drawCount);
    } else {
      const welded = [position, geometry.getAttribute('normal'), geometry.getAttribute('uv'), geometry.getAttribute('color')];
      indexArray = weldIndices(welded.filter(Boolean), position.count);
    }
    if (indexArray.length % 3 !== 0) {
      throw new FlattenError(`${describe(mesh, plans.length)}: ${indexArray.length} indices is not a multiple of 3`);
    }
    for (let i = 0; i < indexArray.length; i++) {
      if (indexArray[i] >= position.count) {
        throw new FlattenError(
          `${describe(mesh, plans.length)}: index ${indexArray[i]} at position ${i} is out of range ` +
            `(the primitive has ${position.count} vertices)`,
        );
      }
    }
    plans.push({ mesh, indexArray, vertexOffset: vertexTotal, indexOffset: indexTotal });
    vertexTotal += position.count;
    indexTotal += indexArray.length;
  }
  if (indexTotal === 0) throw new FlattenError('the model contains no triangles');

  const indices = new Uint32Array(indexTotal);
  const positions = new Float32Array(vertexTotal * 3);
  const attributes = stride > 0 ? new Float32Array(vertexTotal * stride) : null;
  const normalMatrix = new THREE.Matrix3();
  const vertexMatrix = new THREE.Matrix4();
  const vector = new THREE.Vector3();
  let indexCursor = 0;
  let repairedNormals = 0;
  const materials = [];
  const primitives = [];
  for (const { mesh, indexArray, vertexOffset, indexOffset } of plans) {
    const geometry = mesh.geometry;
    const position = geometry.getAttribute('position');
    const skin = skinTransform(mesh);
    if (!skin) normalMatrix.getNormalMatrix(mesh.matrixWorld);
    for (let v = 0; v < position.count; v++) {
      vector.fromBufferAttribute(position, v).applyMatrix4(skin ? skin(v, vertexMatrix) : mesh.matrixWorld);
      if (!Number.isFinite(vector.x) || !Number.isFinite(vector.y) || !Number.isFinite(vector.z)) {
        throw new FlattenError(
          `${describe(mesh, 0)}: position of vertex ${v} is not finite ` +
            `(${position.getX(v)}, ${position.getY(v)}, ${position.getZ(v)})`,
        );
      }
      const p = 3 * (vertexOffset + v);
      positions[p] = vector.x;
      positions[p + 1] = vector.y;
      positions[p + 2] = vector.z;
    }
    for (let i = 0; i < indexArray.length; i++) indices[indexCursor + i] = indexArray[i] + vertexOffset;
    indexCursor += indexArray.length;
    // glTF gives a primitive one material; a three.js mesh with a material array (geometry groups) is
    // drawn here with its first.
    const material = Array.isArray(mesh.material) ? mesh.material[0] : mesh.material;
    if (material && !materials.includes(material)) materials.push(material);
    primitives.push({
      object: mesh, vertexStart: vertexOffset, vertexCount: position.count, indexStart: indexOffset,
      indexCount: indexArray.length, material: material ? materials.indexOf(material) : -1,
    });
    if (!attributes) continue;

    let normal = geometry.getAttribute('normal');
    if (hasNormal && !normal) {
      const copy = geometry.clone();
      copy.computeVertexNormals();
      normal = copy.getAttribute('normal');
    }
    const tangent = geometry.getAttribute('tangent');
    const color = geometry.getAttribute('color');
    for (let v = 0; v < position.count; v++) {
      let o = (vertexOffset + v) * stride;
      const matrix = skin ? skin(v, vertexMatrix) : mesh.matrixWorld;
      for (const group of layout) {
        if (group.kind === 'normal') {
          if (skin) normalMatrix.getNormalMatrix(matrix);
          if (!writeNormal(normal, v, normalMatrix, attributes, o)) repairedNormals++;
          o += 3;
        } else if (group.kind === 'tangent') {
          o = writeTangent(tangent, v, matrix, attributes, o);
        } else if (group.kind === 'texcoord') {
          const uv = geometry.getAttribute(group.name);
          const u = uv ? uv.getX(v) : 0;
          const w = uv ? uv.getY(v) : 0;
          attributes[o++] = Number.isFinite(u) ? u : 0;
          attributes[o++] = Number.isFinite(w) ? w : 0;
        } else {
          for (let k = 0; k < colorWidth; k++) {
            const value = color && k < color.itemSize ? color.getComponent(v, k) : 1;
            attributes[o++] = Number.isFinite(value) ? value : 1;
          }
        }
      }
    }
  }
  if (repairedNormals > 0) warnings.push(`${repairedNormals} vertex normals were zero or not finite; replaced by +Z`);
  return {
    indices,
    positions,
    attributes,
    layout,
    attributeStride: stride,
    vertexCount: vertexTotal,
    triangleCount: indexTotal / 3,
    materials,
    primitives,
    warnings,
  };
}

// Writes vertex v's normal turned by normalMatrix and made unit at attributes[o..o+2]; false when it was
// zero or not finite: a fixed +Z then keeps the attribute space valid, and the caller warns that the
// file had this.
function writeNormal(normal, v, normalMatrix, attributes, o) {
  const vector = scratch.fromBufferAttribute(normal, v).applyMatrix3(normalMatrix);
  const length = vector.length();
  const valid = length > 1e-12 && Number.isFinite(length);
  if (valid) vector.multiplyScalar(1 / length);
  else vector.set(0, 0, 1);
  attributes[o] = vector.x;
  attributes[o + 1] = vector.y;
  attributes[o + 2] = vector.z;
  return valid;
}

// Writes vertex v's tangent (xyz a direction in the surface, turned by matrix's linear part and made
// unit; w the handedness, ±1) at attributes[o..o+3]; +x, +1 where the primitive has none or it is
// degenerate. Returns the next offset.
function writeTangent(tangent, v, matrix, attributes, o) {
  let w = 1;
  if (tangent) {
    scratch.fromBufferAttribute(tangent, v).transformDirection(matrix);
    w = tangent.getW(v) < 0 ? -1 : 1;
  }
  if (!tangent || !Number.isFinite(scratch.x + scratch.y + scratch.z) || scratch.lengthSq() === 0) scratch.set(1, 0, 0);
  attributes[o] = scratch.x;
  attributes[o + 1] = scratch.y;
  attributes[o + 2] = scratch.z;
  attributes[o + 3] = w;
  return o + 4;
}

const scratch = new THREE.Vector3();
