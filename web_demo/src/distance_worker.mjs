// distance_worker.mjs — the error heat map off the main thread (module worker).
//
// Messages in:
//   { id, type: 'setOriginal', indices, positions }       builds and keeps the BVH of the loaded model
//   { id, type: 'heat', indices, positions }               a simplified mesh (positions in the same space)
// Messages out: { id, type: 'progress', fraction } and { id, type: 'done', result } or
//   { id, type: 'error', message }. 'heat' results: { heat: Float32Array (per simplified vertex, absolute
//   distance), max, rms, diagonal (of the original's bounding box), timeMs } — see vertexHeat().

import { boundingDiagonal, buildBvh, vertexHeat } from './closest_point.mjs';

let originalBvh = null;
let originalDiagonal = 0;

self.onmessage = (event) => {
  const { id, type } = event.data;
  const started = performance.now();
  if (type === 'setOriginal') {
    originalBvh = buildBvh(event.data.indices, event.data.positions);
    originalDiagonal = boundingDiagonal(event.data.positions);
    self.postMessage({ id, type: 'done', result: { timeMs: performance.now() - started } });
    return;
  }
  if (type === 'heat') {
    if (!originalBvh) {
      self.postMessage({ id, type: 'error', message: 'distance worker: no original model set' });
      return;
    }
    const simplified = { indices: event.data.indices, positions: event.data.positions };
    const { heat, max, rms } = vertexHeat(originalBvh, simplified, (fraction) =>
      self.postMessage({ id, type: 'progress', fraction }),
    );
    const result = { heat, max, rms, diagonal: originalDiagonal, timeMs: performance.now() - started };
    self.postMessage({ id, type: 'done', result }, [heat.buffer]);
    return;
  }
  self.postMessage({ id, type: 'error', message: `distance worker: unknown message type '${type}'` });
};
