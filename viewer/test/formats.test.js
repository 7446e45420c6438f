import { test } from 'node:test';
import assert from 'node:assert/strict';
import { gzipSync } from 'node:zlib';
import { gunzip, parseCsv, parseMesh, parsePlanner, parseScTimeline, plyVertexCount } from '../src/formats.js';
import { plannerBytes, scTimelineBytes } from './file_bytes.js';

test('gunzip inflates what gzip wrote', async () => {
  const raw = new TextEncoder().encode('scx '.repeat(1000));
  assert.deepEqual(await gunzip(gzipSync(raw)), raw);
});

test('parseScTimeline reads every field of viewer_sc.bin.gz', () => {
  const bytes = scTimelineBytes({
    voxelSize: 0.08, times: [0, 1], eventsPerSample: [2, 1], voxels: [[1, 2, 3], [-4, 5, -6]],
    firstMeasured: [1, 0xffffffff], events: [[1, 0x02, 0], [0, 0x85, 3], [0, 0x03, 3]],
  });
  const sc = parseScTimeline(bytes);
  assert.equal(sc.voxelSize, 0.08);
  assert.equal(sc.levels, 20);
  assert.deepEqual([...sc.sampleTimes], [0, 1]);
  assert.deepEqual([...sc.eventsPerSample], [2, 1]);
  assert.deepEqual([...sc.indices], [1, 2, 3, -4, 5, -6]);
  assert.deepEqual([...sc.firstMeasured], [1, 0xffffffff]);
  assert.deepEqual([...sc.eventVoxel], [1, 0, 0]);  // 1 then 0 in one sample: a difference of -1 modulo 2^32
  assert.deepEqual([...sc.eventState], [0x02, 0x85, 0x03]);
  assert.deepEqual([...sc.eventLabel], [0, 3, 3]);
});

test('parseScTimeline refuses an event beyond the voxel table', () => {
  const bytes = scTimelineBytes({ voxelSize: 1, times: [0], eventsPerSample: [1], voxels: [[0, 0, 0]], firstMeasured: [0],
    events: [[1, 0x81, 1]] });
  assert.throws(() => parseScTimeline(bytes), /beyond the 1 voxels/);
});

test('parseScTimeline refuses a foreign, truncated or overlong file', () => {
  const good = scTimelineBytes({ voxelSize: 0.1, times: [0], eventsPerSample: [0], voxels: [], firstMeasured: [], events: [] });
  const foreign = good.slice();
  foreign[0] = 'X'.charCodeAt(0);
  assert.throws(() => parseScTimeline(foreign), /not a SCXVSC01 file/);
  assert.throws(() => parseScTimeline(good.subarray(0, good.length - 1)), /truncated/);
  const longer = new Uint8Array(good.length + 1);
  longer.set(good);
  assert.throws(() => parseScTimeline(longer), /1 bytes left over/);
});

test('parseMesh reads vertices, triangles and one value per triangle', () => {
  const parts = [new TextEncoder().encode('SCXVMSH1'), new Uint32Array([3]), new Float32Array([0, 0, 0, 1, 0, 0, 0, 1, 0]),
    new Uint32Array([1]), new Uint32Array([0, 1, 2]), new Float32Array([7.5])];
  const bytes = new Uint8Array(parts.reduce((n, p) => n + p.byteLength, 0));
  let at = 0;
  for (const p of parts) { bytes.set(new Uint8Array(p.buffer), at); at += p.byteLength; }
  const mesh = parseMesh(bytes);
  assert.deepEqual([...mesh.vertices], [0, 0, 0, 1, 0, 0, 0, 1, 0]);
  assert.deepEqual([...mesh.triangles], [0, 1, 2]);
  assert.deepEqual([...mesh.attribute], [7.5]);
});

test('parseCsv gives numeric columns, NaN for nan, strings otherwise', () => {
  const csv = parseCsv('time_s,kind,utility\n0.000,explore,1.5\n1.000,home,nan\n');
  assert.equal(csv.rows, 2);
  assert.deepEqual(csv.columns.time_s, [0, 1]);
  assert.deepEqual(csv.columns.kind, ['explore', 'home']);
  assert.equal(csv.columns.utility[0], 1.5);
  assert.ok(Number.isNaN(csv.columns.utility[1]));
});

test('plyVertexCount reads the header', () => {
  const ply = new TextEncoder().encode('ply\nformat binary_little_endian 1.0\nelement vertex 42\nend_header\n');
  assert.equal(plyVertexCount(ply), 42);
  assert.throws(() => plyVertexCount(new TextEncoder().encode('hello')), /not a PLY/);
});

test('parsePlanner reads each step: candidates, clusters and tour', () => {
  const steps = parsePlanner(plannerBytes([
    { time: 0.4, chosen: 7, candidates: [[0, -1, -1, 1, 2, 3, 0.5, 10, 0, 0], [7, 0, -1, 2, 2, 3, 1, 4, 1.5, 2.5]],
      clusters: [], tour: [] },
    { time: 2, chosen: -1, candidates: [], clusters: [{ id: 3, centroid: [1, 1, 1], voxels: [[1, 1, 1], [1, 2, 1]] }], tour: [3] },
  ]));
  assert.equal(steps.length, 2);
  assert.equal(steps[0].time, 0.4);
  assert.equal(steps[0].chosen, 7);
  assert.equal(steps[0].count, 2);
  assert.deepEqual([...steps[0].ints], [0, -1, -1, 7, 0, -1]);
  assert.deepEqual([...steps[0].floats], [1, 2, 3, 0.5, 10, 0, 0, 2, 2, 3, 1, 4, 1.5, 2.5]);
  assert.deepEqual([...steps[1].clusters[0].voxels], [1, 1, 1, 1, 2, 1]);
  assert.equal(steps[1].clusters[0].id, 3);
  assert.deepEqual([...steps[1].tour], [3]);
  assert.throws(() => parsePlanner(plannerBytes([]).subarray(0, 10)), /truncated/);
});

test('the parsers read a node Buffer (a view into a larger pool) as they read a Uint8Array', () => {
  const bytes = plannerBytes([{ time: 1, chosen: 0, candidates: [[0, -1, -1, 1, 2, 3, 0, 0, 0, 0.5]], clusters: [], tour: [] }]);
  const pooled = Buffer.from(bytes);  // small Buffers share node's 8-kB pool, at an offset
  const [step] = parsePlanner(pooled);
  assert.deepEqual([...step.ints], [0, -1, -1]);
  assert.deepEqual([...step.floats], [1, 2, 3, 0, 0, 0, 0.5]);
});
