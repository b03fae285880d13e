// lodkit — LODkit's simplifier (Hoppe 1999 quadrics on a wedge mesh), error measure and glTF LOD
// pipeline, compiled to WebAssembly. The same C++ as the native library, so the same input and options
// give the same bytes. Every call here is synchronous and runs on the calling thread; for long calls
// use LodkitWorker (worker-client.mjs), which runs them off the main thread with progress and
// cancellation. Types: index.d.ts.

import { LodkitError, loadInstance, loadOptionsProblem, withHeap, takeResult, hasExport } from './instance.mjs';
import { makeLodkitSimplifier } from './meshopt_shaped.mjs';

export { LodkitError };
export { LodkitWorker } from './worker-client.mjs';

let instance = null;
let loadOptions = {};
let latestLoad = 0; // loads may finish out of order: only the latest one started becomes `instance`

function startLoading() {
  const load = ++latestLoad;
  const loading = loadInstance(loadOptions).then((loaded) => {
    if (load === latestLoad) instance = loaded;
  });
  // Callers who never await `ready` must not see an unhandled rejection; those who do still get it.
  loading.catch(() => {});
  return loading;
}

/**
 * Resolves once the module is loaded. Re-assigned (ES module bindings are live) when the module has to
 * be reloaded after an abort, so `await ready` is always the way to wait for a usable module.
 */
export let ready = startLoading();

/**
 * Loads (or reloads) the module. options.maximumMemory (bytes, 16 MB..2 GB) caps its heap; without
 * options this only waits for the current load, reloading first if the module aborted.
 */
export function init(options) {
  if (options !== undefined) {
    // Refused options are not kept: the module, and every later reload, goes on with the last good ones.
    const problem = loadOptionsProblem(options);
    if (problem) return Promise.reject(problem);
    loadOptions = { ...options };
    ready = startLoading();
  } else if (instance !== null && instance.dead) {
    ready = startLoading();
  }
  return ready;
}

function current(operation) {
  if (instance === null) throw new LodkitError('NotReady', `lodkit: ${operation}: the module is not loaded yet; await ready first`);
  return instance;
}

// Runs one call of the C layer; if the module aborted during it, starts reloading it before rethrowing.
function callModule(operation, fn) {
  const active = current(operation);
  try {
    return withHeap(active, operation, fn);
  } catch (error) {
    if (active.dead && instance === active) ready = startLoading();
    throw error;
  }
}

function expectArray(operation, name, value, type, optional = false) {
  if (optional && (value === null || value === undefined)) return;
  if (!(value instanceof type)) {
    throw new LodkitError('InvalidArgument', `lodkit: ${operation}: ${name} must be a ${type.name}${optional ? ' or null' : ''}`);
  }
}

function expectObject(operation, name, value) {
  if (value === null || typeof value !== 'object') throw new LodkitError('InvalidArgument', `lodkit: ${operation}: ${name} must be an object`);
}

// The option keys the C layer reads, asked of the module (lodkitWasmOptionTable: the rows of its option
// table, lodkit/option_table.h, and the mesh keys of wasm/src/options_json.h) once per instance, so that
// no key is listed twice and none can be dropped here. Anything else (callbacks, signals) stays in JS.
function optionKeys(active) {
  if (active.optionKeys === undefined) {
    active.optionKeys = JSON.parse(active.module.UTF8ToString(active.module._lodkitWasmOptionTable()));
  }
  return active.optionKeys;
}

function pick(options, keys) {
  const picked = {};
  for (const key of keys) if (options[key] !== undefined) picked[key] = options[key];
  return picked;
}

// Installs options.onProgress (fraction → false to cancel) as the module's progress hook for one call.
function withProgress(active, onProgress, fn) {
  if (typeof onProgress !== 'function') return fn(false);
  active.module.lodkitProgress = onProgress;
  try {
    return fn(true);
  } finally {
    active.module.lodkitProgress = undefined;
  }
}

/**
 * Simplifies an indexed triangle list. attributes: vertexCount × m floats laid out as
 * options.attributeLayout says (null without attributes). See index.d.ts for every option.
 * Returns {indices, positions, attributes, error, sourceVertex, report}; throws a LodkitError.
 */
export function simplify(indices, positions, attributes, options = {}) {
  const operation = 'simplify';
  expectArray(operation, 'indices', indices, Uint32Array);
  expectArray(operation, 'positions', positions, Float32Array);
  expectArray(operation, 'attributes', attributes, Float32Array, true);
  expectObject(operation, 'options', options);
  expectArray(operation, 'options.vertexLock', options.vertexLock, Uint8Array, true);
  if (options.vertexLock && options.vertexLock.length * 3 !== positions.length) {
    throw new LodkitError('SizeMismatch', `lodkit: simplify: options.vertexLock has ${options.vertexLock.length} flags but there are ${positions.length / 3} vertices`);
  }
  return callModule(operation, (module, heap) =>
    withProgress(instance, options.onProgress, (reportProgress) => {
      const optionsText = JSON.stringify({ ...pick(options, optionKeys(instance).simplify), reportProgress });
      const result = module._lodkitWasmSimplify(
        heap.copyIn(indices), indices.length,
        heap.copyIn(positions), positions.length,
        heap.copyIn(attributes), attributes ? attributes.length : 0,
        heap.copyIn(options.vertexLock ?? null),
        heap.copyString(optionsText),
      );
      const taken = takeResult(instance, operation, result);
      return {
        indices: taken.indices,
        positions: taken.positions,
        attributes: options.attributeLayout && options.attributeLayout.length > 0 ? taken.attributes : null,
        error: taken.error,
        sourceVertex: taken.sourceVertex,
        report: taken.report,
      };
    }),
  );
}

function checkMeshArgument(operation, name, mesh) {
  expectObject(operation, name, mesh);
  expectArray(operation, `${name}.indices`, mesh.indices, Uint32Array);
  expectArray(operation, `${name}.positions`, mesh.positions, Float32Array);
  expectArray(operation, `${name}.attributes`, mesh.attributes, Float32Array, true);
}

/**
 * Measures how far mesh b (the simplified one) deviates from mesh a (the original): meshes are
 * {indices, positions, attributes?, attributeLayout?}. options: {samples = 1e6, seed = 1}.
 * Returns {geometricRms, geometricMax, relativeRms, relativeMax, hausdorff, diagonal,
 * originalToSimplified, simplifiedToOriginal, attributes: [{kind, width, rms, max, meanAngleDeg?, maxAngleDeg?}]}.
 */
export function measure(a, b, options = {}) {
  const operation = 'measure';
  checkMeshArgument(operation, 'a', a);
  checkMeshArgument(operation, 'b', b);
  expectObject(operation, 'options', options);
  if (!hasExport(current(operation), 'lodkitWasmMeasure')) {
    throw new LodkitError('Unsupported', 'lodkit: measure: this build of the module has no error measure');
  }
  return callModule(operation, (module, heap) => {
    const optionsText = JSON.stringify({
      ...pick(options, optionKeys(instance).measure),
      originalLayout: a.attributeLayout ?? [],
      simplifiedLayout: b.attributeLayout ?? [],
    });
    const result = module._lodkitWasmMeasure(
      heap.copyIn(a.indices), a.indices.length,
      heap.copyIn(a.positions), a.positions.length,
      heap.copyIn(a.attributes ?? null), a.attributes ? a.attributes.length : 0,
      heap.copyIn(b.indices), b.indices.length,
      heap.copyIn(b.positions), b.positions.length,
      heap.copyIn(b.attributes ?? null), b.attributes ? b.attributes.length : 0,
      heap.copyString(optionsText),
    );
    return takeResult(instance, operation, result).report;
  });
}

/** Whether this build of the module has the glTF pipeline (generateLods); needs `ready`. */
export function hasPipeline() {
  return hasExport(current('hasPipeline'), 'lodkitWasmGenerateLods');
}

/**
 * Runs the glTF pipeline on a .glb (or a .gltf with its side files in options.resources, a
 * name → Uint8Array map): every mesh gets a LOD chain, written back as a .glb.
 * Returns {glb: Uint8Array, report}.
 */
export function generateLods(bytes, options = {}) {
  const operation = 'generateLods';
  expectArray(operation, 'bytes', bytes, Uint8Array);
  expectObject(operation, 'options', options);
  if (!hasExport(current(operation), 'lodkitWasmGenerateLods')) {
    throw new LodkitError('Unsupported', 'lodkit: generateLods: this build of the module has no glTF pipeline');
  }
  const resources = options.resources ?? {};
  expectObject(operation, 'options.resources', resources);
  const names = Object.keys(resources).sort();
  for (const name of names) expectArray(operation, `options.resources[${JSON.stringify(name)}]`, resources[name], Uint8Array);
  return callModule(operation, (module, heap) =>
    withProgress(instance, options.onProgress, (reportProgress) => {
      const addresses = new Uint32Array(names.length);
      const sizes = new Uint32Array(names.length);
      names.forEach((name, i) => {
        addresses[i] = heap.copyIn(resources[name]);
        sizes[i] = resources[name].length;
      });
      const optionsText = JSON.stringify({ ...pick(options, optionKeys(instance).lods), resourceNames: names, reportProgress });
      const result = module._lodkitWasmGenerateLods(
        heap.copyIn(bytes), bytes.length,
        heap.copyIn(addresses), heap.copyIn(sizes), names.length,
        heap.copyString(optionsText),
      );
      const taken = takeResult(instance, operation, result);
      return { glb: taken.bytes, report: taken.report };
    }),
  );
}

/**
 * An object shaped like meshoptimizer's MeshoptSimplifier (so gltf-transform's
 * simplify({simplifier: LodkitSimplifier}) takes it unchanged): output indices refer to the input
 * vertices (edge collapses onto existing vertices), strides are in floats, errors are relative to the
 * mesh extent unless 'ErrorAbsolute' is passed.
 */
export const LodkitSimplifier = makeLodkitSimplifier({
  ready: () => ready,
  simplify,
});
