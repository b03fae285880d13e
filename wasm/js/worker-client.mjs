// LodkitWorker: the lodkit API run in a worker (worker.mjs), so long calls never block the caller's
// thread. Same methods as index.mjs, each returning a promise and taking a last argument
// {onProgress(fraction), signal: AbortSignal, transfer: boolean}:
//   - onProgress is called with the fraction done (0..1) as the worker reports it;
//   - aborting the signal rejects the call at once with an AbortError (code 'Cancelled'). The running
//     call is stopped cooperatively through a shared flag when SharedArrayBuffer is available (node;
//     cross-origin-isolated pages); otherwise the worker is terminated and a fresh one takes the calls
//     still queued;
//   - transfer: true moves the input arrays' buffers to the worker instead of copying them (they are
//     detached afterwards). Results are always transferred back.
// Bad input rejects with the module's LodkitError; an out-of-memory abort rejects with code
// 'OutOfMemory' and the worker reloads its module, so the next call works. A worker that dies outright
// rejects what it had and is replaced on the next call. Works in browsers (module Worker) and in node
// (worker_threads); in node an idle worker does not keep the process alive.

import { typedArrayBuffers } from './buffers.mjs';
import { LodkitError } from './instance.mjs';

const inNode = typeof process === 'object' && typeof process.versions?.node === 'string' && typeof window === 'undefined';
const canShareFlags = typeof SharedArrayBuffer === 'function' && (inNode || globalThis.crossOriginIsolated === true);
const DEFAULT_URL = new URL('./worker.mjs', import.meta.url);

// One shape over node's Worker and the browser's.
async function startWorker(url, onMessage, onFailure) {
  if (inNode) {
    const { Worker } = await import('node:worker_threads');
    const worker = new Worker(url);
    worker.on('message', onMessage);
    worker.on('error', (error) => onFailure(`the worker failed: ${error?.message ?? error}`));
    worker.on('exit', (code) => onFailure(`the worker exited (code ${code})`));
    return {
      post: (message, transfer) => worker.postMessage(message, transfer),
      terminate: () => worker.terminate(),
      hold: (busy) => (busy ? worker.ref() : worker.unref()),
    };
  }
  const worker = new Worker(url, { type: 'module' });
  worker.onmessage = (event) => onMessage(event.data);
  worker.onerror = (event) => onFailure(`the worker failed: ${event?.message ?? 'error'}`);
  worker.onmessageerror = () => onFailure('a message from the worker could not be read');
  return { post: (message, transfer) => worker.postMessage(message, transfer), terminate: () => worker.terminate(), hold: () => {} };
}

function abortError() {
  return new LodkitError('Cancelled', 'lodkit: cancelled');
}

export class LodkitWorker {
  #url;
  #maximumMemory;
  #worker = null; // the adapter of the current worker, or null until a call needs one
  #starting = null; // promise of the adapter being started
  #generation = 0; // bumped whenever a worker is dropped, so late events of an old one are ignored
  #nextId = 1;
  #calls = new Map(); // id → {message, resolve, reject, onProgress, detach, transferred}
  #terminated = false;

  /**
   * options.maximumMemory: cap of the module's heap in bytes (16 MB..2 GB, default 2 GB).
   * options.url: where worker.mjs is served from, when a bundler moved it.
   */
  constructor({ maximumMemory, url } = {}) {
    this.#maximumMemory = maximumMemory;
    this.#url = url ?? DEFAULT_URL;
  }

  /** Resolves when the worker has loaded its module (starting it if needed). */
  get ready() {
    return this.#ensureWorker().then(() => undefined);
  }

  simplify(indices, positions, attributes, options = {}, call = {}) {
    return this.#call('simplify', [indices, positions, attributes, options], call);
  }

  measure(a, b, options = {}, call = {}) {
    return this.#call('measure', [a, b, options], call);
  }

  generateLods(bytes, options = {}, call = {}) {
    return this.#call('generateLods', [bytes, options], call);
  }

  /** Stops the worker; pending calls reject and later calls fail. */
  terminate() {
    this.#terminated = true;
    this.#dropWorker('the LodkitWorker was terminated', true);
  }

  #ensureWorker() {
    if (this.#terminated) return Promise.reject(new LodkitError('Aborted', 'lodkit: the LodkitWorker was terminated'));
    if (this.#starting) return this.#starting;
    const generation = this.#generation;
    this.#starting = new Promise((resolve, reject) => {
      let adapter = null;
      const onMessage = (message) => {
        if (generation !== this.#generation) return;
        if (message.type === 'ready') {
          adapter.hold(this.#calls.size > 0);
          resolve(adapter);
        }
        else if (message.type === 'init-error') reject(new LodkitError(message.error.code, message.error.message));
        else this.#onMessage(message);
      };
      const onFailure = (why) => {
        if (generation !== this.#generation) return;
        reject(new LodkitError('Aborted', `lodkit: ${why}`));
        this.#dropWorker(why, true);
      };
      startWorker(this.#url, onMessage, onFailure).then((started) => {
        adapter = started;
        if (generation !== this.#generation) {
          started.terminate();
          return;
        }
        this.#worker = started;
        started.post({ type: 'init', maximumMemory: this.#maximumMemory });
      }, reject);
    });
    this.#starting.catch(() => {});
    return this.#starting;
  }

  // Forgets the current worker. rejectAll: fail every pending call (the worker died); otherwise the
  // pending calls are sent again to the next worker (it was terminated to cancel one call).
  #dropWorker(why, rejectAll) {
    this.#generation += 1;
    const worker = this.#worker;
    this.#worker = null;
    this.#starting = null;
    if (worker) worker.terminate();
    if (rejectAll) {
      for (const [id, call] of this.#calls) {
        this.#calls.delete(id);
        call.detach();
        call.reject(new LodkitError('Aborted', `lodkit: ${why}`));
      }
    } else {
      for (const [id, call] of this.#calls) {
        if (!call.transferred) continue;
        this.#calls.delete(id);
        call.detach();
        call.reject(new LodkitError('Aborted', `lodkit: the worker was restarted (${why}) and this call's transferred inputs went with it`));
      }
      if (this.#calls.size > 0) {
        this.#ensureWorker().then((adapter) => {
          for (const call of this.#calls.values()) adapter.post(call.message, []);
        }, () => {});
      }
    }
  }

  #onMessage(message) {
    const call = this.#calls.get(message.id);
    if (call === undefined) return; // a cancelled call finishing
    if (message.type === 'progress') {
      if (call.onProgress) call.onProgress(message.fraction);
      return;
    }
    this.#finish(message.id);
    if (message.type === 'result') call.resolve(message.value);
    else call.reject(new LodkitError(message.error.code, message.error.message));
  }

  #finish(id) {
    const call = this.#calls.get(id);
    this.#calls.delete(id);
    call?.detach();
    if (this.#worker) this.#worker.hold(this.#calls.size > 0);
  }

  #call(method, args, { onProgress, signal, transfer = false } = {}) {
    if (signal?.aborted) return Promise.reject(abortError());
    const id = this.#nextId++;
    const cancel = canShareFlags ? new Int32Array(new SharedArrayBuffer(4)) : null;
    const message = { type: 'call', id, method, args, cancel };
    return new Promise((resolve, reject) => {
      const onAbort = () => {
        if (!this.#calls.has(id)) return;
        this.#finish(id);
        reject(abortError());
        if (cancel) Atomics.store(cancel, 0, 1);
        else this.#dropWorker('cancelled', false);
      };
      const detach = () => signal?.removeEventListener('abort', onAbort);
      signal?.addEventListener('abort', onAbort);
      // Copied (structured clone) unless asked to transfer, so a call can be sent again to a fresh
      // worker after a restart; transferred inputs cannot, and such a call rejects then.
      const transferList = transfer ? typedArrayBuffers(args) : [];
      this.#calls.set(id, { message, resolve, reject, onProgress, detach, transferred: transferList.length > 0 });
      this.#ensureWorker().then((adapter) => {
        if (!this.#calls.has(id)) return;
        adapter.hold(true);
        adapter.post(message, transferList);
      }, (error) => {
        if (!this.#calls.has(id)) return;
        this.#finish(id);
        reject(error);
      });
    });
  }
}
