// The ArrayBuffers behind the typed arrays of a call's arguments or result, for postMessage's transfer
// list (the worker and its client both move typed arrays instead of copying them).

/** Every distinct ArrayBuffer reachable through typed arrays in values (objects and arrays, 3 levels deep). */
export function typedArrayBuffers(values) {
  const buffers = new Set();
  const visit = (item, depth) => {
    if (ArrayBuffer.isView(item)) buffers.add(item.buffer);
    else if (item && typeof item === 'object' && depth < 3) for (const key of Object.keys(item)) visit(item[key], depth + 1);
  };
  for (const value of values) visit(value, 0);
  // A SharedArrayBuffer is shared, not transferred (and cannot be listed).
  return [...buffers].filter((buffer) => !(typeof SharedArrayBuffer === 'function' && buffer instanceof SharedArrayBuffer));
}
