// The page of `scx view`: every run of /runs.json side by side in one canvas (one viewport each),
// one camera and one time slider for all, the metric curves underneath.
import * as THREE from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';
import { loadRun, RunView } from './run.js';
import { SC_FILTERS } from './timeline.js';
import { drawMetrics } from './plot.js';

THREE.Object3D.DEFAULT_UP.set(0, 0, 1);  // the world frame is z-up

const $ = (id) => document.getElementById(id);

// The GPU (or software renderer) behind the WebGL context, where the browser tells it.
function webglRenderer(gl) {
  const info = gl.getExtension('WEBGL_debug_renderer_info');
  return gl.getParameter(info ? info.UNMASKED_RENDERER_WEBGL : gl.RENDERER);
}

async function main() {
  const { runs: entries } = await (await fetch('runs.json')).json();
  const runs = (await Promise.all(entries.map(loadRun))).map((d) => new RunView(d));
  const canvas = $('scene');
  const renderer = new THREE.WebGLRenderer({ canvas, antialias: true, preserveDrawingBuffer: true });
  renderer.setPixelRatio(window.devicePixelRatio);
  renderer.setScissorTest(true);
  const camera = new THREE.PerspectiveCamera(50, 1, 0.05, 500);
  const bounds = runs[0].bounds();
  const center = bounds.getCenter(new THREE.Vector3()), size = bounds.getSize(new THREE.Vector3());
  camera.position.set(center.x, center.y - 0.7 * size.y, center.z + 0.9 * Math.max(size.x, size.y));
  // Everything above the cut is clipped, so that ceilings do not hide the rooms (default: 0.5 m below the top).
  const cut = new THREE.Plane(new THREE.Vector3(0, 0, -1), bounds.max.z);
  renderer.clippingPlanes = [cut];
  Object.assign($('z-cut'), { min: String(bounds.min.z), max: String(bounds.max.z), value: String(bounds.max.z - 0.5) });
  const controls = new OrbitControls(camera, canvas);
  controls.target.copy(center);
  controls.update();

  const endTime = Math.max(...runs.map((r) => r.endTime));
  const time = $('time');
  time.max = String(endTime);
  time.value = String(endTime);
  for (const [value, text] of Object.entries(SC_FILTERS)) $('sc-filter').add(new Option(text, value));
  $('labels').replaceChildren(...runs.map((r) => Object.assign(document.createElement('div'), { textContent: r.name })));
  // A recording's depth images, one per run that has frames, under the 3-D view.
  const frameCaptions = new Map();
  for (const r of runs.filter((r) => r.depthCanvas)) {
    const figure = document.createElement('figure');
    frameCaptions.set(r, document.createElement('figcaption'));
    figure.append(r.depthCanvas, frameCaptions.get(r));
    $('frames').append(figure);
  }

  const settings = () => ({
    filter: $('sc-filter').value,
    confidence: Number($('confidence').value),
    colorBy: $('color-by').value,
    world: $('show-world').checked,
    measured: $('show-measured').checked,
    sc: $('show-sc').checked,
    targets: $('show-targets').checked,
    planner: $('show-planner').checked,
    completion: $('show-completion').checked,
  });

  function render() {
    const w = canvas.clientWidth, h = canvas.clientHeight;
    if (canvas.width !== Math.floor(w * renderer.getPixelRatio()) || canvas.height !== Math.floor(h * renderer.getPixelRatio()))
      renderer.setSize(w, h, false);
    const vw = w / runs.length;
    camera.aspect = vw / h;
    camera.updateProjectionMatrix();
    runs.forEach((run, i) => {
      renderer.setViewport(i * vw, 0, vw, h);
      renderer.setScissor(i * vw, 0, vw, h);
      renderer.render(run.scene, camera);
    });
  }

  function update() {
    const t = Number(time.value);
    const s = settings();
    for (const run of runs) run.update(t, s);
    $('time-value').textContent = t.toFixed(1);
    for (const [r, caption] of frameCaptions) {
      const f = r.stats().frame;
      caption.textContent = f ? `${r.name}: depth of frame ${f.index} at ${f.time.toFixed(1)} s (near dark, far bright, no return black)` : `${r.name}: no frame yet`;
    }
    $('confidence-value').textContent = s.confidence.toFixed(2);
    cut.constant = Number($('z-cut').value);
    $('z-cut-value').textContent = cut.constant.toFixed(2);
    $('info').textContent = runs.map((r) => {
      const st = r.stats();
      const latest = st.latestTarget ? `latest target at ${st.latestTarget.time.toFixed(1)} s (${st.latestTarget.kind}), utility ${st.latestTarget.utility}` : 'no target yet';
      const p = st.plannerStep;
      const rec = st.completion ? `; completion at ${st.completion.time.toFixed(1)} s: ${st.completion.voxels} occupied voxels` : '';
      const plan = p ? `planner step at ${p.time.toFixed(1)} s: ${p.nodes} candidates, ${p.edges} tree edges, chosen branch of ${p.branch}, utility colour 0..${p.umax.toPrecision(3)}` : 'no planner step';
      return `${r.name}: ${st.scVoxels} SC voxels, ${st.measuredTriangles} measured triangles, ${st.trajectoryPointsShown}/${st.trajectoryPoints} trajectory points, ${st.targetsShown} targets (utility colour 0..${r.targetUtilityMax.toPrecision(3)}); ${latest}; ${plan}; speed colour 0..${r.maxSpeed.toFixed(2)} m/s${rec}`;
    }).join('\n');
    const plot = $('metrics');
    plot.width = plot.clientWidth;
    drawMetrics(plot, runs, t, endTime);
    render();
  }

  for (const id of ['time', 'sc-filter', 'confidence', 'z-cut', 'color-by', 'show-world', 'show-measured', 'show-sc', 'show-targets', 'show-planner', 'show-completion'])
    $(id).addEventListener('input', update);
  controls.addEventListener('change', render);
  window.addEventListener('resize', update);
  update();

  // For the browser test and the console: what the scene holds now.
  window.scxViewer = {
    ready: true,
    stats: () => ({
      runs: runs.map((r) => r.stats()),
      webgl: webglRenderer(renderer.getContext()),
      drawCalls: renderer.info.render.calls,
    }),
  };
}

main().catch((e) => {
  console.error(e);
  document.body.prepend(Object.assign(document.createElement('pre'), { textContent: `scx view: ${e.message}` }));
});
