// lodkit_engine.mjs — the demo's side of the LODkit WebAssembly package (/wasm/js/worker-client.mjs,
// class LodkitWorker: simplify, measure, generateLods returning promises, per call
// { onProgress, signal, transfer }). Inputs are copied here and then transferred, so the worker gets its
// own buffers without a second structured-clone copy on the main thread.
//
// The package is built separately (wasm/README.md); when it is missing or fails to start, connectLodkit()
// says why and the page shows that instead of LODkit results — it never substitutes other numbers.

const WORKER_CLIENT_URL = '/wasm/js/worker-client.mjs';
// The compiled module the package's JS loads (wasm/js/instance.mjs imports ../dist/lodkit_wasm.mjs); a
// build output, absent until the wasm package is built.
const MODULE_URL = '/wasm/dist/lodkit_wasm.mjs';
const HOW_TO_BUILD = 'Build the wasm package (see wasm/README.md); meshoptimizer runs alone until then.';

// Shared arrays (the loaded model, see main.mjs) are shared with the worker as they are; others are
// copied so that transferring them leaves the caller's arrays intact.
function copy(array) {
  if (!array) return null;
  if (typeof SharedArrayBuffer !== 'undefined' && array.buffer instanceof SharedArrayBuffer) return array;
  return array.slice();
}

// A mesh as the package takes it.
function packMesh(mesh, layout) {
  return {
    indices: copy(mesh.indices),
    positions: copy(mesh.positions),
    attributes: layout.length > 0 ? copy(mesh.attributes) : null,
    attributeLayout: layout,
  };
}

class LodkitEngine {
  constructor(worker) {
    this.worker = worker;
  }

  // mesh: { indices, positions, attributes } with layout; options: the package's simplify options.
  // Resolves to { indices, positions, attributes, error, timeMs }.
  async simplify(mesh, layout, options, { onProgress, signal } = {}) {
    const packed = packMesh(mesh, layout);
    const started = performance.now();
    const result = await this.worker.simplify(packed.indices, packed.positions, packed.attributes,
      { ...options, attributeLayout: layout }, { onProgress, signal, transfer: true });
    return { ...result, timeMs: performance.now() - started };
  }

  // Our measure between the original and a simplified mesh with the same layout.
  async measure(original, simplified, layout, samples, { signal } = {}) {
    return this.worker.measure(packMesh(original, layout), packMesh(simplified, layout), { samples },
      { signal, transfer: true });
  }

  // The whole pipeline on the model's file: resolves to { glb: Uint8Array, report }.
  async generateLods(bytes, options, { onProgress, signal } = {}) {
    return this.worker.generateLods(bytes.slice(), options, { onProgress, signal, transfer: true });
  }
}

// Resolves to { engine } or { engine: null, reason } (the text the page shows).
export async function connectLodkit() {
  const built = await fetch(MODULE_URL, { method: 'HEAD' }).then((response) => response.ok, () => false);
  if (!built) return { engine: null, reason: `not built: ${MODULE_URL} is missing. ${HOW_TO_BUILD}` };
  let module;
  try {
    module = await import(WORKER_CLIENT_URL);
  } catch (error) {
    return {
      engine: null,
      reason: `not built: ${WORKER_CLIENT_URL} could not be loaded (${error.message}). ${HOW_TO_BUILD}`,
    };
  }
  try {
    const worker = new module.LodkitWorker();
    if (worker.ready) await worker.ready;
    return { engine: new LodkitEngine(worker) };
  } catch (error) {
    return { engine: null, reason: `failed to start: ${error.message || error}` };
  }
}
