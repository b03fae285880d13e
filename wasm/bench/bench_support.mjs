// Helpers shared by the benchmark programs: the shared meshes with their attributes, and median timing.

import { performance } from 'node:perf_hooks';

import { readObj, readOff, sharedFile, withNormalsAndColors } from '../test/meshes.mjs';

/** The meshes the benchmarks run on by default (../shared/data/meshes). */
export const DEFAULT_MESHES = ['bunny00.off', 'armadillo.off', 'fandisk.off', 'cow.off', 'pirate.obj'];

/**
 * A shared mesh as {indices, positions, attributes, attributeLayout}: OFF meshes get smooth normals and
 * a colour field, pirate.obj keeps its normals and UVs. null when the file is absent.
 */
export function loadMesh(name) {
  const file = sharedFile(`meshes/${name}`);
  if (file === null) return null;
  return name.endsWith('.obj') ? readObj(file) : withNormalsAndColors(readOff(file));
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
