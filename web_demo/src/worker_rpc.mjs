// worker_rpc.mjs — promise-per-request wrapper around the demo's own module workers (meshopt_worker.mjs,
// distance_worker.mjs), which answer { id, type: 'progress' | 'done' | 'error', ... }.

// What to post for a typed array (null stays null): a shared one as it is (the worker sees the same
// memory), any other as a copy whose buffer is added to transfer, so the caller's array stays usable.
export function forWorker(array, transfer) {
  if (!array) return null;
  if (typeof SharedArrayBuffer !== 'undefined' && array.buffer instanceof SharedArrayBuffer) return array;
  const copy = array.slice();
  transfer.push(copy.buffer);
  return copy;
}

export class WorkerRpc {
  // url: the worker module's URL. Requests are answered in order by the worker (it is single-threaded),
  // so at most one runs at a time per worker.
  constructor(url) {
    this.url = url;
    this.nextId = 1;
    this.pending = new Map();
    this.start();
  }

  start() {
    this.worker = new Worker(this.url, { type: 'module' });
    this.worker.onmessage = (event) => this.receive(event.data);
    this.worker.onerror = (event) => {
      event.preventDefault();
      this.failAll(`worker ${this.url} failed: ${event.message || 'script error'}`);
    };
  }

  receive(message) {
    const request = this.pending.get(message.id);
    if (!request) return;
    if (message.type === 'progress') {
      if (request.onProgress) request.onProgress(message.fraction, message.stage);
      return;
    }
    this.pending.delete(message.id);
    if (message.type === 'done') request.resolve(message.result);
    else request.reject(new Error(message.message));
  }

  // A crashed (or cancelled: terminated on purpose) worker is replaced so the page keeps working; every
  // request in flight is rejected with text.
  failAll(text) {
    const requests = [...this.pending.values()];
    this.pending.clear();
    this.worker.terminate();
    this.start();
    for (const request of requests) request.reject(new Error(text));
  }

  // Sends { id, type, ...payload }; transfer lists buffers to move rather than copy (the caller must not
  // use them afterwards). Resolves to the worker's result.
  call(type, payload, transfer = [], onProgress = null) {
    const id = this.nextId++;
    return new Promise((resolve, reject) => {
      this.pending.set(id, { resolve, reject, onProgress });
      this.worker.postMessage({ id, type, ...payload }, transfer);
    });
  }
}
