import { test } from 'node:test';
import assert from 'node:assert/strict';
import { countAtOrBefore } from '../src/times.js';

test('countAtOrBefore counts the times at or before t', () => {
  const times = [0, 2, 2, 5];
  assert.equal(countAtOrBefore(times, -1), 0);
  assert.equal(countAtOrBefore(times, 0), 1);
  assert.equal(countAtOrBefore(times, 1.99), 1);
  assert.equal(countAtOrBefore(times, 2), 3);
  assert.equal(countAtOrBefore(times, 2 - 1e-10), 3);  // within the tolerance of times written as text
  assert.equal(countAtOrBefore(times, 100), 4);
  assert.equal(countAtOrBefore([], 3), 0);
  assert.equal(countAtOrBefore(new Float64Array([1, 3]), 2), 1);
});
