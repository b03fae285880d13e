// flatten.mjs — turns a loaded three.js scene into the one indexed triangle mesh both simplifiers take:
// world-space positions, plus an interleaved attribute vector per vertex described by a layout
// [{ kind: 'normal' | 'texcoord' | 'color', width }] (the wasm package's attributeLayout).
//
// Every triangle mesh of the scene is baked with its world transform (normals with the normal matrix),
// so a CAD model of many nodes and primitives becomes one mesh; lines and points are skipped. An
// attribute present on some primitives only is filled with a neutral value elsewhere (normals are
// computed, UV 0, colour white). Non-indexed primitives are welded on exactly equal vertices so the
// simplifiers see connectivity. Bad data raises a FlattenError naming the mesh, primitive and vertex.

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
// warnings: string[] }. Throws FlattenError when the scene has no triangles or holds invalid data.
export function flattenScene(root) {
  const meshes = collectPrimitives(root);
  if (meshes.length === 0) throw new FlattenError('the model contains no triangle meshes');
  const warnings = [];
  let hasNormal = false;
  let hasTexcoord = false;
  let colorWidth = 0;
  for (const mesh of meshes) {
    const geometry = mesh.geometry;
    if (geometry.getAttribute('normal')) hasNormal = true;
    if (geometry.getAttribute('uv')) hasTexcoord = true;
    const color = geometry.getAttribute('color');
    if (color) colorWidth = Math.max(colorWidth, color.itemSize === 4 ? 4 : 3);
  }
  const layout = [];
  if (hasNormal) layout.push({ kind: 'normal', width: 3 });
  if (hasTexcoord) layout.push({ kind: 'texcoord', width: 2 });
  if (colorWidth > 0) layout.push({ kind: 'color', width: colorWidth });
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
    plans.push({ mesh, indexArray, vertexOffset: vertexTotal });
    vertexTotal += position.count;
    indexTotal += indexArray.length;
  }
  if (indexTotal === 0) throw new FlattenError('the model contains no triangles');

  const indices = new Uint32Array(indexTotal);
  const positions = new Float32Array(vertexTotal * 3);
  const attributes = stride > 0 ? new Float32Array(vertexTotal * stride) : null;
  const normalMatrix = new THREE.Matrix3();
  const vector = new THREE.Vector3();
  let indexCursor = 0;
  let repairedNormals = 0;
  const materials = [];
  for (const { mesh, indexArray, vertexOffset } of plans) {
    const geometry = mesh.geometry;
    const position = geometry.getAttribute('position');
    const matrix = mesh.matrixWorld;
    normalMatrix.getNormalMatrix(matrix);
    for (let v = 0; v < position.count; v++) {
      vector.fromBufferAttribute(position, v).applyMatrix4(matrix);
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
    for (const material of Array.isArray(mesh.material) ? mesh.material : [mesh.material]) {
      if (material && !materials.includes(material)) materials.push(material);
    }
    if (!attributes) continue;

    let normal = geometry.getAttribute('normal');
    if (hasNormal && !normal) {
      const copy = geometry.clone();
      copy.computeVertexNormals();
      normal = copy.getAttribute('normal');
    }
    const uv = geometry.getAttribute('uv');
    const color = geometry.getAttribute('color');
    for (let v = 0; v < position.count; v++) {
      let o = (vertexOffset + v) * stride;
      if (hasNormal) {
        vector.fromBufferAttribute(normal, v).applyMatrix3(normalMatrix);
        const length = vector.length();
        if (!(length > 1e-12) || !Number.isFinite(length)) {
          // A zero or non-finite normal carries no direction; a fixed unit vector keeps the attribute
          // space valid, and the warning tells the user their file had this.
          vector.set(0, 0, 1);
          repairedNormals++;
        } else {
          vector.multiplyScalar(1 / length);
        }
        attributes[o++] = vector.x;
        attributes[o++] = vector.y;
        attributes[o++] = vector.z;
      }
      if (hasTexcoord) {
        const u = uv ? uv.getX(v) : 0;
        const w = uv ? uv.getY(v) : 0;
        attributes[o++] = Number.isFinite(u) ? u : 0;
        attributes[o++] = Number.isFinite(w) ? w : 0;
      }
      if (colorWidth > 0) {
        for (let k = 0; k < colorWidth; k++) {
          const value = color && k < color.itemSize ? color.getComponent(v, k) : 1;
          attributes[o++] = Number.isFinite(value) ? value : 1;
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
    warnings,
  };
}
