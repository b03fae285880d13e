// plot.test.mjs — reading a curve's error at a triangle count (plot.mjs errorAt), with exact expectations.

import { test } from 'node:test';
import assert from 'node:assert/strict';
import { errorAt } from '../src/plot.mjs';

// error = 1 / triangles: a straight line of slope −1 in log–log, so interpolation on it is exact.
const CURVE = [{ triangles: 1000, error: 1e-3 }, { triangles: 100, error: 1e-2 }, { triangles: 10, error: 1e-1 }];

test('a point within 1 % of the count gives its own error, as measured', () => {
  assert.deepEqual(errorAt(CURVE, 100), { error: 1e-2, measuredAt: 100 });
  assert.deepEqual(errorAt(CURVE, 1005), { error: 1e-3, measuredAt: 1000 });
  assert.deepEqual(errorAt(CURVE, 99.5), { error: 1e-2, measuredAt: 100 });
});

test('between two points the error is interpolated in log–log', () => {
  const at = errorAt(CURVE, 316.2);
  assert.deepEqual(at.between, [100, 1000]);
  assert.ok(Math.abs(at.error - 1 / 316.2) < 1e-15, `${at.error}`);
  // Not linear in triangles: halfway in count (550) is not halfway in error.
  assert.ok(Math.abs(errorAt(CURVE, 550).error - 1 / 550) < 1e-15);
});

test('outside the curve there is no value (never extrapolated)', () => {
  assert.equal(errorAt(CURVE, 2000), null);
  assert.equal(errorAt(CURVE, 5), null);
  assert.equal(errorAt([], 100), null);
});

test('points with zero error are not on the log curve', () => {
  const curve = [{ triangles: 400, error: 0 }, { triangles: 200, error: 2e-3 }, { triangles: 100, error: 4e-3 }];
  assert.equal(errorAt(curve, 300), null);
  assert.ok(Math.abs(errorAt(curve, 141.42).error - 4e-3 / 1.4142) < 1e-8);
});
