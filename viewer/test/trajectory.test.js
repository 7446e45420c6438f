import { test } from 'node:test';
import assert from 'node:assert/strict';
import { Trajectory } from '../src/trajectory.js';
import { classColor, colorMap } from '../src/colors.js';

const tr = new Trajectory({ time_s: [0, 1, 2], x: [0, 1, 1], y: [0, 0, 2], z: [1, 1, 1], yaw_rad: [3, -3, 0],
  vx: [0, 3, 0], vy: [0, 4, 0], vz: [0, 0, 0] });

test('speed is the norm of the velocity', () => {
  assert.deepEqual(tr.speed, [0, 5, 0]);
});

test('poseAt interpolates positions, and yaw along the shorter arc', () => {
  const p = tr.poseAt(0.5);
  assert.equal(p.x, 0.5);
  assert.equal(p.z, 1);
  // from 3 to -3 rad the short way passes pi: 3 + 0.5 * (2 pi - 6)
  assert.ok(Math.abs(p.yaw - (3 + 0.5 * (2 * Math.PI - 6))) < 1e-12);
  assert.deepEqual(tr.poseAt(5), { x: 1, y: 2, z: 1, yaw: 0 });
  assert.deepEqual(tr.poseAt(-1), { x: 0, y: 0, z: 1, yaw: 3 });
});

test('countUpTo counts the points flown by t', () => {
  assert.equal(tr.countUpTo(-1), 0);
  assert.equal(tr.countUpTo(1), 2);
  assert.equal(tr.countUpTo(9), 3);
});

test('class colours follow the NYU palette; class 0 shows as objects', () => {
  assert.deepEqual(classColor(3), [158 / 255, 216 / 255, 229 / 255]);
  assert.deepEqual(classColor(0), classColor(11));
  assert.deepEqual(colorMap(-1), colorMap(0));
  assert.deepEqual(colorMap(2), colorMap(1));
});

test('runs made before the unit was named give their yaw as `yaw`', () => {
  const old = new Trajectory({ time_s: [0], x: [0], y: [0], z: [1], yaw: [0.5], vx: [0], vy: [0], vz: [0] });
  assert.equal(old.poseAt(0).yaw, 0.5);
});
