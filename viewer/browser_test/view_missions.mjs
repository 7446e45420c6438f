// The browser test of `scx view` (ctest viewer_browser): runs a short mission to T and the same
// mission to T / 2, serves them, drives headless Chromium and checks that
//   - the page logs no console error and renders through WebGL;
//   - with the SC filter set to what sc_voxels.ply holds, the scene holds as many SC voxels as the
//     mission's sc_voxels.ply at T, and as the T / 2 mission's sc_voxels.ply at t = T / 2;
//   - it holds as many trajectory points as trajectory.csv and as many motion targets as motions.csv;
//   - at T and at T / 2 it draws the replanning step in force then as viewer_planner.bin.gz holds it:
//     as many tree nodes, and as many edges as candidates whose parent is in the step;
//   - its screenshot is not blank (luminance deviation above a threshold): saved in OUT_DIR, with
//     one of both runs side by side;
//   - on the T / 2 mission's recording (`scx view FILE.screc`) it shows, at T / 2, the last of the
//     recorded frames (one per trajectory.csv row) and as many voxels of the last completion as
//     its occupied bits in viewer_completions.bin.gz.
// usage: node view_missions.mjs SCX_BINARY OUT_DIR
import { execFile } from 'node:child_process';
import { mkdirSync, readFileSync, rmSync } from 'node:fs';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { promisify } from 'node:util';
import { gunzipSync } from 'node:zlib';
import assert from 'node:assert/strict';
import { parseCompletions, parsePlanner, plyVertexCount, parseCsv } from '../src/formats.js';
import { launchChromium, openViewer, pngLuminanceStd, setControl, startView } from './browser.mjs';

const [scx, out] = process.argv.slice(2);
if (!scx || !out) throw new Error('usage: node view_missions.mjs SCX_BINARY OUT_DIR');
const T = 6, MIDDLE = 3;
const MIN_LUMINANCE_STD = 8;  // a blank or single-colour page is 0
const started = Date.now();
const config = fileURLToPath(new URL('../../experiments/configs/sc_explorer.yaml', import.meta.url));

// A few seconds of SC-Explorer with the oracle predictor (the network is slower and adds nothing here).
async function explore(dir, budget, extra = []) {
  await promisify(execFile)(scx, ['explore', '--config', config, '--set', 'predictor.kind=oracle',
    '--set', `mission.budget_s=${budget}`, '--set', 'mission.eval_period=3', '--out', dir, ...extra]);
}

rmSync(out, { recursive: true, force: true });
mkdirSync(out, { recursive: true });
const full = join(out, 'mission'), middle = join(out, 'mission_middle'), recording = join(out, 'middle.screc');
await Promise.all([explore(full, T), explore(middle, MIDDLE, ['--record', recording])]);
const expected = {
  scFull: plyVertexCount(readFileSync(join(full, 'sc_voxels.ply'))),
  scMiddle: plyVertexCount(readFileSync(join(middle, 'sc_voxels.ply'))),
  trajectory: parseCsv(readFileSync(join(full, 'trajectory.csv'), 'utf8')).rows,
  targets: parseCsv(readFileSync(join(full, 'motions.csv'), 'utf8')).rows,
};
const plannerSteps = parsePlanner(gunzipSync(readFileSync(join(full, 'viewer_planner.bin.gz'))));
// The step in force at t as the file holds it, counted here rather than by the page's code.
function plannerAt(t) {
  const index = plannerSteps.filter((s) => s.time <= t + 1e-9).length - 1;
  const s = plannerSteps[index];
  const ids = new Set(Array.from({ length: s.count }, (_, i) => s.ints[3 * i]));
  let edges = 0;
  for (let i = 0; i < s.count; ++i) if (ids.has(s.ints[3 * i + 1])) ++edges;
  return { index, time: s.time, nodes: s.count, edges };
}
const plannerExpected = { end: plannerAt(T), middle: plannerAt(MIDDLE) };
console.log(`planner steps: ${plannerSteps.length}; in force at ${T} s: ${JSON.stringify(plannerExpected.end)}, at ${MIDDLE} s: ${JSON.stringify(plannerExpected.middle)}`);
assert.ok(plannerExpected.end.edges > 0 || plannerExpected.middle.edges > 0, 'no tree edges at the checked times: nothing to check');
const plannerDrawn = (stats) => { const { index, time, nodes, edges } = stats.plannerStep ?? {}; return { index, time, nodes, edges }; };
console.log(`missions done in ${((Date.now() - started) / 1000).toFixed(1)} s: ${JSON.stringify(expected)}`);
assert.ok(expected.scFull > 0 && expected.scMiddle > 0, 'the missions predicted no SC voxels: nothing to check');

const chromium = await launchChromium();
const servers = [];
try {
  const one = await startView(scx, [full]);
  servers.push(one);
  const { page, errors } = await openViewer(chromium.context, one.url);
  const stats = () => page.evaluate(() => window.scxViewer.stats());
  await setControl(page, '#sc-filter', 'sc_voxels');
  await setControl(page, '#confidence', 0);
  await setControl(page, '#z-cut', 1000);  // no cut: every voxel drawn (a range input clamps to its max)
  await setControl(page, '#time', T);
  const atEnd = await stats();
  console.log(`at t = ${T}: ${JSON.stringify(atEnd)}`);
  assert.match(atEnd.webgl, /\w/, 'no WebGL renderer');
  assert.ok(atEnd.drawCalls > 0, 'WebGL drew nothing');
  assert.equal(atEnd.runs[0].scVoxels, expected.scFull, `SC voxels at t = ${T} vs sc_voxels.ply`);
  assert.equal(atEnd.runs[0].trajectoryPoints, expected.trajectory, 'trajectory points vs trajectory.csv');
  assert.equal(atEnd.runs[0].trajectoryPointsShown, expected.trajectory, 'trajectory points shown at the end');
  assert.equal(atEnd.runs[0].targetsShown, expected.targets, 'motion targets vs motions.csv');
  assert.deepEqual(plannerDrawn(atEnd.runs[0]), plannerExpected.end, `planner step drawn at t = ${T}`);
  const screenshot = await page.screenshot({ path: join(out, 'viewer_one_run.png') });
  const std = await pngLuminanceStd(page, screenshot);
  console.log(`screenshot luminance std ${std.toFixed(1)}`);
  assert.ok(std > MIN_LUMINANCE_STD, `blank screenshot (luminance std ${std})`);

  await setControl(page, '#time', MIDDLE);
  const atMiddle = await stats();
  console.log(`at t = ${MIDDLE}: ${JSON.stringify(atMiddle.runs[0])}`);
  assert.equal(atMiddle.runs[0].scVoxels, expected.scMiddle, `SC voxels at t = ${MIDDLE} vs sc_voxels.ply of budget ${MIDDLE}`);
  assert.deepEqual(plannerDrawn(atMiddle.runs[0]), plannerExpected.middle, `planner step drawn at t = ${MIDDLE}`);
  assert.deepEqual(errors, [], 'console errors');

  const two = await startView(scx, [full, middle]);
  servers.push(two);
  const side = await openViewer(chromium.context, two.url);
  const both = await side.page.evaluate(() => window.scxViewer.stats());
  assert.equal(both.runs.length, 2);
  assert.equal(both.runs[1].scVoxels, expected.scMiddle, 'the second run at its end');
  await side.page.screenshot({ path: join(out, 'viewer_two_runs.png') });
  assert.deepEqual(side.errors, [], 'console errors (two runs)');

  // The recording: `scx view` replays it into middle.screc.view/ and shows its frames and completions.
  const replay = await startView(scx, [recording]);
  servers.push(replay);
  const rec = await openViewer(chromium.context, replay.url);
  await setControl(rec.page, '#time', MIDDLE);
  const atRec = (await rec.page.evaluate(() => window.scxViewer.stats())).runs[0];
  console.log(`recording at t = ${MIDDLE}: ${JSON.stringify(atRec)}`);
  const frames = parseCsv(readFileSync(join(middle, 'trajectory.csv'), 'utf8')).rows;
  assert.equal(atRec.frame?.index, frames - 1, 'the frame shown at the end of the recording');
  const completions = parseCompletions(gunzipSync(readFileSync(`${recording}.view/viewer_completions.bin.gz`)));
  const last = completions.filter((c) => c.time <= MIDDLE + 1e-9).at(-1);
  let occupied = 0;
  for (const byte of last.occupied) for (let b = 0; b < 8; ++b) occupied += (byte >> b) & 1;
  assert.ok(occupied > 0, 'the last completion holds no occupied voxel: nothing to check');
  assert.deepEqual(atRec.completion, { index: completions.indexOf(last), time: last.time, voxels: occupied },
    'the completion shown at the end of the recording');
  assert.equal(atRec.scVoxels, plyVertexCount(readFileSync(`${recording}.view/sc_voxels.ply`)), 'SC voxels of the replay');
  await rec.page.screenshot({ path: join(out, 'viewer_recording.png') });
  assert.deepEqual(rec.errors, [], 'console errors (recording)');
} finally {
  for (const s of servers) s.stop();
  await chromium.close();
}
console.log(`viewer_browser passed in ${((Date.now() - started) / 1000).toFixed(1)} s; screenshots in ${out}`);
