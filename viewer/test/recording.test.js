import { test } from 'node:test';
import assert from 'node:assert/strict';
import { parseCompletions, parseFrames } from '../src/formats.js';
import { completionVoxels, depthImage } from '../src/recording.js';
import { colorMap } from '../src/colors.js';
import { completionsBytes, framesBytes } from './file_bytes.js';

test('parseFrames reads the size, range, times and every frame\'s depth', () => {
  const frames = parseFrames(framesBytes({ width: 2, height: 1, maxRange: 5, times: [0, 0.2], depth: [[0, 255], [1, 128]] }));
  assert.deepEqual([frames.count, frames.width, frames.height, frames.maxRange], [2, 2, 1, 5]);
  assert.deepEqual([...frames.times], [0, 0.2]);
  assert.deepEqual([...frames.depth], [0, 255, 1, 128]);
  assert.throws(() => parseFrames(framesBytes({ width: 2, height: 1, maxRange: 5, times: [0], depth: [[0, 255]] }).subarray(0, 30)),
    /truncated/);
});

test('depthImage colours a frame: no return black, the range by the colour map', () => {
  const frames = parseFrames(framesBytes({ width: 2, height: 1, maxRange: 5, times: [0, 1], depth: [[9, 9], [0, 255]] }));
  const rgba = depthImage(frames, 1);
  assert.deepEqual([...rgba.subarray(0, 4)], [0, 0, 0, 255]);
  const far = colorMap(1).map((c) => Math.round(255 * c));
  assert.deepEqual([...rgba.subarray(4, 7)].map(Math.round), far.map((c) => Math.min(255, c)));
});

test('completionVoxels gives the centres and classes of the occupied voxels, x fastest', () => {
  const [c] = parseCompletions(completionsBytes([{ time: 1, voxelSize: 0.5, origin: [10, -2, 0], dims: [3, 2, 2],
    occupied: [[2, 1, 1, 7], [0, 0, 0, 3], [1, 1, 0, 4]] }]));
  assert.equal(c.time, 1);
  const { centers, classes } = completionVoxels(c);
  assert.deepEqual([...classes], [3, 4, 7]);
  assert.deepEqual([...centers], [5.25, -0.75, 0.25, 5.75, -0.25, 0.25, 6.25, -0.25, 0.75]);
});

test('parseCompletions refuses a class count that disagrees with the occupied bits', () => {
  const bytes = completionsBytes([{ time: 0, voxelSize: 1, origin: [0, 0, 0], dims: [2, 1, 1],
    occupied: [[0, 0, 0, 1], [1, 0, 0, 2]] }]);
  bytes[bytes.length - 7] = 0b01;  // the bits (one byte before K and the 2 classes): voxel 1 cleared
  assert.throws(() => parseCompletions(bytes), /1 occupied voxels but 2 classes/);
});
