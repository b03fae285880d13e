// Helpers shared by the benchmark programs: the shared meshes with their attributes, and median timing.

import { performance } from 'node:perf_hooks';

import { readObj, readOff, sharedFile, withNormalsAndColors } from '../test/meshes.mjs';

/** The meshes the benchmarks run on by default (../shared/data/meshes). */
export const DEFAULT_MESHES = ['bunny00.off', 'armadillo.off', 'fandisk.off', 'cow.off', 'pirate.obj'];

/**
 * The named shared meshes as [{name, mesh: {indices, positions, attributes, attributeLayout}}]: OFF
 * meshes get smooth normals and a colour field, pirate.obj keeps its normals and UVs. An absent file
 * is left out with a message.
 */
export function loadMeshes(names) {
  const meshes = [];
  for (const name of names) {
    const file = sharedFile(`meshes/${name}`);
    if (file === null) console.log(`${name}: skipped (../shared/data/meshes/${name} is absent)`);
    else meshes.push({ name, mesh: name.endsWith('.obj') ? readObj(file) : withNormalsAndColors(readOff(file)) });
  }
  return meshes;
}

/**
 * Command-line options: `--name value` for each key of `defaults` (numbers parsed when the default is
 * a number), every other word a mesh name; {...defaults, meshes} with DEFAULT_MESHES when none is named.
 */
export function parseArguments(argv, defaults) {
  const options = { ...defaults, meshes: [] };
  for (let i = 0; i < argv.length; ++i) {
    const key = argv[i].startsWith('--') ? argv[i].slice(2) : null;
    if (key !== null && key in defaults) options[key] = typeof defaults[key] === 'number' ? Number(argv[++i]) : argv[++i];
    else options.meshes.push(argv[i]);
  }
  if (options.meshes.length === 0) options.meshes = DEFAULT_MESHES;
  return options;
}

export function median(values) {
  const sorted = [...values].sort((a, b) => a - b);
  return sorted[Math.floor(sorted.length / 2)];
}

/** Seconds taken by one call of fn, and its result. */
export function timeOnce(fn) {
  const started = performance.now();
  const result = fn();
  return { result, seconds: (performance.now() - started) / 1000 };
}

/** {result (of the last run), seconds: median over `runs` runs}. */
export function timed(runs, fn) {
  let result = null;
  const seconds = [];
  for (let run = 0; run < runs; ++run) {
    const once = timeOnce(fn);
    result = once.result;
    seconds.push(once.seconds);
  }
  return { result, seconds: median(seconds) };
}
