// Colours: the NYU / SSCNet class palette of core/semantic_class.cpp, and a colour map for values.

export const CLASS_NAMES = ['empty', 'ceiling', 'floor', 'wall', 'window', 'chair', 'bed', 'sofa', 'table', 'tvs',
  'furniture', 'objects'];

const CLASS_RGB = [[22, 191, 206], [214, 38, 40], [43, 160, 4], [158, 216, 229], [114, 158, 206], [204, 204, 91],
  [255, 186, 119], [147, 102, 188], [30, 119, 181], [188, 188, 33], [255, 127, 12], [196, 175, 214]];

// The colour of a class in [0, 1]^3; class 0 (no occupied prediction) shows as `objects`, as sc_voxels.ply does.
export function classColor(label) {
  const c = CLASS_RGB[label > 0 && label < CLASS_RGB.length ? label : 11];
  return [c[0] / 255, c[1] / 255, c[2] / 255];
}

// A blue-to-yellow colour map (viridis, 5 stops) of a value in [0, 1].
const VIRIDIS = [[0.267, 0.005, 0.329], [0.229, 0.322, 0.546], [0.128, 0.567, 0.551], [0.369, 0.789, 0.383],
  [0.993, 0.906, 0.144]];
export function colorMap(value) {
  const v = Math.min(1, Math.max(0, Number.isFinite(value) ? value : 0)) * (VIRIDIS.length - 1);
  const i = Math.min(VIRIDIS.length - 2, Math.floor(v));
  const a = v - i;
  return VIRIDIS[i].map((c, k) => c + a * (VIRIDIS[i + 1][k] - c));
}
