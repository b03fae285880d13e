// meshopt_worker.mjs — npm meshoptimizer's simplifyWithAttributes in its own module worker: the baseline
// the demo compares LODkit against, run at the same triangle count on the same merged mesh.
//
// Message in: { id, type: 'simplify', indices: Uint32Array, positions: Float32Array (xyz),
//   attributes: Float32Array | null (attributeStride floats per vertex), attributeStride,
//   attributeWeights: number[attributeStride], targetTriangles, lockBorder }
// Message out: { id, type: 'done', result: { indices, positions, attributes, sourceVertex, error, timeMs } }
//   with the output compacted (only the vertices the simplified triangles use, in first-use order;
//   sourceVertex the input vertex each output vertex is), or
//   { id, type: 'error', message }. error is meshoptimizer's own error estimate (result_error), relative
//   to scale, its getScale of the positions (the largest extent), so error × scale is in model units.

import { MeshoptSimplifier } from '/node_modules/meshoptimizer/meshopt_simplifier.js';

// No error bound: the comparison is at equal triangle count, so only the target may stop meshoptimizer.
const UNBOUNDED_ERROR = 1e30;

function gatherVertices(source, width, remap, vertexCount) {
  const output = new Float32Array(vertexCount * width);
  for (let v = 0; v < remap.length; v++) {
    const target = remap[v];
    if (target === 0xffffffff) continue;
    for (let k = 0; k < width; k++) output[target * width + k] = source[v * width + k];
  }
  return output;
}

function simplify(message) {
  const { indices, positions, attributes, attributeStride, attributeWeights, targetTriangles, lockBorder } = message;
  const flags = lockBorder ? ['LockBorder'] : [];
  const targetIndexCount = Math.max(0, Math.min(indices.length, 3 * Math.round(targetTriangles)));
  const started = performance.now();
  const [simplifiedIndices, error] =
    attributes && attributeStride > 0
      ? MeshoptSimplifier.simplifyWithAttributes(
          indices, positions, 3, attributes, attributeStride, attributeWeights, null, targetIndexCount,
          UNBOUNDED_ERROR, flags)
      : MeshoptSimplifier.simplify(indices, positions, 3, targetIndexCount, UNBOUNDED_ERROR, flags);
  // compactMesh rewrites the indices in place and returns the old → new vertex remap.
  const [remap, vertexCount] = MeshoptSimplifier.compactMesh(simplifiedIndices);
  const timeMs = performance.now() - started;
  // Each output vertex is an input vertex: which one (for the page's per-primitive split and export).
  const sourceVertex = new Uint32Array(vertexCount);
  for (let v = 0; v < remap.length; v++) if (remap[v] !== 0xffffffff) sourceVertex[remap[v]] = v;
  return {
    sourceVertex,
    scale: MeshoptSimplifier.getScale(positions, 3),
    indices: simplifiedIndices,
    positions: gatherVertices(positions, 3, remap, vertexCount),
    attributes: attributes && attributeStride > 0 ? gatherVertices(attributes, attributeStride, remap, vertexCount) : null,
    error,
    timeMs,
  };
}

self.onmessage = async (event) => {
  const { id, type } = event.data;
  try {
    await MeshoptSimplifier.ready;
    if (type !== 'simplify') throw new Error(`unknown message type '${type}'`);
    const result = simplify(event.data);
    const transfer = [result.indices.buffer, result.positions.buffer, result.sourceVertex.buffer];
    if (result.attributes) transfer.push(result.attributes.buffer);
    self.postMessage({ id, type: 'done', result }, transfer);
  } catch (error) {
    self.postMessage({ id, type: 'error', message: `meshoptimizer: ${error.message || error}` });
  }
};
