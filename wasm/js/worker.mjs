// The lodkit worker: runs index.mjs's calls off the caller's thread, one at a time, for LodkitWorker
// (worker-client.mjs). The same file is a browser module Worker and a node worker_threads Worker.
//
// Messages in:  {type: 'init', maximumMemory?}
//               {type: 'call', id, method: 'simplify'|'measure'|'generateLods', args, cancel?}
//               where cancel is an Int32Array over a SharedArrayBuffer: cancel[0] = 1 asks to stop.
// Messages out: {type: 'ready'} | {type: 'init-error', error}
//               {type: 'progress', id, fraction} (at most every 1 %)
//               {type: 'result', id, value} (typed arrays transferred) | {type: 'error', id, error: {code, message}}
// After a call that aborted the module (out of memory), the module is reloaded before the next call.

import { typedArrayBuffers } from './buffers.mjs';
import * as lodkit from './index.mjs';

const METHODS = { simplify: lodkit.simplify, measure: lodkit.measure, generateLods: lodkit.generateLods };
// Which argument of each method is its options object (where onProgress is installed).
const OPTIONS_ARGUMENT = { simplify: 3, measure: 2, generateLods: 1 };
const PROGRESS_STEP = 0.01;

function errorToMessage(error) {
  return { code: error?.code ?? 'Aborted', message: error?.message ?? String(error) };
}

function makeHandler(post) {
  let queue = Promise.resolve();

  async function run(message) {
    const { id, method, args, cancel } = message;
    const cancelled = () => cancel !== undefined && cancel !== null && Atomics.load(cancel, 0) === 1;
    try {
      await lodkit.init();
      if (cancelled()) throw new lodkit.LodkitError('Cancelled', 'lodkit: cancelled');
      const fn = METHODS[method];
      if (fn === undefined) throw new lodkit.LodkitError('InvalidArgument', `lodkit worker: unknown method '${method}'`);
      const callArgs = [...args];
      const optionsIndex = OPTIONS_ARGUMENT[method];
      let lastReported = -1;
      callArgs[optionsIndex] = {
        ...(callArgs[optionsIndex] ?? {}),
        onProgress(fraction) {
          if (fraction - lastReported >= PROGRESS_STEP || (fraction >= 1 && lastReported < 1)) {
            lastReported = fraction;
            post({ type: 'progress', id, fraction });
          }
          return !cancelled();
        },
      };
      const value = fn(...callArgs);
      post({ type: 'result', id, value }, typedArrayBuffers([value]));
    } catch (error) {
      post({ type: 'error', id, error: errorToMessage(error) });
    }
  }

  return (message) => {
    if (message?.type === 'init') {
      queue = queue.then(() =>
        lodkit.init(message.maximumMemory !== undefined ? { maximumMemory: message.maximumMemory } : undefined).then(
          () => post({ type: 'ready' }),
          (error) => post({ type: 'init-error', error: errorToMessage(error) }),
        ),
      );
    } else if (message?.type === 'call') {
      queue = queue.then(() => run(message));
    }
  };
}

const inNode = typeof process === 'object' && typeof process.versions?.node === 'string' && typeof self === 'undefined';
if (inNode) {
  const { parentPort } = await import('node:worker_threads');
  const handle = makeHandler((message, transfer) => parentPort.postMessage(message, transfer));
  parentPort.on('message', handle);
} else {
  const handle = makeHandler((message, transfer) => self.postMessage(message, transfer));
  self.onmessage = (event) => handle(event.data);
}
