// Readers of the files a run writes (experiments/mission_outputs.h, experiments/viewer_outputs.h).
// Pure functions of bytes and text, so that node's test runner checks them without a browser.

// The bytes of a gzip stream, inflated by the platform's DecompressionStream (browsers, node >= 18).
export async function gunzip(bytes) {
  const stream = new Blob([bytes]).stream().pipeThrough(new DecompressionStream('gzip'));
  return new Uint8Array(await new Response(stream).arrayBuffer());
}

// Little-endian fields read in order; typed arrays are copied out, so no alignment is needed.
class Fields {
  constructor(bytes, name) {
    this.bytes = bytes;
    this.view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
    this.at = 0;
    this.name = name;
  }
  need(n) {
    if (this.at + n > this.bytes.byteLength) throw new Error(`${this.name}: truncated at byte ${this.at}`);
  }
  magic(expected) {
    this.need(8);
    const got = new TextDecoder().decode(this.bytes.subarray(this.at, this.at + 8));
    if (got !== expected) throw new Error(`${this.name}: not a ${expected} file`);
    this.at += 8;
  }
  u32() { this.need(4); const v = this.view.getUint32(this.at, true); this.at += 4; return v; }
  i32() { this.need(4); const v = this.view.getInt32(this.at, true); this.at += 4; return v; }
  f32() { this.need(4); const v = this.view.getFloat32(this.at, true); this.at += 4; return v; }
  f64() { this.need(8); const v = this.view.getFloat64(this.at, true); this.at += 8; return v; }
  array(Type, count) {
    const n = count * Type.BYTES_PER_ELEMENT;
    this.need(n);
    // A copy of its own (Uint8Array's slice: node's Buffer.slice would share the whole pool).
    const out = new Type(Uint8Array.prototype.slice.call(this.bytes, this.at, this.at + n).buffer);
    this.at += n;
    return out;
  }
  end() {
    if (this.at !== this.bytes.byteLength) throw new Error(`${this.name}: ${this.bytes.byteLength - this.at} bytes left over`);
  }
}

// viewer_sc.bin.gz, inflated.
export function parseScTimeline(bytes, name = 'viewer_sc.bin.gz') {
  const f = new Fields(bytes, name);
  f.magic('SCXVSC01');
  const voxelSize = f.f64();
  const levels = f.u32();
  const samples = f.u32();
  const sampleTimes = f.array(Float64Array, samples);
  const eventsPerSample = f.array(Uint32Array, samples);
  const voxels = f.u32();
  const indices = f.array(Int32Array, 3 * voxels);
  const firstMeasured = f.array(Uint32Array, voxels);
  const events = f.u32();
  const eventVoxel = f.array(Uint32Array, events);
  const eventState = f.array(Uint8Array, events);
  const eventLabel = f.array(Uint8Array, events);
  f.end();
  // Both are stored as differences to the previous entry (event voxels: within their sample).
  for (let i = 3; i < indices.length; ++i) indices[i] += indices[i - 3];
  for (let s = 0, e = 0; s < samples; ++s)
    for (let k = 0; k < eventsPerSample[s]; ++k, ++e) if (k > 0) eventVoxel[e] += eventVoxel[e - 1];
  if (eventVoxel.some((v) => v >= voxels)) throw new Error(`${name}: an event names a voxel beyond the ${voxels} voxels`);
  return { voxelSize, levels, sampleTimes, eventsPerSample, indices, firstMeasured, eventVoxel, eventState, eventLabel };
}

// viewer_world.bin.gz and viewer_mesh.bin.gz, inflated: vertices, triangles, one value per triangle.
export function parseMesh(bytes, name = 'mesh') {
  const f = new Fields(bytes, name);
  f.magic('SCXVMSH1');
  const vertices = f.array(Float32Array, 3 * f.u32());
  const triangleCount = f.u32();
  const triangles = f.array(Uint32Array, 3 * triangleCount);
  const attribute = f.array(Float32Array, triangleCount);
  f.end();
  return { vertices, triangles, attribute };
}

// A CSV with a header line, as columns of numbers (non-numeric cells stay strings).
export function parseCsv(text) {
  const lines = text.split('\n').filter((l) => l.length > 0);
  if (lines.length === 0) return { columns: {}, rows: 0 };
  const names = lines[0].split(',');
  const columns = Object.fromEntries(names.map((n) => [n, []]));
  for (const line of lines.slice(1)) {
    const cells = line.split(',');
    names.forEach((n, i) => {
      const v = Number(cells[i]);
      columns[n].push(cells[i] === 'nan' ? NaN : Number.isNaN(v) ? cells[i] : v);
    });
  }
  return { columns, rows: lines.length - 1 };
}

// The vertex count in the header of a PLY file (sc_voxels.ply).
export function plyVertexCount(bytes) {
  const head = new TextDecoder().decode(bytes.subarray(0, Math.min(bytes.byteLength, 4096)));
  const m = head.match(/element vertex (\d+)/);
  if (!m) throw new Error('not a PLY file with vertices');
  return Number(m[1]);
}

// viewer_planner.bin.gz, inflated: what the planner weighed at each replanning step, in time order.
export function parsePlanner(bytes, name = 'viewer_planner.bin.gz') {
  const f = new Fields(bytes, name);
  f.magic('SCXVPLN1');
  const steps = [];
  for (let k = f.u32(); k > 0; --k) {
    const time = f.f64();
    const chosen = f.i32();
    const count = f.u32();
    const ints = f.array(Int32Array, 3 * count);      // id, parent, cluster
    const floats = f.array(Float32Array, 7 * count);  // x, y, z, yaw, gain, cost, utility
    const clusters = [];
    for (let c = f.u32(); c > 0; --c) {
      const id = f.i32();
      const centroid = f.array(Float32Array, 3);
      clusters.push({ id, centroid, voxels: f.array(Float32Array, 3 * f.u32()) });
    }
    const tour = f.array(Int32Array, f.u32());
    steps.push({ time, chosen, count, ints, floats, clusters, tour });
  }
  f.end();
  return steps;
}

// viewer_frames.bin.gz, inflated: the depth of a recording's frames, one byte per pixel.
export function parseFrames(bytes, name = 'viewer_frames.bin.gz') {
  const f = new Fields(bytes, name);
  f.magic('SCXVFRM1');
  const count = f.u32(), width = f.u32(), height = f.u32(), maxRange = f.f32();
  const times = f.array(Float64Array, count);
  const depth = f.array(Uint8Array, count * width * height);
  f.end();
  return { count, width, height, maxRange, times, depth };
}

// viewer_completions.bin.gz, inflated: a recording's scene completions, their occupied voxels as bits.
export function parseCompletions(bytes, name = 'viewer_completions.bin.gz') {
  const f = new Fields(bytes, name);
  f.magic('SCXVCMP1');
  const completions = [];
  for (let k = f.u32(); k > 0; --k) {
    const time = f.f64(), voxelSize = f.f64();
    const origin = f.array(Int32Array, 3), dims = f.array(Int32Array, 3);
    const occupied = f.array(Uint8Array, Math.ceil((dims[0] * dims[1] * dims[2]) / 8));
    const classes = f.array(Uint8Array, f.u32());
    let bits = 0;
    for (const b of occupied) for (let v = b; v; v &= v - 1) ++bits;
    if (bits !== classes.length) throw new Error(`${name}: ${bits} occupied voxels but ${classes.length} classes at t = ${time}`);
    completions.push({ time, voxelSize, origin, dims, occupied, classes });
  }
  f.end();
  return completions;
}
