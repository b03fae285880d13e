// LodkitSimplifier: LODkit behind the interface of meshoptimizer's MeshoptSimplifier (npm meshoptimizer
// 1.x, meshopt_simplifier.d.ts), so code written for it — gltf-transform's simplify() among others —
// can switch by passing a different object. Internal: index.mjs builds and exports it.
//
// What maps to what:
//   target_index_count → targetFaces = floor(count / 3); target_error → maxError (both relative to the
//   largest extent of the mesh, as meshoptimizer's; with 'ErrorAbsolute' divided by getScale first);
//   the returned error is the largest collapse error, in the same units as target_error.
//   Collapses keep an endpoint (Placement 'endpoints') and every input vertex stays its own wedge
//   (keepInputVertices), so the output indices name input vertices, as meshoptimizer's do.
//   attribute_weights[i] weighs float i of each vertex's attributes as one 'generic' group of width 1,
//   with meshoptimizer's meaning (meshoptWeights: its attribute quadric grows with the area merged into
//   a vertex, Hoppe's α does not; the core scales the weights to the same balance).
//   Flags: 'LockBorder' → lockBorder; 'Prune' → allowComponentRemoval; 'Permissive' → permissive;
//   'ErrorAbsolute' as above; 'Sparse', 'Regularize', 'RegularizeLight', 'PreserveFolds' and
//   'ErrorClamped' are accepted and have no effect (they tune meshoptimizer's own algorithm).

import { LodkitError } from './instance.mjs';

const KNOWN_FLAGS = new Set(['LockBorder', 'Sparse', 'ErrorAbsolute', 'Prune', 'Regularize', 'Permissive',
  'RegularizeLight', 'PreserveFolds', 'ErrorClamped']);

function fail(operation, message) {
  throw new LodkitError('InvalidArgument', `LodkitSimplifier.${operation}: ${message}`);
}

function checkIndices(operation, indices) {
  if (!(indices instanceof Uint32Array)) fail(operation, 'indices must be a Uint32Array');
  if (indices.length % 3 !== 0) fail(operation, `indices has ${indices.length} entries, not a multiple of 3`);
}

function checkStride(operation, name, array, stride, minimum) {
  if (!(array instanceof Float32Array)) fail(operation, `${name} must be a Float32Array`);
  if (!Number.isInteger(stride) || stride < minimum) fail(operation, `${name} stride ${stride} is not an integer >= ${minimum}`);
  if (array.length % stride !== 0) fail(operation, `${name} has ${array.length} floats, not a multiple of its stride ${stride}`);
}

// Copies `width` floats per vertex out of a strided array into a packed one (or returns it as is).
function packed(array, stride, width, vertexCount) {
  if (stride === width) return array.length === vertexCount * width ? array : array.subarray(0, vertexCount * width);
  const out = new Float32Array(vertexCount * width);
  for (let vertex = 0; vertex < vertexCount; ++vertex) {
    for (let i = 0; i < width; ++i) out[vertex * width + i] = array[vertex * stride + i];
  }
  return out;
}

/** The largest extent of the positions' bounding box (meshopt_simplifyScale); 0 for no vertices. */
function getScale(positions, stride) {
  checkStride('getScale', 'vertex_positions', positions, stride, 3);
  const lower = [Infinity, Infinity, Infinity];
  const upper = [-Infinity, -Infinity, -Infinity];
  for (let offset = 0; offset < positions.length; offset += stride) {
    for (let axis = 0; axis < 3; ++axis) {
      lower[axis] = Math.min(lower[axis], positions[offset + axis]);
      upper[axis] = Math.max(upper[axis], positions[offset + axis]);
    }
  }
  const extent = Math.max(upper[0] - lower[0], upper[1] - lower[1], upper[2] - lower[2]);
  return extent > 0 ? extent : 0;
}

/**
 * Renumbers indices in place so vertices appear in order of first use; returns [remap, unique] where
 * remap[old] is the new index (0xffffffff when unused), like meshopt_optimizeVertexFetchRemap.
 */
function compactMesh(indices) {
  if (!(indices instanceof Uint32Array) && !(indices instanceof Uint16Array)) fail('compactMesh', 'indices must be a Uint32Array or Uint16Array');
  let largest = -1;
  for (let i = 0; i < indices.length; ++i) largest = Math.max(largest, indices[i]);
  const remap = new Uint32Array(largest + 1).fill(0xffffffff);
  let unique = 0;
  for (let i = 0; i < indices.length; ++i) {
    const vertex = indices[i];
    if (remap[vertex] === 0xffffffff) remap[vertex] = unique++;
    indices[i] = remap[vertex];
  }
  return [remap, unique];
}

export function makeLodkitSimplifier({ ready, simplify }) {
  function simplifyOnVertices(operation, indices, positions, positionsStride, attributes, attributesStride,
    weights, vertexLock, targetIndexCount, targetError, flags) {
    checkIndices(operation, indices);
    checkStride(operation, 'vertex_positions', positions, positionsStride, 3);
    const vertexCount = positions.length / positionsStride;
    const attributeCount = weights ? weights.length : 0;
    if (attributeCount > 0) {
      checkStride(operation, 'vertex_attributes', attributes, attributesStride, attributeCount);
      if (attributes.length / attributesStride < vertexCount) fail(operation, `vertex_attributes has fewer than ${vertexCount} vertices`);
    }
    if (vertexLock !== null && vertexLock !== undefined) {
      if (!(vertexLock instanceof Uint8Array) || vertexLock.length < vertexCount) fail(operation, `vertex_lock must be a Uint8Array of ${vertexCount} flags or null`);
    }
    if (!Number.isFinite(targetIndexCount) || targetIndexCount < 0) fail(operation, `target_index_count ${targetIndexCount} is not a number >= 0`);
    if (!Number.isFinite(targetError) || targetError < 0) fail(operation, `target_error ${targetError} is not a number >= 0`);
    for (const flag of flags ?? []) if (!KNOWN_FLAGS.has(flag)) fail(operation, `unknown flag '${flag}'`);
    const flagSet = new Set(flags ?? []);
    if (indices.length === 0) return [new Uint32Array(0), 0];

    const scale = flagSet.has('ErrorAbsolute') ? getScale(positions, positionsStride) : 1;
    const result = simplify(indices, packed(positions, positionsStride, 3, vertexCount),
      attributeCount > 0 ? packed(attributes, attributesStride, attributeCount, vertexCount) : null, {
        targetFaces: Math.floor(targetIndexCount / 3),
        maxError: scale > 0 ? targetError / scale : targetError,
        placement: 'endpoints',
        keepInputVertices: true,
        lockBorder: flagSet.has('LockBorder'),
        allowComponentRemoval: flagSet.has('Prune'),
        permissive: flagSet.has('Permissive'),
        attributeLayout: Array.from({ length: attributeCount }, () => ({ kind: 'generic', width: 1 })),
        weights: attributeCount > 0 ? Array.from(weights) : undefined,
        meshoptWeights: true,
        vertexLock: vertexLock ? vertexLock.subarray(0, vertexCount) : undefined,
      });
    const output = new Uint32Array(result.indices.length);
    for (let i = 0; i < output.length; ++i) output[i] = result.sourceVertex[result.indices[i]];
    return [output, result.error * scale];
  }

  return {
    supported: typeof WebAssembly === 'object',
    get ready() {
      return ready();
    },
    // meshoptimizer gates experimental entry points behind this flag; LODkit has none, so it is inert.
    useExperimentalFeatures: false,
    compactMesh,
    getScale,
    simplify(indices, positions, positionsStride, targetIndexCount, targetError, flags) {
      return simplifyOnVertices('simplify', indices, positions, positionsStride, null, 0, null, null, targetIndexCount,
        targetError, flags);
    },
    simplifyWithAttributes(indices, positions, positionsStride, attributes, attributesStride, weights, vertexLock,
      targetIndexCount, targetError, flags) {
      if (!Array.isArray(weights) && !(weights instanceof Float32Array)) fail('simplifyWithAttributes', 'attribute_weights must be an array of numbers');
      return simplifyOnVertices('simplifyWithAttributes', indices, positions, positionsStride, attributes,
        attributesStride, weights, vertexLock, targetIndexCount, targetError, flags);
    },
    simplifyPoints() {
      throw new LodkitError('Unsupported',
        'LodkitSimplifier.simplifyPoints: LODkit simplifies triangle meshes only; use MeshoptSimplifier.simplifyPoints for point clouds');
    },
  };
}
