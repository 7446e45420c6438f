// The bytes of a viewer_sc.bin.gz (inflated) as experiments/viewer_outputs.cpp writes them, for the tests.
export function scTimelineBytes({ voxelSize, times, eventsPerSample, voxels, firstMeasured, events }) {
  const parts = [
    new TextEncoder().encode('SCXVSC01'), new Float64Array([voxelSize]), new Uint32Array([20]),
    new Uint32Array([times.length]), new Float64Array(times), new Uint32Array(eventsPerSample),
    new Uint32Array([voxels.length]), new Int32Array(voxels.flat()), new Uint32Array(firstMeasured),
    new Uint32Array([events.length]), new Uint32Array(events.map((e) => e[0])), new Uint8Array(events.map((e) => e[1])),
    new Uint8Array(events.map((e) => e[2])),
  ];
  const out = new Uint8Array(parts.reduce((n, p) => n + p.byteLength, 0));
  let at = 0;
  for (const p of parts) {
    out.set(new Uint8Array(p.buffer, p.byteOffset, p.byteLength), at);
    at += p.byteLength;
  }
  return out;
}
