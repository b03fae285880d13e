// The -msimd128 build of the module against the scalar one (wasm/dist), in the same node process on the
// same inputs. A benchmark program, not a test: it prints figures.
//
//   node wasm/bench/simd_bench.mjs [--module build/wasm-simd/dist/lodkit_wasm.mjs] [--runs 7]
//                                  [--ratio 0.1] [meshes...]
//
// Build the SIMD module first (wasm/README.md, "SIMD"). Per shared mesh: lodkit.simplify at --ratio with
// the mesh's attributes (as simplify_bench.mjs); per shared glTF asset: generateLods with levels
// 1, 0.5, 0.25 (the whole pipeline, meshopt decoding included). Each case first runs once per build
// untimed (compilation tier-up; its outputs are compared byte for byte), then --runs timed runs per
// build, alternating which build goes first so that a change of machine load hits both alike. Printed:
// the median and the spread (min–max) per build, and speed-up = scalar median / SIMD median.

import path from 'node:path';
import { readFileSync } from 'node:fs';

import * as scalar from '../js/index.mjs';
import { REPO_ROOT, sharedFile } from '../test/meshes.mjs';
import { bytesOf } from '../test/reference.mjs';
import { loadMeshes, median, parseArguments, timeOnce } from './bench_support.mjs';
import { loadVariant } from './variant.mjs';

const ASSETS = ['gltf/pirate-meshopt-compressed.glb', 'gltf/2CylinderEngine.glb', 'gltf/BoxTextured.glb'];

function sameBytes(a, b) {
  const x = bytesOf(a);
  const y = bytesOf(b);
  return x.length === y.length && x.every((value, i) => value === y[i]);
}

function sameSimplifyResult(a, b) {
  return a.error === b.error && sameBytes(a.indices, b.indices) && sameBytes(a.positions, b.positions) &&
    sameBytes(a.attributes, b.attributes) && sameBytes(a.sourceVertex, b.sourceVertex);
}

// Runs call(build) for both builds: one untimed run each, then `runs` timed ones, alternating order.
function compare(runs, call, same) {
  const first = { scalar: call(scalar), simd: call(simd) };
  const seconds = { scalar: [], simd: [] };
  for (let run = 0; run < runs; ++run) {
    const order = run % 2 === 0 ? ['scalar', 'simd'] : ['simd', 'scalar'];
    for (const name of order) seconds[name].push(timeOnce(() => call(name === 'scalar' ? scalar : simd)).seconds);
  }
  return { identical: same(first.scalar, first.simd), scalar: seconds.scalar, simd: seconds.simd };
}

const options = parseArguments(process.argv.slice(2), {
  module: path.join(REPO_ROOT, 'build/wasm-simd/dist/lodkit_wasm.mjs'), runs: 7, ratio: 0.1,
});
const simd = await loadVariant(options.module);
await scalar.ready;

const rows = [];
for (const { name, mesh } of loadMeshes(options.meshes)) {
  const callOptions = { targetFaces: Math.floor((mesh.indices.length / 3) * options.ratio), attributeLayout: mesh.attributeLayout };
  const row = compare(options.runs, (lodkit) => lodkit.simplify(mesh.indices, mesh.positions, mesh.attributes, callOptions), sameSimplifyResult);
  rows.push({ name: `simplify ${name}`, ...row });
  console.log(`${rows.at(-1).name}: done`);
}
for (const asset of ASSETS) {
  const file = sharedFile(asset);
  if (file === null) {
    console.log(`${asset}: skipped (../shared/data/${asset} is absent)`);
    continue;
  }
  const bytes = new Uint8Array(readFileSync(file));
  const lodOptions = { name: path.basename(asset), levels: [1, 0.5, 0.25] };
  const row = compare(options.runs, (lodkit) => lodkit.generateLods(bytes, lodOptions), (a, b) => sameBytes(a.glb, b.glb));
  rows.push({ name: `generateLods ${path.basename(asset)}`, ...row });
  console.log(`${rows.at(-1).name}: done`);
}

const format = (value, digits = 3) => value.toPrecision(digits);
const spread = (values) => `${format(Math.min(...values))}–${format(Math.max(...values))}`;
console.log(`\nscalar: wasm/dist/lodkit_wasm.mjs; SIMD: ${options.module}; ratio ${options.ratio}; median of ${options.runs} runs per build`);
console.log('case                                         scalar s (min–max)         SIMD s (min–max)           speed-up  outputs');
const speedups = [];
for (const row of rows) {
  const speedup = median(row.scalar) / median(row.simd);
  speedups.push(speedup);
  console.log(
    `${row.name.padEnd(44)} ${format(median(row.scalar)).padStart(7)} (${spread(row.scalar)})`.padEnd(68) +
      ` ${format(median(row.simd)).padStart(7)} (${spread(row.simd)})`.padEnd(27) +
      ` ${format(speedup).padStart(8)}  ${row.identical ? 'identical' : 'DIFFERENT'}`,
  );
}
const geometricMean = Math.exp(speedups.reduce((sum, value) => sum + Math.log(value), 0) / speedups.length);
console.log(`geometric mean speed-up ${format(geometricMean)}; median speed-up ${format(median(speedups))}`);
