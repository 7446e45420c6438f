import { test } from 'node:test';
import assert from 'node:assert/strict';
import { parsePlanner } from '../src/formats.js';
import { plannerGeometry } from '../src/planner.js';
import { plannerBytes } from './file_bytes.js';

// A candidate row of plannerBytes at (x, 0, 0) with the given utility.
const node = (id, parent, x, utility, cluster = -1) => [id, parent, cluster, x, 0, 0, 0, 1, 1, utility];

test('plannerGeometry draws every node, an edge per parent and the chosen branch down to the best node', () => {
  // The root 7 (chosen); its children 1 (u 3) and 2 (u 5); 3 under 2 holds the best ratio (u 5); 4 under 3
  // (u 2); 8's parent 99 is not in the step: no edge.
  const [step] = parsePlanner(plannerBytes([{ time: 1, chosen: 7, tour: [], clusters: [], candidates: [
    node(7, -1, 0, 5), node(1, 7, 1, 3), node(2, 7, 2, 5), node(3, 2, 3, 5), node(4, 3, 4, 2), node(8, 99, 8, 1)] }]));
  const g = plannerGeometry(step);
  assert.equal(g.nodes.length / 3, 6);
  assert.deepEqual([...g.utilities], [5, 3, 5, 5, 2, 1]);
  assert.deepEqual([...g.edges], [0, 0, 0, 1, 0, 0, 0, 0, 0, 2, 0, 0, 2, 0, 0, 3, 0, 0, 3, 0, 0, 4, 0, 0]);
  assert.deepEqual([...g.branch], [0, 0, 0, 2, 0, 0, 3, 0, 0]);
  assert.equal(g.tour.length + g.frontier.length, 0);
});

test('plannerGeometry draws a frontier step: no edges, the chosen viewpoint alone, the tour and the clusters', () => {
  const [step] = parsePlanner(plannerBytes([{ time: 1, chosen: 9, tour: [9, 5, 42], candidates: [
    node(5, -1, 5, 0.5, 5), node(9, -1, 9, 0.2, 9)], clusters: [
    { id: 5, centroid: [5, 1, 0], voxels: [[5, 1, 0], [5, 2, 0]] }, { id: 9, centroid: [9, 1, 0], voxels: [[9, 1, 0]] }] }]));
  const g = plannerGeometry(step);
  assert.equal(g.edges.length, 0);
  assert.deepEqual([...g.branch], [9, 0, 0]);
  assert.deepEqual([...g.tour], [9, 0, 0, 5, 0, 0]);  // 42 is no candidate of the step
  assert.deepEqual([...g.frontier], [5, 1, 0, 5, 2, 0, 9, 1, 0]);
});

test('plannerGeometry with no choice draws no branch', () => {
  const [step] = parsePlanner(plannerBytes([{ time: 0, chosen: -1, tour: [], clusters: [], candidates: [node(0, -1, 0, 0)] }]));
  const g = plannerGeometry(step);
  assert.equal(g.nodes.length, 3);
  assert.equal(g.branch.length, 0);
});
