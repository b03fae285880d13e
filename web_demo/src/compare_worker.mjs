// compare_worker.mjs — runs the comparison off the main thread (module worker). It owns three workers of
// its own: the LODkit package's LodkitWorker, meshopt_worker.mjs and distance_worker.mjs, so a result
// goes from simplifier to measure without passing through the page. The page receives only what it shows:
// meshes for the views, statistics for the table, numbers for the plot. (Routing every result through the
// main thread made it allocate and collect megabytes per plot point; the garbage collector's pauses then
// showed up as long tasks.)
//
// Messages in (worker_rpc.mjs protocol, { id, type, ... }):
//   connect                              → { available, reason }
//   setModel { indices, positions, attributes, layout, attributeStride, primitives } (shared arrays, kept) → {}
//   side { side: 'lodkit' | 'meshopt', target, lodkitOptions, meshoptWeights, lockBorder,
//          wantHeat, wantMesh }          → { mesh | null, stats } ; progress events { fraction, stage }:
//          stage 'simplify' (fraction: LODkit's, null for meshoptimizer, which reports none) then
//          'measure' (fraction null: the measure and heat map report none)
//          mesh: { indices (faces grouped by primitive), positions, attributes, sourceVertex, groups:
//          [{ primitive, material, start, count }] (ranges of indices), error, timeMs }
//
// Primitives (issue 16, bug 2): the flattened model keeps each primitive's vertices apart, and both
// sides simplify all of them jointly. A face keeps its primitive (so its material): meshoptimizer's
// output vertices are input vertices, and an edge joins vertices of one primitive, so a collapse never
// moves a face's corner into another primitive. For LODkit a material border must be a seam, as the
// core makes it when the CLI passes faceMaterials (core/src/wedge_mesh.cpp: a wedge is an attribute
// class and a material); the wasm API takes no face materials, so each vertex carries its primitive's
// index in a hidden generic attribute of weight 0: corners of two primitives are then never one wedge,
// and the weight keeps it out of every quadric. Each output vertex's sourceVertex names its primitive.
//   cancel                               → { cancelled: the side calls that were in flight }: aborts the
//          LODkit calls (they reject 'Cancelled' and the core stops at its next progress check), and
//          terminates and restarts the meshoptimizer and heat-map workers when they have work (their
//          calls run to the end otherwise: meshoptimizer's simplify is one synchronous call)
//   generateLods { bytes, options }      → { glb, report } ; progress events

import { connectLodkit } from './lodkit_engine.mjs';
import { primitiveOf } from './primitive_ranges.mjs';
import { WorkerRpc, forWorker } from './worker_rpc.mjs';

const MEASURE_SAMPLES = 100_000;

const meshoptRpc = new WorkerRpc(new URL('./meshopt_worker.mjs', import.meta.url));
const distanceRpc = new WorkerRpc(new URL('./distance_worker.mjs', import.meta.url));
let lodkit = null;
let connection = null;
let model = null;
let abortController = new AbortController();
let sidesInFlight = 0;

// Thrown where a side notices it was cancelled between its steps.
function cancelledError() {
  const error = new Error('cancelled');
  error.name = 'AbortError';
  return error;
}

function throwIfCancelled(signal) {
  if (signal.aborted) throw cancelledError();
}


function simplifyWithMeshopt(target, weights, lockBorder) {
  const transfer = [];
  const payload = {
    indices: forWorker(model.indices, transfer),
    positions: forWorker(model.positions, transfer),
    attributes: forWorker(model.attributes, transfer),
    attributeStride: model.attributeStride,
    attributeWeights: weights,
    targetTriangles: target,
    lockBorder,
  };
  return meshoptRpc.call('simplify', payload, transfer);
}

function heatOf(mesh) {
  const transfer = [];
  const payload = { indices: forWorker(mesh.indices, transfer), positions: forWorker(mesh.positions, transfer) };
  return distanceRpc.call('heat', payload, transfer);
}

// Our measure (when the wasm package is there) and the heat map (when wanted, or when it is the only
// measure), in parallel. reportedError is the simplifier's own estimate, relative to its scale (the
// largest bounding-box extent for both); reportedErrorAbsolute the same in model units.
async function measureResult(mesh, errorScale, wantHeat, signal) {
  const [measure, heat] = await Promise.all([
    lodkit ? lodkit.measure(model, mesh, model.layout, MEASURE_SAMPLES, { signal }) : null,
    wantHeat || !lodkit ? heatOf(mesh) : null,
  ]);
  return {
    triangles: mesh.indices.length / 3,
    vertices: mesh.positions.length / 3,
    timeMs: mesh.timeMs,
    reportedError: mesh.error,
    reportedErrorAbsolute: mesh.error * errorScale,
    measure,
    measureNote: lodkit ? '' : 'needs the LODkit wasm package',
    heat,
  };
}

// The model's attributes with each vertex's primitive index appended as a hidden generic group (see
// above), and that layout; the model's own when it has one primitive.
function withPrimitiveIds({ attributes, attributeStride, layout, primitives, positions }) {
  if (primitives.length < 2) return { attributes, layout, hidden: false };
  const vertexCount = positions.length / 3;
  const stride = attributeStride + 1;
  const widened = new Float32Array(vertexCount * stride);
  primitives.forEach(({ vertexStart, vertexCount: count }, p) => {
    for (let v = vertexStart; v < vertexStart + count; v++) {
      for (let k = 0; k < attributeStride; k++) widened[v * stride + k] = attributes[v * attributeStride + k];
      widened[v * stride + attributeStride] = p;
    }
  });
  return { attributes: widened, layout: [...layout, { kind: 'generic', width: 1 }], hidden: true };
}

// Drops the hidden last float of each output vertex again.
function withoutPrimitiveIds(attributes, stride) {
  if (stride === 0) return null;
  const vertexCount = attributes.length / (stride + 1);
  const narrowed = new Float32Array(vertexCount * stride);
  for (let v = 0; v < vertexCount; v++) narrowed.set(attributes.subarray(v * (stride + 1), v * (stride + 1) + stride), v * stride);
  return narrowed;
}

// The hidden primitive index's weight: 0, except for GH98, whose dense quadric refuses an unweighted
// attribute (core/src/simplifier.cpp). There a small one: the index is constant within a primitive, so
// its quadric adds nothing to a collapse inside one, and corners of two primitives are apart anyway.
const GH98_HIDDEN_WEIGHT = 1e-3;
function hiddenWeight(metric) {
  return metric === 'gh98' ? GH98_HIDDEN_WEIGHT : 0;
}

async function simplifyWithLodkit(target, options, signal, onProgress) {
  const input = { indices: model.indices, positions: model.positions, attributes: model.lodkitInput.attributes };
  const weights = model.lodkitInput.hidden ? [...options.weights, hiddenWeight(options.metric)] : options.weights;
  const mesh = await lodkit.simplify(input, model.lodkitInput.layout, { ...options, weights, targetFaces: target }, { signal, onProgress });
  if (model.lodkitInput.hidden) mesh.attributes = withoutPrimitiveIds(mesh.attributes, model.attributeStride);
  return mesh;
}

// Reorders mesh.indices so that each primitive's faces are one range, in primitive order (a counting
// sort: stable, so the faces keep their order within a primitive), and sets mesh.groups. A face's
// primitive is its first corner's; mixedFaces counts faces whose corners disagree (none expected, see
// above).
function groupByPrimitive(mesh) {
  const faceCount = mesh.indices.length / 3;
  const facePrimitive = new Uint32Array(faceCount);
  const counts = new Uint32Array(model.primitives.length);
  let mixedFaces = 0;
  for (let f = 0; f < faceCount; f++) {
    const [a, b, c] = [0, 1, 2].map((k) => primitiveOf(model.primitives, mesh.sourceVertex[mesh.indices[3 * f + k]]));
    if (a !== b || a !== c) mixedFaces++;
    facePrimitive[f] = a;
    counts[a]++;
  }
  const starts = new Uint32Array(model.primitives.length);
  for (let p = 1; p < counts.length; p++) starts[p] = starts[p - 1] + counts[p - 1];
  const grouped = new Uint32Array(mesh.indices.length);
  const cursor = starts.slice();
  for (let f = 0; f < faceCount; f++) grouped.set(mesh.indices.subarray(3 * f, 3 * f + 3), 3 * cursor[facePrimitive[f]]++);
  mesh.indices = grouped;
  mesh.groups = [...counts].map((count, p) => ({ primitive: p, material: model.primitives[p].material, start: 3 * starts[p], count: 3 * count }))
    .filter((group) => group.count > 0);
  mesh.mixedFaces = mixedFaces;
}

async function runSide(message, onProgress) {
  sidesInFlight++;
  try {
    return await runSideSteps(message, onProgress);
  } finally {
    sidesInFlight--;
  }
}

async function runSideSteps(message, onProgress) {
  const { side, target, lodkitOptions, meshoptWeights, lockBorder, wantHeat, wantMesh } = message;
  const { signal } = abortController;
  onProgress(null, 'simplify');
  const mesh =
    side === 'lodkit'
      ? await simplifyWithLodkit(target, lodkitOptions, signal, (fraction) => onProgress(fraction, 'simplify'))
      : await simplifyWithMeshopt(target, meshoptWeights, lockBorder);
  throwIfCancelled(signal);
  onProgress(null, 'measure');
  if (wantMesh) groupByPrimitive(mesh); // only the views and downloads need the faces grouped
  const stats = await measureResult(mesh, side === 'lodkit' ? mesh.report.scale : mesh.scale, wantHeat, signal);
  throwIfCancelled(signal);
  // The α each attribute kind ran with (the core's reading of the weights), for the LOD chain download.
  // Why LODkit stopped more than 5 % above the target, in its own words ('' when it did not); meshoptimizer
  // gives no reason.
  if (side === 'lodkit') {
    stats.alphaByKind = Object.fromEntries(model.layout.map((group, g) => [group.kind, mesh.report.attributeWeights[g]]));
    stats.stopNote = mesh.report.stopNote;
  }
  if (wantMesh) stats.mixedFaces = mesh.mixedFaces;
  const transfer = stats.heat ? [stats.heat.heat.buffer] : [];
  if (!wantMesh) return { result: { mesh: null, stats }, transfer };
  transfer.push(mesh.indices.buffer, mesh.positions.buffer, mesh.sourceVertex.buffer);
  if (mesh.attributes) transfer.push(mesh.attributes.buffer);
  const { indices, positions, attributes, sourceVertex, groups, error, timeMs } = mesh;
  return { result: { mesh: { indices, positions, attributes, sourceVertex, groups, error, timeMs }, stats }, transfer };
}

async function handle(message, onProgress) {
  switch (message.type) {
    case 'connect':
      if (!connection) {
        connection = await connectLodkit();
        lodkit = connection.engine;
      }
      return { result: { available: Boolean(lodkit), reason: connection.reason || '' } };
    case 'setModel': {
      const { indices, positions, attributes, layout, attributeStride, primitives } = message;
      model = { indices, positions, attributes, layout, attributeStride, primitives };
      model.lodkitInput = withPrimitiveIds(model);
      await distanceRpc.call('setOriginal', { indices, positions });
      return { result: {} };
    }
    case 'side':
      if (!model) throw new Error('no model loaded');
      if (message.side === 'lodkit' && !lodkit) throw new Error('the LODkit wasm package is not available');
      return runSide(message, onProgress);
    case 'cancel': {
      const cancelled = sidesInFlight;
      abortController.abort();
      abortController = new AbortController();
      if (meshoptRpc.pending.size > 0) meshoptRpc.failAll('cancelled');
      if (distanceRpc.pending.size > 0) {
        distanceRpc.failAll('cancelled');
        // The fresh heat-map worker needs the original again (queued before any later call).
        if (model) distanceRpc.call('setOriginal', { indices: model.indices, positions: model.positions }).catch(() => {});
      }
      return { result: { cancelled } };
    }
    case 'generateLods': {
      if (!lodkit) throw new Error('the LODkit wasm package is not available');
      const { glb, report } = await lodkit.generateLods(message.bytes, message.options, { onProgress });
      return { result: { glb, report }, transfer: [glb.buffer] };
    }
    default:
      throw new Error(`unknown message type '${message.type}'`);
  }
}

self.onmessage = async (event) => {
  const { id } = event.data;
  const onProgress = (fraction, stage = 'simplify') => self.postMessage({ id, type: 'progress', fraction, stage });
  try {
    const { result, transfer = [] } = await handle(event.data, onProgress);
    self.postMessage({ id, type: 'done', result }, transfer);
  } catch (error) {
    self.postMessage({ id, type: 'error', message: String((error && error.message) || error), name: error && error.name });
  }
};
