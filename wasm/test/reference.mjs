// Runs a call through the native build of the C layer (wasm/test/native/reference_main.cpp, built as
// build/native/wasm/lodkit_wasm_reference) and reads its answer, for the WASM = native tests.

import { execFileSync } from 'node:child_process';
import { existsSync, mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import path from 'node:path';
import { REPO_ROOT } from './meshes.mjs';

// Known difference: natively Eigen vectorizes the core's 4×4 and dynamic-size solves with SSE2 (the
// x86-64 baseline) while em++ builds them scalar (Eigen 3.4 has no WebAssembly SIMD path, and its SSE
// path does not compile under em++), so their sums are rounded in another order and some collapses
// come out a last bit apart, which then changes later choices. The cure is EIGEN_DONT_VECTORIZE in
// core/CMakeLists.txt (measured: with it the simplify cases are byte-identical); until the core
// defines it the comparisons that depend on it are reported as TODO instead of failing the run, and
// once it does they count as plain tests.
export const NATIVE_VECTORIZES_EIGEN = /EIGEN_DONT_VECTORIZE/.test(readFileSync(path.join(REPO_ROOT, 'core/CMakeLists.txt'), 'utf8'))
  ? false
  : 'native Eigen is SSE2-vectorized, WASM scalar: needs EIGEN_DONT_VECTORIZE in core/CMakeLists.txt';

/** The helper's path, or null when the native build has not made it. LODKIT_NATIVE_BUILD overrides the folder. */
export function referenceHelper() {
  const folder = process.env.LODKIT_NATIVE_BUILD ?? path.join(REPO_ROOT, 'build/native');
  const file = path.join(folder, 'wasm/lodkit_wasm_reference');
  return existsSync(file) ? file : null;
}

function frame(header, arrays) {
  const entries = Object.entries(arrays).filter(([, array]) => array !== null && array !== undefined);
  const text = Buffer.from(JSON.stringify({ ...header, arrays: entries.map(([name, array]) => ({ name, bytes: array.byteLength })) }));
  const prefix = Buffer.alloc(8);
  prefix.write('LKW1', 0, 'latin1');
  prefix.writeUInt32LE(text.length, 4);
  return Buffer.concat([prefix, text, ...entries.map(([, array]) => Buffer.from(array.buffer, array.byteOffset, array.byteLength))]);
}

function unframe(bytes) {
  if (bytes.toString('latin1', 0, 4) !== 'LKW1') throw new Error('reference helper: bad response');
  const length = bytes.readUInt32LE(4);
  const header = JSON.parse(bytes.toString('utf8', 8, 8 + length));
  const arrays = {};
  let offset = 8 + length;
  for (const { name, bytes: size } of header.arrays) {
    arrays[name] = new Uint8Array(bytes.buffer.slice(bytes.byteOffset + offset, bytes.byteOffset + offset + size));
    offset += size;
  }
  return { header, arrays };
}

/** Runs `command` natively; returns {status, message, error, report, arrays: {name: Uint8Array}}. */
export function runReference(helper, command, options, arrays) {
  const folder = mkdtempSync(path.join(tmpdir(), 'lodkit-reference-'));
  try {
    const request = path.join(folder, 'request.bin');
    const response = path.join(folder, 'response.bin');
    writeFileSync(request, frame({ command, options }, arrays));
    execFileSync(helper, [request, response], { stdio: ['ignore', 'ignore', 'inherit'] });
    const { header, arrays: out } = unframe(readFileSync(response));
    return { ...header, arrays: out };
  } finally {
    rmSync(folder, { recursive: true, force: true });
  }
}

/** The bytes of a typed array, for byte-for-byte comparison. */
export function bytesOf(array) {
  return new Uint8Array(array.buffer, array.byteOffset, array.byteLength);
}
