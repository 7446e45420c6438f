import { test } from 'node:test';
import assert from 'node:assert/strict';
import { gzipSync } from 'node:zlib';
import { gunzip, parseCsv, parseMesh, parseScTimeline, plyVertexCount } from '../src/formats.js';
import { scTimelineBytes } from './sc_file.js';

test('gunzip inflates what gzip wrote', async () => {
  const raw = new TextEncoder().encode('scx '.repeat(1000));
  assert.deepEqual(await gunzip(gzipSync(raw)), raw);
});

test('parseScTimeline reads every field of viewer_sc.bin.gz', () => {
  const bytes = scTimelineBytes({
    voxelSize: 0.08, times: [0, 1], eventsPerSample: [2, 1], voxels: [[1, 2, 3], [-4, 5, -6]],
    firstMeasured: [1, 0xffffffff], events: [[0, 0x85, 3], [1, 0x02, 0], [0, 0x03, 3]],
  });
  const sc = parseScTimeline(bytes);
  assert.equal(sc.voxelSize, 0.08);
  assert.equal(sc.levels, 20);
  assert.deepEqual([...sc.sampleTimes], [0, 1]);
  assert.deepEqual([...sc.eventsPerSample], [2, 1]);
  assert.deepEqual([...sc.indices], [1, 2, 3, -4, 5, -6]);
  assert.deepEqual([...sc.firstMeasured], [1, 0xffffffff]);
  assert.deepEqual([...sc.eventVoxel], [0, 1, 0]);
  assert.deepEqual([...sc.eventState], [0x85, 0x02, 0x03]);
  assert.deepEqual([...sc.eventLabel], [3, 0, 3]);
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
