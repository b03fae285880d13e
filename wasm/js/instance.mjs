// The WebAssembly instance behind the package: loading it, moving typed arrays in and out of its heap,
// reading the C layer's results (wasm/src/wasm_api.h), and telling an out-of-memory abort from a bad
// input. Internal: index.mjs is the public face.

import createLodkitModule from '../dist/lodkit_wasm.mjs';

// lodkit::StatusCode (core/include/lodkit/status.h), in enum order.
const STATUS_NAMES = [
  'Ok',
  'InvalidArgument',
  'SizeMismatch',
  'IndexOutOfRange',
  'NonFinite',
  'TooManyAttributes',
  'Cancelled',
  'EmptyMesh',
];

const PAGE_BYTES = 65536;
// The module's INITIAL_MEMORY (Emscripten's default, 16 MB): an imported memory may not start smaller.
const INITIAL_PAGES = 256;
// The module's MAXIMUM_MEMORY (wasm/CMakeLists.txt).
export const MAXIMUM_MEMORY_BYTES = 2 * 1024 * 1024 * 1024;

/**
 * Every failure of the package is a LodkitError. `code` is the core's status name ('InvalidArgument',
 * 'SizeMismatch', 'IndexOutOfRange', 'NonFinite', 'TooManyAttributes', 'Cancelled', 'EmptyMesh'), or
 * 'OutOfMemory', 'Aborted' (the instance died; it is reloaded), 'NotReady', 'Unsupported'.
 * `message` is the core's message unchanged, so it reads the same as the native library's.
 */
export class LodkitError extends Error {
  constructor(code, message) {
    super(message);
    this.name = code === 'Cancelled' ? 'AbortError' : 'LodkitError';
    this.code = code;
  }
}

/**
 * Instantiates the module. maximumMemory (bytes, optional, at most 2 GB) caps its heap: the memory is
 * imported, so a smaller WebAssembly.Memory can be handed in.
 */
/** The LodkitError that loadInstance would throw for these options, or null when they are valid. */
export function loadOptionsProblem({ maximumMemory } = {}) {
  if (maximumMemory === undefined) return null;
  if (!Number.isFinite(maximumMemory) || maximumMemory < INITIAL_PAGES * PAGE_BYTES || maximumMemory > MAXIMUM_MEMORY_BYTES) {
    return new LodkitError('InvalidArgument', `maximumMemory = ${maximumMemory} is not in [16 MB, 2 GB]`);
  }
  return null;
}

export async function loadInstance({ maximumMemory } = {}) {
  const moduleArguments = {};
  const problem = loadOptionsProblem({ maximumMemory });
  if (problem) throw problem;
  if (maximumMemory !== undefined) {
    moduleArguments.wasmMemory = new WebAssembly.Memory({
      initial: INITIAL_PAGES,
      maximum: Math.floor(maximumMemory / PAGE_BYTES),
    });
  }
  const module = await createLodkitModule(moduleArguments);
  const abortReasonAddress = module._lodkitWasmInit();
  return { module, abortReasonAddress, dead: false, maximumMemory: maximumMemory ?? MAXIMUM_MEMORY_BYTES };
}

/** Runs fn(module, heap) with a scope that frees every allocation it made, even when fn throws. */
export function withHeap(instance, operation, fn) {
  if (instance.dead) throw new LodkitError('Aborted', `lodkit: ${operation}: the module aborted earlier and is reloading; await ready`);
  const module = instance.module;
  const allocations = [];
  const heap = {
    // Copies a typed array (or null) into the heap; returns its address (0 for null or empty).
    copyIn(array) {
      if (array === null || array === undefined || array.byteLength === 0) return 0;
      const address = module._malloc(array.byteLength);
      if (address === 0) throw outOfMemory(instance, operation, array.byteLength);
      allocations.push(address);
      // module.HEAPU8, not a saved view: any call may have grown the heap and replaced the views.
      module.HEAPU8.set(new Uint8Array(array.buffer, array.byteOffset, array.byteLength), address);
      return address;
    },
    // Copies a string (UTF-8, NUL-terminated) into the heap.
    copyString(text) {
      const length = module.lengthBytesUTF8(text) + 1;
      const address = module._malloc(length);
      if (address === 0) throw outOfMemory(instance, operation, length);
      allocations.push(address);
      module.stringToUTF8(text, address, length);
      return address;
    },
  };
  try {
    return fn(module, heap);
  } catch (error) {
    if (error instanceof LodkitError) throw error;
    throw diagnoseAbort(instance, operation, error);
  } finally {
    if (!instance.dead) for (const address of allocations) module._free(address);
  }
}

function outOfMemory(instance, operation, bytes) {
  const limit = Math.round(instance.maximumMemory / (1024 * 1024));
  return new LodkitError(
    'OutOfMemory',
    `lodkit: ${operation}: out of memory (${bytes} more bytes needed; the WebAssembly heap is limited to ${limit} MB)`,
  );
}

// An exception out of the module means it aborted (no C++ exceptions are compiled in): mark it dead so
// the caller reloads it, and say why if the out-of-memory handler left its mark.
function diagnoseAbort(instance, operation, error) {
  instance.dead = true;
  const module = instance.module;
  const reason = module.HEAPU32[instance.abortReasonAddress >>> 2];
  if (reason === 1) {
    const limit = Math.round(instance.maximumMemory / (1024 * 1024));
    return new LodkitError(
      'OutOfMemory',
      `lodkit: ${operation}: out of memory (the WebAssembly heap is limited to ${limit} MB); the module is reloaded`,
    );
  }
  return new LodkitError('Aborted', `lodkit: ${operation}: the WebAssembly module aborted (${error?.message ?? error}); the module is reloaded`);
}

/**
 * Reads a LodkitWasmResult: throws a LodkitError when its status is not Ok, otherwise returns copies of
 * its arrays and its parsed report. The result is always freed.
 */
export function takeResult(instance, operation, result) {
  const module = instance.module;
  if (result === 0) throw outOfMemory(instance, operation, 0);
  try {
    const status = module._lodkitWasmResultStatus(result);
    if (status !== 0) {
      const message = module.UTF8ToString(module._lodkitWasmResultMessage(result));
      throw new LodkitError(STATUS_NAMES[status] ?? `Status${status}`, message);
    }
    const u32 = (address, count) => module.HEAPU32.slice(address >>> 2, (address >>> 2) + (count >>> 0));
    const f32 = (address, count) => module.HEAPF32.slice(address >>> 2, (address >>> 2) + (count >>> 0));
    const byteAddress = module._lodkitWasmResultBytes(result);
    return {
      indices: u32(module._lodkitWasmResultIndices(result), module._lodkitWasmResultIndexCount(result)),
      positions: f32(module._lodkitWasmResultPositions(result), module._lodkitWasmResultPositionCount(result)),
      attributes: f32(module._lodkitWasmResultAttributes(result), module._lodkitWasmResultAttributeCount(result)),
      sourceVertex: u32(module._lodkitWasmResultSourceVertex(result), module._lodkitWasmResultSourceVertexCount(result)),
      bytes: module.HEAPU8.slice(byteAddress, byteAddress + (module._lodkitWasmResultByteCount(result) >>> 0)),
      error: module._lodkitWasmResultError(result),
      report: JSON.parse(module.UTF8ToString(module._lodkitWasmResultReport(result))),
    };
  } finally {
    module._lodkitWasmResultFree(result);
  }
}

/** Whether this build of the module has an export (measure and generateLods depend on modules that may be absent). */
export function hasExport(instance, name) {
  return typeof instance.module[`_${name}`] === 'function';
}
