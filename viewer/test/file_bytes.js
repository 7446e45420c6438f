// The bytes of the viewer files (inflated) as experiments/viewer_outputs.cpp and recording_view.cpp write
// them, for the tests.

// viewer_sc.bin.gz.
export function scTimelineBytes({ voxelSize, times, eventsPerSample, voxels, firstMeasured, events }) {
  // Voxel indices and event voxels go as differences to the previous entry (event voxels: in their sample).
  const deltas = voxels.map((v, i) => (i === 0 ? v : v.map((c, k) => c - voxels[i - 1][k])));
  const starts = new Set(eventsPerSample.map((_, s) => eventsPerSample.slice(0, s).reduce((a, b) => a + b, 0)));
  const eventDeltas = events.map((e, i) => (starts.has(i) ? e[0] : e[0] - events[i - 1][0]));
  const parts = [
    new TextEncoder().encode('SCXVSC01'), new Float64Array([voxelSize]), new Uint32Array([20]),
    new Uint32Array([times.length]), new Float64Array(times), new Uint32Array(eventsPerSample),
    new Uint32Array([voxels.length]), new Int32Array(deltas.flat()), new Uint32Array(firstMeasured),
    new Uint32Array([events.length]), new Uint32Array(eventDeltas), new Uint8Array(events.map((e) => e[1])),
    new Uint8Array(events.map((e) => e[2])),
  ];
  return concat(parts);
}

// The bytes of a viewer_planner.bin.gz (inflated): steps of { time, chosen, candidates: [[id, parent,
// cluster, x, y, z, yaw, gain, cost, utility]], clusters: [{ id, centroid, voxels: [[x, y, z]] }], tour }.
export function plannerBytes(steps) {
  const parts = [new TextEncoder().encode('SCXVPLN1'), new Uint32Array([steps.length])];
  for (const s of steps) {
    parts.push(new Float64Array([s.time]), new Int32Array([s.chosen]), new Uint32Array([s.candidates.length]),
      new Int32Array(s.candidates.flatMap((c) => c.slice(0, 3))), new Float32Array(s.candidates.flatMap((c) => c.slice(3))),
      new Uint32Array([s.clusters.length]));
    for (const c of s.clusters)
      parts.push(new Int32Array([c.id]), new Float32Array(c.centroid), new Uint32Array([c.voxels.length]), new Float32Array(c.voxels.flat()));
    parts.push(new Uint32Array([s.tour.length]), new Int32Array(s.tour));
  }
  return concat(parts);
}

// viewer_frames.bin.gz: { width, height, maxRange, times, depth: one array of bytes per frame }.
export function framesBytes({ width, height, maxRange, times, depth }) {
  return concat([new TextEncoder().encode('SCXVFRM1'), new Uint32Array([times.length, width, height]),
    new Float32Array([maxRange]), new Float64Array(times), new Uint8Array(depth.flat())]);
}

// viewer_completions.bin.gz: completions of { time, voxelSize, origin, dims, occupied: [[x, y, z, class]] }.
export function completionsBytes(completions) {
  const parts = [new TextEncoder().encode('SCXVCMP1'), new Uint32Array([completions.length])];
  for (const c of completions) {
    const [dx, dy, dz] = c.dims;
    const bits = new Uint8Array(Math.ceil((dx * dy * dz) / 8));
    const sorted = [...c.occupied].sort((a, b) => (a[0] + dx * (a[1] + dy * a[2])) - (b[0] + dx * (b[1] + dy * b[2])));
    for (const [x, y, z] of sorted) {
      const v = x + dx * (y + dy * z);
      bits[v >> 3] |= 1 << (v & 7);
    }
    parts.push(new Float64Array([c.time, c.voxelSize]), new Int32Array([...c.origin, ...c.dims]), bits,
      new Uint32Array([sorted.length]), new Uint8Array(sorted.map((o) => o[3])));
  }
  return concat(parts);
}

function concat(parts) {
  const out = new Uint8Array(parts.reduce((n, p) => n + p.byteLength, 0));
  let at = 0;
  for (const p of parts) {
    out.set(new Uint8Array(p.buffer, p.byteOffset, p.byteLength), at);
    at += p.byteLength;
  }
  return out;
}
