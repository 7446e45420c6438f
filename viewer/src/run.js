// One run's files (fetched from `scx view`) and its three.js scene at a time t.
import * as THREE from 'three';
import { gunzip, parseCompletions, parseCsv, parseFrames, parseMesh, parsePlanner, parseScTimeline } from './formats.js';
import { ScTimeline, OCCUPIED_BIT, confidenceLevel } from './timeline.js';
import { Trajectory } from './trajectory.js';
import { plannerGeometry } from './planner.js';
import { completionVoxels, depthImage } from './recording.js';
import { countAtOrBefore } from './times.js';
import { classColor, colorMap } from './colors.js';

async function fetchBytes(url) {
  const r = await fetch(url);
  if (!r.ok) throw new Error(`${url}: HTTP ${r.status}`);
  return new Uint8Array(await r.arrayBuffer());
}
async function fetchText(url) {
  const r = await fetch(url);
  if (!r.ok) throw new Error(`${url}: HTTP ${r.status}`);
  return r.text();
}

export async function loadRun(entry) {
  const base = entry.url;
  // Files that not every run writes (no measured mesh without a TSDF; no planner file without
  // mission.record_planner or in a replay; frames and completions only in a recording's folder):
  // asked for only when the run's listing has them.
  const optional = (name, parse) => (entry.files.includes(name) ? fetchBytes(base + name).then(gunzip).then(parse) : null);
  // The motion records; runs written before their rename hold nbv.csv.
  const motionsFile = entry.files.includes('motions.csv') || !entry.files.includes('nbv.csv') ? 'motions.csv' : 'nbv.csv';
  const [summary, trajectory, motionRows, metrics, sc, world, mesh, planner, frames, completions] = await Promise.all([
    fetchText(base + 'summary.json').then(JSON.parse),
    fetchText(base + 'trajectory.csv').then(parseCsv),
    fetchText(base + motionsFile).then(parseCsv),
    fetchText(base + 'metrics.csv').then(parseCsv),
    fetchBytes(base + 'viewer_sc.bin.gz').then(gunzip).then((b) => parseScTimeline(b)),
    fetchBytes(base + 'viewer_world.bin.gz').then(gunzip).then((b) => parseMesh(b, 'viewer_world.bin.gz')),
    optional('viewer_mesh.bin.gz', (b) => parseMesh(b, 'viewer_mesh.bin.gz')),
    optional('viewer_planner.bin.gz', (b) => parsePlanner(b)),
    optional('viewer_frames.bin.gz', (b) => parseFrames(b)),
    optional('viewer_completions.bin.gz', (b) => parseCompletions(b)),
  ]);
  return { name: entry.name, summary, trajectory, motions: motionRows, metrics, sc, world, mesh, planner, frames, completions };
}

// A triangle mesh whose triangles are ordered by their attribute, so that a draw range shows those up to a value.
function meshGeometry(mesh, colorOf, sortByAttribute) {
  const n = mesh.attribute.length;
  const order = Array.from({ length: n }, (_, i) => i);
  if (sortByAttribute) order.sort((a, b) => mesh.attribute[a] - mesh.attribute[b]);
  const positions = new Float32Array(9 * n), colors = new Float32Array(9 * n), sorted = new Float32Array(n);
  order.forEach((t, k) => {
    sorted[k] = mesh.attribute[t];
    const c = colorOf(mesh.attribute[t]);
    for (let j = 0; j < 3; ++j) {
      const v = mesh.triangles[3 * t + j];
      positions.set(mesh.vertices.subarray(3 * v, 3 * v + 3), 9 * k + 3 * j);
      colors.set(c, 9 * k + 3 * j);
    }
  });
  const g = new THREE.BufferGeometry();
  g.setAttribute('position', new THREE.BufferAttribute(positions, 3));
  g.setAttribute('color', new THREE.BufferAttribute(colors, 3));
  g.computeVertexNormals();
  return { geometry: g, sorted };
}

// The camera's frustum as line segments, in the camera's optical frame (x right, y down, z forward).
function frustumGeometry(hfovDeg, aspect, range) {
  const hx = range * Math.tan((hfovDeg * Math.PI) / 360), hy = hx / aspect;
  const c = [[-hx, -hy, range], [hx, -hy, range], [hx, hy, range], [-hx, hy, range]];
  const p = [];
  for (let i = 0; i < 4; ++i) p.push(0, 0, 0, ...c[i], ...c[i], ...c[(i + 1) % 4]);
  const g = new THREE.BufferGeometry();
  g.setAttribute('position', new THREE.Float32BufferAttribute(p, 3));
  return g;
}

export class RunView {
  constructor(data) {
    this.data = data;
    this.name = data.name;
    this.metrics = data.metrics;
    this.sc = new ScTimeline(data.sc);
    this.trajectory = new Trajectory(data.trajectory.columns);
    this.scene = new THREE.Scene();
    this.scene.background = new THREE.Color(0xf4f4f4);
    this.scene.add(new THREE.AmbientLight(0xffffff, 1.6));
    const sun = new THREE.DirectionalLight(0xffffff, 1.8);
    sun.position.set(0.4, -0.6, 1);
    this.scene.add(sun);
    this.shown = { sample: null, filter: null, level: null, colorBy: null };
    this.buildWorld();
    this.buildMeasured();
    this.buildSc();
    this.buildTrajectory();
    this.buildTargets();
    this.buildPose();
    this.buildPlanner();
    this.buildRecording();
  }

  get endTime() {
    const budget = this.data.summary.budget_s ?? 0;
    return Math.max(budget, this.sc.endTime);
  }

  bounds() {
    const box = new THREE.Box3();
    box.setFromBufferAttribute(this.world.geometry.getAttribute('position'));
    return box;
  }

  buildWorld() {
    const { geometry } = meshGeometry(this.data.world, (label) => classColor(label), false);
    this.world = new THREE.Mesh(geometry, new THREE.MeshLambertMaterial({
      vertexColors: true, transparent: true, opacity: 0.18, side: THREE.DoubleSide, depthWrite: false }));
    this.scene.add(this.world);
  }

  buildMeasured() {
    this.measured = null;
    if (!this.data.mesh) return;
    const { geometry, sorted } = meshGeometry(this.data.mesh, () => [0.72, 0.72, 0.72], true);
    this.measuredTimes = sorted;
    this.measured = new THREE.Mesh(geometry, new THREE.MeshLambertMaterial({ vertexColors: true, side: THREE.DoubleSide }));
    this.scene.add(this.measured);
  }

  buildSc() {
    const size = this.sc.voxelSize * 0.92;
    this.scVoxels = new THREE.InstancedMesh(new THREE.BoxGeometry(size, size, size), new THREE.MeshLambertMaterial(),
      Math.max(1, this.sc.voxelCount));
    this.scVoxels.count = 0;
    this.scVoxels.frustumCulled = false;
    this.scene.add(this.scVoxels);
  }

  buildTrajectory() {
    const tr = this.trajectory;
    const positions = new Float32Array(3 * tr.length), colors = new Float32Array(3 * tr.length);
    const vmax = Math.max(1e-6, ...tr.speed);
    for (let i = 0; i < tr.length; ++i) {
      positions.set([tr.x[i], tr.y[i], tr.z[i]], 3 * i);
      colors.set(colorMap(tr.speed[i] / vmax), 3 * i);
    }
    this.maxSpeed = vmax;
    const g = new THREE.BufferGeometry();
    g.setAttribute('position', new THREE.BufferAttribute(positions, 3));
    g.setAttribute('color', new THREE.BufferAttribute(colors, 3));
    this.trajectoryLine = new THREE.Line(g, new THREE.LineBasicMaterial({ vertexColors: true }));
    this.scene.add(this.trajectoryLine);
  }

  buildTargets() {
    const c = this.data.motions.columns;
    this.targetTimes = c.time_s ?? [];
    const n = this.targetTimes.length;
    const utilities = c.utility ?? [];
    const umax = Math.max(1e-12, ...utilities.filter(Number.isFinite));
    this.targetUtilityMax = umax;
    this.targets = new THREE.InstancedMesh(new THREE.ConeGeometry(0.12, 0.35, 12), new THREE.MeshLambertMaterial(),
      Math.max(1, n));
    const m = new THREE.Matrix4(), q = new THREE.Quaternion();
    for (let i = 0; i < n; ++i) {
      // The cone points along the view's heading (three's cone points along +y).
      q.setFromAxisAngle(new THREE.Vector3(0, 0, 1), (c.yaw_rad ?? c.yaw)[i] - Math.PI / 2);
      m.compose(new THREE.Vector3(c.x[i], c.y[i], c.z[i]), q, new THREE.Vector3(1, 1, 1));
      this.targets.setMatrixAt(i, m);
      this.targets.setColorAt(i, new THREE.Color(...colorMap(utilities[i] / umax)));
    }
    this.targets.count = 0;
    this.targets.frustumCulled = false;
    this.scene.add(this.targets);
  }

  buildPose() {
    const cam = this.data.summary.config?.camera ?? {};
    const aspect = (cam.width ?? 160) / (cam.height ?? 120);
    this.pose = new THREE.Group();
    this.pose.add(new THREE.Mesh(new THREE.SphereGeometry(0.15, 16, 12), new THREE.MeshLambertMaterial({ color: 0xd62728 })));
    const frustum = new THREE.LineSegments(frustumGeometry(cam.hfov_deg ?? 90, aspect, Math.min(cam.max_range ?? 5, 1.5)),
      new THREE.LineBasicMaterial({ color: 0xd62728 }));
    // Optical frame -> body frame (x forward, y left, z up).
    frustum.quaternion.setFromRotationMatrix(new THREE.Matrix4().set(0, 0, 1, 0, -1, 0, 0, 0, 0, -1, 0, 0, 0, 0, 0, 1));
    this.pose.add(frustum);
    this.scene.add(this.pose);
  }

  // The planner's tree (edges from each candidate to its parent, the chosen branch in black) or
  // frontier clusters (orange voxels) and tour (purple), its candidates coloured by utility, at one
  // replanning step; rebuilt when the step changes.
  buildPlanner() {
    this.planner = new THREE.Group();
    this.plannerStep = null;
    this.plannerTimes = (this.data.planner ?? []).map((s) => s.time);
    this.plannerDrawn = { nodes: 0, edges: 0, branch: 0 };
    this.scene.add(this.planner);
  }

  showPlannerStep(index) {
    if (index === this.plannerStep) return;
    this.plannerStep = index;
    for (const child of [...this.planner.children]) {
      child.geometry.dispose();
      this.planner.remove(child);
    }
    this.plannerDrawn = { nodes: 0, edges: 0, branch: 0 };
    if (index === null) return;
    const g = plannerGeometry(this.data.planner[index]);
    const geometry = (values, colorValues) => {
      const b = new THREE.BufferGeometry();
      b.setAttribute('position', new THREE.BufferAttribute(values, 3));
      if (colorValues) b.setAttribute('color', new THREE.BufferAttribute(colorValues, 3));
      return b;
    };
    const add = (name, object) => this.planner.add(Object.assign(object, { name }));
    const umax = Math.max(1e-12, ...g.utilities);
    const colors = new Float32Array(g.nodes.length);
    g.utilities.forEach((u, i) => colors.set(colorMap(u / umax), 3 * i));
    if (g.edges.length) add('edges', new THREE.LineSegments(geometry(g.edges), new THREE.LineBasicMaterial({ color: 0x555555 })));
    if (g.nodes.length) add('nodes', new THREE.Points(geometry(g.nodes, colors), new THREE.PointsMaterial({ size: 0.12, vertexColors: true })));
    if (g.branch.length > 3) add('branch', new THREE.Line(geometry(g.branch), new THREE.LineBasicMaterial({ color: 0x000000 })));
    if (g.tour.length > 3) add('tour', new THREE.Line(geometry(g.tour), new THREE.LineBasicMaterial({ color: 0x9467bd })));
    if (g.frontier.length) add('frontier', new THREE.Points(geometry(g.frontier), new THREE.PointsMaterial({ size: 0.06, color: 0xff7f0e })));
    if (g.branch.length) {
      const marker = new THREE.Mesh(new THREE.SphereGeometry(0.12, 12, 8), new THREE.MeshLambertMaterial({ color: 0x000000 }));
      marker.position.set(g.branch[0], g.branch[1], g.branch[2]);
      add('chosen', marker);
    }
    // Counted from what the scene holds, so that the browser test checks the drawing, not the file.
    const drawn = (name) => this.planner.getObjectByName(name)?.geometry.getAttribute('position').count ?? 0;
    this.plannerDrawn = { nodes: drawn('nodes'), edges: drawn('edges') / 2, branch: g.branch.length / 3,
      umax: g.utilities.length ? umax : 0 };
  }

  // A recording's frames (their depth on a 2-D canvas, `depthCanvas`, which the page places) and its
  // completions (the occupied voxels of the latest one, coloured by class).
  buildRecording() {
    const completions = this.data.completions ?? [];
    this.completionTimes = completions.map((c) => c.time);
    this.frameShown = null;
    this.completionShown = null;
    const size = (completions[0]?.voxelSize ?? this.sc.voxelSize) * 0.9;
    this.completion = new THREE.InstancedMesh(new THREE.BoxGeometry(size, size, size),
      new THREE.MeshLambertMaterial({ transparent: true, opacity: 0.55 }), Math.max(1, ...completions.map((c) => c.classes.length)));
    this.completion.count = 0;
    this.completion.frustumCulled = false;
    this.scene.add(this.completion);
    const frames = this.data.frames;
    this.depthCanvas = frames ? Object.assign(document.createElement('canvas'), { width: frames.width, height: frames.height }) : null;
  }

  showFrame(index) {
    if (index === this.frameShown || !this.depthCanvas) return;
    this.frameShown = index;
    const ctx = this.depthCanvas.getContext('2d');
    const { width, height } = this.data.frames;
    if (index === null) ctx.clearRect(0, 0, width, height);
    else ctx.putImageData(new ImageData(depthImage(this.data.frames, index), width, height), 0, 0);
  }

  showCompletion(index) {
    if (index === this.completionShown) return;
    this.completionShown = index;
    const { centers, classes } = index === null ? { centers: [], classes: [] } : completionVoxels(this.data.completions[index]);
    const m = new THREE.Matrix4(), color = new THREE.Color();
    for (let k = 0; k < classes.length; ++k) {
      m.makeTranslation(centers[3 * k], centers[3 * k + 1], centers[3 * k + 2]);
      this.completion.setMatrixAt(k, m);
      this.completion.setColorAt(k, color.setRGB(...classColor(classes[k])));
    }
    this.completion.count = classes.length;
    this.completion.instanceMatrix.needsUpdate = true;
    if (this.completion.instanceColor) this.completion.instanceColor.needsUpdate = true;
  }

  // Shows the run at time t with the given settings.
  update(t, settings) {
    const s = this.sc.sampleAt(t);
    this.world.visible = settings.world;
    if (this.measured) {
      this.measured.visible = settings.measured;
      this.measured.geometry.setDrawRange(0, 3 * countAtOrBefore(this.measuredTimes, t));
    }
    this.trajectoryLine.geometry.setDrawRange(0, this.trajectory.countUpTo(t));
    const targetCount = countAtOrBefore(this.targetTimes, t);
    this.targets.count = targetCount;
    this.targets.visible = settings.targets;
    this.latestTarget = targetCount > 0 ? targetCount - 1 : null;
    const pose = this.trajectory.poseAt(t);
    if (pose) {
      this.pose.position.set(pose.x, pose.y, pose.z);
      this.pose.rotation.set(0, 0, pose.yaw);
    }
    const level = Math.round(settings.confidence * this.sc.levels);
    const key = { sample: s, filter: settings.filter, level, colorBy: settings.colorBy };
    if (Object.keys(key).some((k) => key[k] !== this.shown[k])) {
      this.fillSc(s, settings.filter, level, settings.colorBy);
      this.shown = key;
    }
    this.scVoxels.visible = settings.sc;
    const step = countAtOrBefore(this.plannerTimes, t) - 1;  // the plan the robot was flying at t
    this.showPlannerStep(step < 0 ? null : step);
    this.planner.visible = settings.planner;
    const frame = this.data.frames ? countAtOrBefore(this.data.frames.times, t) - 1 : -1;
    this.showFrame(frame < 0 ? null : frame);
    const completion = countAtOrBefore(this.completionTimes, t) - 1;
    this.showCompletion(completion < 0 ? null : completion);
    this.completion.visible = settings.completion;
    this.sample = s;
  }

  fillSc(s, filter, level, colorBy) {
    const { ids, measured } = s < 0 ? { ids: [], measured: [] } : this.sc.visible(s, filter, level);
    const m = new THREE.Matrix4(), p = [0, 0, 0], color = new THREE.Color();
    ids.forEach((v, k) => {
      this.sc.center(v, p);
      m.makeTranslation(p[0], p[1], p[2]);
      this.scVoxels.setMatrixAt(k, m);
      const st = this.sc.state[v];
      const rgb = colorBy === 'confidence' ? colorMap(confidenceLevel(st) / this.sc.levels)
        : (st & OCCUPIED_BIT) ? classColor(this.sc.label[v]) : [0.85, 0.85, 0.95];
      const dim = measured[k] ? 0.35 : 1;
      color.setRGB(rgb[0] * dim, rgb[1] * dim, rgb[2] * dim);
      this.scVoxels.setColorAt(k, color);
    });
    this.scVoxels.count = ids.length;
    this.scVoxels.instanceMatrix.needsUpdate = true;
    if (this.scVoxels.instanceColor) this.scVoxels.instanceColor.needsUpdate = true;
  }

  // What the scene holds, for the info line and the browser test.
  stats() {
    const latest = this.latestTarget;
    const c = this.data.motions.columns;
    return {
      name: this.name,
      sample: this.sample,
      sampleTime: this.sample >= 0 ? this.sc.sampleTimes[this.sample] : null,
      scVoxels: this.scVoxels.visible ? this.scVoxels.count : 0,
      trajectoryPoints: this.trajectoryLine.geometry.getAttribute('position').count,
      trajectoryPointsShown: this.trajectoryLine.geometry.drawRange.count,
      targetsShown: this.targets.count,
      latestTarget: latest === null ? null : { time: c.time_s[latest], kind: c.kind[latest], utility: c.utility[latest] },
      measuredTriangles: this.measured ? this.measured.geometry.drawRange.count / 3 : 0,
      plannerStep: this.plannerStep === null ? null : {
        index: this.plannerStep, time: this.data.planner[this.plannerStep].time,
        candidates: this.data.planner[this.plannerStep].count, ...this.plannerDrawn },
      frame: this.frameShown === null ? null : { index: this.frameShown, time: this.data.frames.times[this.frameShown] },
      completion: this.completionShown === null ? null : {
        index: this.completionShown, time: this.completionTimes[this.completionShown], voxels: this.completion.count },
    };
  }
}
