// What the page shows of a recording (`scx view FILE.screc`): a frame's depth as an image and a
// completion's occupied voxels. Pure, so that node's test runner checks it.
import { colorMap } from './colors.js';

// The RGBA pixels of frame i (parseFrames): near is dark, far is bright (viridis), no return black.
export function depthImage(frames, i) {
  const n = frames.width * frames.height;
  const rgba = new Uint8ClampedArray(4 * n);
  const depth = frames.depth.subarray(i * n, (i + 1) * n);
  for (let p = 0; p < n; ++p) {
    const c = depth[p] === 0 ? [0, 0, 0] : colorMap(depth[p] / 255);
    rgba[4 * p] = 255 * c[0];
    rgba[4 * p + 1] = 255 * c[1];
    rgba[4 * p + 2] = 255 * c[2];
    rgba[4 * p + 3] = 255;
  }
  return rgba;
}

// The centres (3 per voxel) and classes of a completion's occupied voxels (parseCompletions).
export function completionVoxels(c) {
  const [dx, dy] = c.dims;
  const centers = new Float32Array(3 * c.classes.length);
  let k = 0;
  for (let byte = 0; byte < c.occupied.length; ++byte) {
    for (let bits = c.occupied[byte]; bits; bits &= bits - 1) {
      const v = 8 * byte + (31 - Math.clz32(bits & -bits));
      const index = [v % dx, Math.floor(v / dx) % dy, Math.floor(v / (dx * dy))];
      for (let a = 0; a < 3; ++a) centers[3 * k + a] = (c.origin[a] + index[a] + 0.5) * c.voxelSize;
      ++k;
    }
  }
  return { centers, classes: c.classes };
}
