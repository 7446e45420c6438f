// The SC layer at any time of a run, from viewer_sc.bin.gz's events (experiments/viewer_record.h):
// a voxel's state at sample s is its last event at or before s; it is measured at s when its first
// measurement is at or before s.

import { countAtOrBefore } from './times.js';

export const OCCUPIED_BIT = 0x80;

// The filters of the SC voxels; `sc_voxels` selects what the run's sc_voxels.ply holds at the end.
export const SC_FILTERS = {
  sc_voxels: 'predicted occupied, not measured (sc_voxels.ply)',
  occupied: 'predicted occupied (measured ones dimmed)',
  predicted: 'every predicted voxel (free ones too)',
};

export function confidenceLevel(state) {
  return (state & 0x7f) - 1;
}

export class ScTimeline {
  constructor(parsed) {
    Object.assign(this, parsed);
    this.voxelCount = parsed.firstMeasured.length;
    this.eventStart = new Uint32Array(parsed.sampleTimes.length + 1);
    for (let s = 0; s < parsed.sampleTimes.length; ++s)
      this.eventStart[s + 1] = this.eventStart[s] + parsed.eventsPerSample[s];
    if (this.eventStart[parsed.sampleTimes.length] !== parsed.eventVoxel.length)
      throw new Error('viewer_sc.bin.gz: the events per sample do not add up to the events');
    this.state = new Uint8Array(this.voxelCount);
    this.label = new Uint8Array(this.voxelCount);
    this.applied = -1;  // the sample whose state `state` and `label` hold
  }

  get endTime() {
    return this.sampleTimes.length ? this.sampleTimes[this.sampleTimes.length - 1] : 0;
  }

  // The last sample at or before time t (-1 before the first).
  sampleAt(t) {
    return countAtOrBefore(this.sampleTimes, t) - 1;
  }

  // Brings `state` and `label` to sample s, forward from the current one or replaying from the start.
  seek(s) {
    if (s < this.applied) {
      this.state.fill(0);
      this.label.fill(0);
      this.applied = -1;
    }
    for (let e = this.eventStart[this.applied + 1]; e < this.eventStart[s + 1]; ++e) {
      this.state[this.eventVoxel[e]] = this.eventState[e];
      this.label[this.eventVoxel[e]] = this.eventLabel[e];
    }
    this.applied = s;
  }

  // The voxels shown at sample s: { ids, measured } (measured[k]: voxel ids[k] was measured by then).
  visible(s, filter, minLevel) {
    this.seek(s);
    const ids = [], measured = [];
    for (let v = 0; v < this.voxelCount; ++v) {
      const st = this.state[v];
      if (st === 0 || confidenceLevel(st) < minLevel) continue;
      const occupied = (st & OCCUPIED_BIT) !== 0;
      const isMeasured = this.firstMeasured[v] <= s;
      if (filter === 'sc_voxels' && (!occupied || isMeasured)) continue;
      if (filter === 'occupied' && !occupied) continue;
      ids.push(v);
      measured.push(isMeasured);
    }
    return { ids, measured };
  }

  center(v, out) {
    out[0] = (this.indices[3 * v] + 0.5) * this.voxelSize;
    out[1] = (this.indices[3 * v + 1] + 0.5) * this.voxelSize;
    out[2] = (this.indices[3 * v + 2] + 0.5) * this.voxelSize;
    return out;
  }
}
