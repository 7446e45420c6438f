import { test } from 'node:test';
import assert from 'node:assert/strict';
import { parseScTimeline } from '../src/formats.js';
import { ScTimeline, confidenceLevel } from '../src/timeline.js';
import { scTimelineBytes } from './file_bytes.js';

const NEVER = 0xffffffff;
// Three voxels over three samples (t = 0, 1, 2):
//   0: occupied at level 4 from sample 0, measured from sample 1
//   1: free (level 1) at sample 0, occupied at level 10 from sample 2
//   2: occupied at level 0 from sample 1, never measured
function timeline() {
  return new ScTimeline(parseScTimeline(scTimelineBytes({
    voxelSize: 0.5, times: [0, 1, 2], eventsPerSample: [2, 1, 1],
    voxels: [[0, 0, 0], [1, 0, 0], [2, 0, 0]], firstMeasured: [1, NEVER, NEVER],
    events: [[0, 0x80 | 5, 3], [1, 2, 0], [2, 0x80 | 1, 7], [1, 0x80 | 11, 5]],
  })));
}

test('sampleAt picks the last sample at or before t', () => {
  const sc = timeline();
  assert.equal(sc.sampleAt(-0.5), -1);
  assert.equal(sc.sampleAt(0), 0);
  assert.equal(sc.sampleAt(1.99), 1);
  assert.equal(sc.sampleAt(2), 2);
  assert.equal(sc.sampleAt(100), 2);
  assert.equal(sc.endTime, 2);
});

test('the sc_voxels filter holds the occupied voxels not measured by then', () => {
  const sc = timeline();
  assert.deepEqual(sc.visible(0, 'sc_voxels', 0).ids, [0]);
  assert.deepEqual(sc.visible(1, 'sc_voxels', 0).ids, [2]);
  assert.deepEqual(sc.visible(2, 'sc_voxels', 0).ids, [1, 2]);
});

test('seeking backwards replays from the start', () => {
  const sc = timeline();
  sc.visible(2, 'sc_voxels', 0);
  assert.deepEqual(sc.visible(0, 'predicted', 0).ids, [0, 1]);
  assert.deepEqual(sc.visible(1, 'predicted', 0), { ids: [0, 1, 2], measured: [true, false, false] });
  assert.equal(sc.label[0], 3);
  assert.equal(sc.label[2], 7);
});

test('the occupied filter keeps measured voxels and the confidence level cuts below it', () => {
  const sc = timeline();
  assert.deepEqual(sc.visible(2, 'occupied', 0).ids, [0, 1, 2]);
  assert.deepEqual(sc.visible(2, 'occupied', 4).ids, [0, 1]);
  assert.deepEqual(sc.visible(2, 'occupied', 5).ids, [1]);
  assert.equal(confidenceLevel(0x80 | 11), 10);
});

test('the voxel centre is (index + 0.5) voxel size', () => {
  assert.deepEqual(timeline().center(1, [0, 0, 0]), [0.75, 0.25, 0.25]);
});

test('events that do not add up are refused', () => {
  const bytes = scTimelineBytes({ voxelSize: 1, times: [0], eventsPerSample: [2], voxels: [[0, 0, 0]], firstMeasured: [NEVER],
    events: [[0, 0x81, 1]] });
  assert.throws(() => new ScTimeline(parseScTimeline(bytes)), /do not add up/);
});
