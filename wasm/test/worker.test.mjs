// LodkitWorker: progress, cancellation, bad input and out-of-memory as rejected promises, and a worker
// that stays usable afterwards. The meshes are grids built here, so nothing depends on ../shared.

import assert from 'node:assert/strict';
import { test } from 'node:test';

import { loadLodkit } from './load.mjs';
import { grid } from './meshes.mjs';

const { lodkit, skip } = await loadLodkit();
const { LodkitWorker } = await import('../js/worker-client.mjs');

const MB = 1024 * 1024;

test('the worker gives the same result as a direct call, with progress reports in order', { skip }, async () => {
  // 45,000 faces on a bumpy grid: enough collapses for several progress reports (the core reports
  // every 4,096 collapses).
  const mesh = grid(150, 0.2);
  const worker = new LodkitWorker();
  try {
    const fractions = [];
    const result = await worker.simplify(mesh.indices, mesh.positions, null, { ratio: 0.1 }, { onProgress: (f) => fractions.push(f) });
    const direct = lodkit.simplify(mesh.indices, mesh.positions, null, { ratio: 0.1 });
    assert.deepEqual(result.indices, direct.indices);
    assert.deepEqual(result.positions, direct.positions);
    assert.equal(result.error, direct.error);
    assert.ok(fractions.length >= 2, `only ${fractions.length} progress reports`);
    for (let i = 1; i < fractions.length; ++i) assert.ok(fractions[i] >= fractions[i - 1], 'progress went backwards');
    assert.ok(fractions.every((f) => f >= 0 && f <= 1));
    assert.ok(result.report.finalFaces > 0 && result.report.finalFaces < result.report.initialFaces, 'nothing was simplified');
  } finally {
    worker.terminate();
  }
});

test('transfer: true moves the inputs to the worker', { skip }, async () => {
  const mesh = grid(20);
  const worker = new LodkitWorker();
  try {
    const result = await worker.simplify(mesh.indices, mesh.positions, null, { ratio: 0.5 }, { transfer: true });
    assert.equal(mesh.indices.byteLength, 0, 'indices were copied, not transferred');
    assert.equal(mesh.positions.byteLength, 0, 'positions were copied, not transferred');
    assert.ok(result.indices.length > 0);
  } finally {
    worker.terminate();
  }
});

test('a cancelled call rejects with an AbortError and the worker keeps working', { skip }, async () => {
  const big = grid(300, 0.2);
  const worker = new LodkitWorker();
  try {
    await worker.ready;
    const controller = new AbortController();
    let reports = 0;
    const started = worker.simplify(big.indices, big.positions, null, { ratio: 0.01 }, {
      signal: controller.signal,
      onProgress: () => {
        reports += 1;
        controller.abort();
      },
    });
    await assert.rejects(started, (error) => error.name === 'AbortError' && error.code === 'Cancelled');
    assert.ok(reports >= 1, 'no progress before the abort');

    const alreadyAborted = AbortSignal.abort();
    await assert.rejects(worker.simplify(big.indices, big.positions, null, {}, { signal: alreadyAborted }), { code: 'Cancelled' });

    const small = grid(10);
    const after = await worker.simplify(small.indices, small.positions, null, { ratio: 0.5 });
    assert.deepEqual(after.indices, lodkit.simplify(small.indices, small.positions, null, { ratio: 0.5 }).indices);
  } finally {
    worker.terminate();
  }
});

test('bad input rejects with the same message as a direct call', { skip }, async () => {
  const worker = new LodkitWorker();
  try {
    const indices = new Uint32Array([0, 1, 7]);
    const positions = new Float32Array(9);
    let direct = null;
    try {
      lodkit.simplify(indices, positions, null, {});
    } catch (error) {
      direct = error;
    }
    assert.ok(direct, 'the direct call accepted an index out of range');
    await assert.rejects(worker.simplify(indices, positions, null, {}), (error) => error.code === direct.code && error.message === direct.message);
    await assert.rejects(worker.simplify(indices, positions, null, { metric: 'nope' }), { code: 'InvalidArgument' });
  } finally {
    worker.terminate();
  }
});

test('running out of memory rejects with OutOfMemory and the worker recovers', { skip }, async () => {
  // A 32 MB heap holds this 180,000-face grid's input (3.3 MB) but not the simplifier's working memory,
  // so the allocation fails inside the core and the instance aborts.
  const worker = new LodkitWorker({ maximumMemory: 32 * MB });
  try {
    const big = grid(300);
    await assert.rejects(worker.simplify(big.indices, big.positions, null, { ratio: 0.1 }), (error) => {
      assert.equal(error.code, 'OutOfMemory', error.message);
      assert.match(error.message, /out of memory/);
      assert.match(error.message, /32 MB/);
      return true;
    });
    const small = grid(10);
    const after = await worker.simplify(small.indices, small.positions, null, { ratio: 0.5 });
    assert.ok(after.indices.length > 0 && after.indices.length < small.indices.length);
  } finally {
    worker.terminate();
  }
});

test('the direct API reloads its module after running out of memory', { skip }, async () => {
  await lodkit.init({ maximumMemory: 32 * MB });
  try {
    const big = grid(300);
    assert.throws(() => lodkit.simplify(big.indices, big.positions, null, { ratio: 0.1 }), { code: 'OutOfMemory' });
    assert.throws(() => lodkit.simplify(big.indices, big.positions, null, {}), (error) => ['NotReady', 'Aborted'].includes(error.code));
    await lodkit.ready;
    const small = grid(10);
    assert.ok(lodkit.simplify(small.indices, small.positions, null, { ratio: 0.5 }).indices.length > 0);
  } finally {
    await lodkit.init({});
  }
});

test('a refused init keeps the module and its options: it still works, and reloads after an abort with the good ones (issue 15, defect 8)', { skip }, async () => {
  await lodkit.init({ maximumMemory: 32 * MB });
  try {
    await assert.rejects(lodkit.init({ maximumMemory: 1 * MB }), { code: 'InvalidArgument' });
    await lodkit.ready;
    const small = grid(10);
    assert.ok(lodkit.simplify(small.indices, small.positions, null, { ratio: 0.5 }).indices.length > 0);
    // An abort (out of memory at 32 MB) reloads with the 32 MB of the last good init, not the refused 1 MB.
    const big = grid(300);
    assert.throws(() => lodkit.simplify(big.indices, big.positions, null, { ratio: 0.1 }), { code: 'OutOfMemory' });
    await lodkit.ready;
    assert.ok(lodkit.simplify(small.indices, small.positions, null, { ratio: 0.5 }).indices.length > 0);
    assert.throws(() => lodkit.simplify(big.indices, big.positions, null, { ratio: 0.1 }), { message: /limited to 32 MB/ });
    await lodkit.ready;
  } finally {
    await lodkit.init({});
  }
});
