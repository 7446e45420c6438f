// The flown trajectory (trajectory.csv): its speed and the pose at any time.
import { countAtOrBefore } from './times.js';

export class Trajectory {
  constructor(columns) {
    this.time = columns.time_s ?? [];
    this.x = columns.x ?? [];
    this.y = columns.y ?? [];
    this.z = columns.z ?? [];
    this.yaw = columns.yaw_rad ?? columns.yaw ?? [];  // `yaw` in runs made before the unit was named
    this.speed = this.time.map((_, i) => Math.hypot(columns.vx[i], columns.vy[i], columns.vz[i]));
  }

  get length() {
    return this.time.length;
  }

  // The points flown up to time t.
  countUpTo(t) {
    return countAtOrBefore(this.time, t);
  }

  // Position and yaw at time t, linear between the samples (yaw along the shorter arc).
  poseAt(t) {
    const n = this.time.length;
    if (n === 0) return null;
    if (t <= this.time[0]) return this.sample(0, 0, 0);
    if (t >= this.time[n - 1]) return this.sample(n - 1, n - 1, 0);
    const i = Math.max(0, this.countUpTo(t) - 1);
    const a = (t - this.time[i]) / (this.time[i + 1] - this.time[i]);
    return this.sample(i, i + 1, a);
  }

  sample(i, j, a) {
    const lerp = (v) => v[i] + a * (v[j] - v[i]);
    let dyaw = this.yaw[j] - this.yaw[i];
    dyaw = Math.atan2(Math.sin(dyaw), Math.cos(dyaw));
    return { x: lerp(this.x), y: lerp(this.y), z: lerp(this.z), yaw: this.yaw[i] + a * dyaw };
  }
}
