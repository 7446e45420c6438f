// What the page draws of one step of viewer_planner.bin.gz (parsePlanner), as flat position arrays.
// Pure, so that node's test runner checks it.

const X = 0, UTILITY = 6, FLOATS = 7, ID = 0, PARENT = 1, INTS = 3;

// One step's geometry:
//   nodes      every candidate's position (3 per node) and its utility
//   edges      a segment from each candidate to its parent (6 per edge)
//   branch     the chosen branch: from the chosen candidate down the child whose utility is the
//              chosen one's (eq:global_utility: u(N) is the best ratio in N's subtree, so this path ends
//              at the node that decided the choice); the chosen candidate alone where it has no children
//   tour       the tour's candidates in visiting order
//   frontier   every frontier cluster's voxel centres
export function plannerGeometry(step) {
  const n = step.count;
  const index = new Map();
  for (let i = 0; i < n; ++i) index.set(step.ints[INTS * i + ID], i);
  const position = (i) => step.floats.subarray(FLOATS * i + X, FLOATS * i + X + 3);
  const utility = (i) => step.floats[FLOATS * i + UTILITY];
  const nodes = new Float32Array(3 * n), utilities = new Float32Array(n);
  const edges = [], children = Array.from({ length: n }, () => []);
  for (let i = 0; i < n; ++i) {
    nodes.set(position(i), 3 * i);
    utilities[i] = utility(i);
    const parent = index.get(step.ints[INTS * i + PARENT]);
    if (parent === undefined) continue;
    edges.push(...position(parent), ...position(i));
    children[parent].push(i);
  }
  const branch = [];
  let at = index.get(step.chosen);
  for (let hops = 0; at !== undefined && hops < n; ++hops) {  // hops: a corrupt file with a cycle ends too
    branch.push(...position(at));
    const best = children[at].reduce((b, c) => (b === undefined || utility(c) > utility(b) ? c : b), undefined);
    at = best !== undefined && utility(at) > 0 && utility(best) >= utility(at) * (1 - 1e-6) ? best : undefined;
  }
  const tour = [...step.tour].map((id) => index.get(id)).filter((i) => i !== undefined).flatMap((i) => [...position(i)]);
  const frontier = step.clusters.flatMap((c) => [...c.voxels]);
  return { nodes, utilities, edges: new Float32Array(edges), branch: new Float32Array(branch),
    tour: new Float32Array(tour), frontier: new Float32Array(frontier) };
}
