// compare_worker.mjs — runs the comparison off the main thread (module worker). It owns three workers of
// its own: the LODkit package's LodkitWorker, meshopt_worker.mjs and distance_worker.mjs, so a result
// goes from simplifier to measure without passing through the page. The page receives only what it shows:
// meshes for the views, statistics for the table, numbers for the plot. (Routing every result through the
// main thread made it allocate and collect megabytes per plot point; the garbage collector's pauses then
// showed up as long tasks.)
//
// Messages in (worker_rpc.mjs protocol, { id, type, ... }):
//   connect                              → { available, reason }
//   setModel { indices, positions, attributes, layout, attributeStride } (shared arrays, kept) → {}
//   side { side: 'lodkit' | 'meshopt', target, lodkitOptions, meshoptWeights, lockBorder,
//          wantHeat, wantMesh }          → { mesh | null, stats } ; progress events for 'lodkit'
//   cancel                               → aborts the LODkit calls in flight (they reject 'Cancelled')
//   generateLods { bytes, options }      → { glb, report } ; progress events

import { connectLodkit } from './lodkit_engine.mjs';
import { WorkerRpc, forWorker } from './worker_rpc.mjs';

const MEASURE_SAMPLES = 100_000;

const meshoptRpc = new WorkerRpc(new URL('./meshopt_worker.mjs', import.meta.url));
const distanceRpc = new WorkerRpc(new URL('./distance_worker.mjs', import.meta.url));
let lodkit = null;
let connection = null;
let model = null;
let abortController = new AbortController();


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

async function runSide(message, onProgress) {
  const { side, target, lodkitOptions, meshoptWeights, lockBorder, wantHeat, wantMesh } = message;
  const { signal } = abortController;
  const mesh =
    side === 'lodkit'
      ? await lodkit.simplify(model, model.layout, { ...lodkitOptions, targetFaces: target }, { signal, onProgress })
      : await simplifyWithMeshopt(target, meshoptWeights, lockBorder);
  const stats = await measureResult(mesh, side === 'lodkit' ? mesh.report.scale : mesh.scale, wantHeat, signal);
  // The α each attribute kind ran with (the core's reading of the weights), for the LOD chain download.
  // Why LODkit stopped more than 5 % above the target, in its own words ('' when it did not); meshoptimizer
  // gives no reason.
  if (side === 'lodkit') {
    stats.alphaByKind = Object.fromEntries(model.layout.map((group, g) => [group.kind, mesh.report.attributeWeights[g]]));
    stats.stopNote = mesh.report.stopNote;
  }
  const transfer = stats.heat ? [stats.heat.heat.buffer] : [];
  if (!wantMesh) return { result: { mesh: null, stats }, transfer };
  transfer.push(mesh.indices.buffer, mesh.positions.buffer);
  if (mesh.attributes) transfer.push(mesh.attributes.buffer);
  const { indices, positions, attributes, error, timeMs } = mesh;
  return { result: { mesh: { indices, positions, attributes, error, timeMs }, stats }, transfer };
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
      const { indices, positions, attributes, layout, attributeStride } = message;
      model = { indices, positions, attributes, layout, attributeStride };
      await distanceRpc.call('setOriginal', { indices, positions });
      return { result: {} };
    }
    case 'side':
      if (!model) throw new Error('no model loaded');
      if (message.side === 'lodkit' && !lodkit) throw new Error('the LODkit wasm package is not available');
      return runSide(message, onProgress);
    case 'cancel':
      abortController.abort();
      abortController = new AbortController();
      return { result: {} };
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
  const onProgress = (fraction) => self.postMessage({ id, type: 'progress', fraction });
  try {
    const { result, transfer = [] } = await handle(event.data, onProgress);
    self.postMessage({ id, type: 'done', result }, transfer);
  } catch (error) {
    self.postMessage({ id, type: 'error', message: String((error && error.message) || error), name: error && error.name });
  }
};
