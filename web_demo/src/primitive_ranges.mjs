// The flattened model's primitives are consecutive vertex ranges (flatten.mjs: primitives[i].vertexStart
// ascending); which one holds a vertex, by bisection.
export function primitiveOf(primitives, v) {
  let low = 0;
  let high = primitives.length - 1;
  while (low < high) {
    const middle = (low + high + 1) >> 1;
    if (primitives[middle].vertexStart <= v) low = middle;
    else high = middle - 1;
  }
  return low;
}
