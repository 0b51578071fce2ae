// The apfstar digital twin: the robot's collision capsules and joint frames, the obstacles,
// start and goal, the end-effector traces of one or more paths, and playback controls.
// Everything the page shows comes from the JSON in <script id="apfstar-data"> (written by
// src/viewer/view_page.cpp; docs/viewer.md describes the page, the data is documented there too).
import * as THREE from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';
import { dhFrames, capsulesAt, capsuleClearances } from './kinematics.js';

const DANGER = new THREE.Color('#d62728');
const OBSTACLE = '#f0a500';
const START = '#2ca02c';
const GOAL = '#e377c2';
const BASE = '#8a8f98';
const PLAY_SECONDS = 8; // a whole path at speed 1
const MAX_TRACE_POINTS = 200000;

const $ = (id) => document.getElementById(id);

function el(tag, attrs = {}, text) {
  const e = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs)) e.setAttribute(k, v);
  if (text !== undefined) e.textContent = text;
  return e;
}

function decodeFloat32(base64) {
  const bin = atob(base64);
  const bytes = new Uint8Array(bin.length);
  for (let i = 0; i < bin.length; ++i) bytes[i] = bin.charCodeAt(i);
  return new Float32Array(bytes.buffer, 0, Math.floor(bytes.length / 4));
}

function fmt(v, digits) {
  return Number.isFinite(v) ? v.toFixed(digits) : '–';
}

/** One path: its waypoints, their joint-space arc length and the interpolated configuration. */
class PathTrack {
  constructor(spec) {
    this.spec = spec;
    this.q = spec.path;
    const n = this.q.length;
    this.s = new Float64Array(n);
    for (let k = 1; k < n; ++k) {
      let d2 = 0;
      for (let j = 0; j < 6; ++j) d2 += (this.q[k][j] - this.q[k - 1][j]) ** 2;
      this.s[k] = this.s[k - 1] + Math.sqrt(d2);
    }
    this.total = n > 0 ? this.s[n - 1] : 0;
  }
  get count() {
    return this.q.length;
  }
  /** Configuration at fraction u of the path's joint-space length, and the waypoint reached. */
  at(u) {
    const n = this.q.length;
    if (n === 1 || this.total <= 0) return { q: this.q[0].slice(), index: 0 };
    const target = Math.min(Math.max(u, 0), 1) * this.total;
    let lo = 0;
    let hi = n - 1;
    while (hi - lo > 1) {
      const mid = (lo + hi) >> 1;
      if (this.s[mid] <= target) lo = mid;
      else hi = mid;
    }
    const span = this.s[hi] - this.s[lo];
    const t = span > 0 ? (target - this.s[lo]) / span : 0;
    const q = new Array(6);
    for (let j = 0; j < 6; ++j) q[j] = this.q[lo][j] + t * (this.q[hi][j] - this.q[lo][j]);
    return { q, index: t >= 1 ? hi : lo };
  }
  fractionOf(index) {
    return this.total > 0 ? this.s[Math.min(Math.max(index, 0), this.count - 1)] / this.total : 0;
  }
}

/** A robot drawn as its moving capsules, its joint frames and a line through the frame origins. */
class RobotFigure {
  constructor(robot, color, { ghost = false } = {}) {
    this.robot = robot;
    this.color = new THREE.Color(color);
    this.group = new THREE.Group();
    this.links = [];
    this.ghost = ghost;
    robot.capsules.forEach((c, i) => {
      if (!c.moving) return;
      const len = Math.hypot(c.to[0] - c.from[0], c.to[1] - c.from[1], c.to[2] - c.from[2]);
      const geometry = new THREE.CapsuleGeometry(c.radius, len, 6, 20);
      const material = ghost
        ? new THREE.MeshBasicMaterial({ color, transparent: true, opacity: 0.16, depthWrite: false })
        : new THREE.MeshPhongMaterial({ color, shininess: 40 });
      const mesh = new THREE.Mesh(geometry, material);
      mesh.userData = { capsule: i, name: c.name };
      this.group.add(mesh);
      this.links.push(mesh);
    });
    this.frames = [];
    if (!ghost) {
      for (let i = 1; i <= robot.joints.length; ++i) {
        const axes = new THREE.AxesHelper(0.11);
        axes.matrixAutoUpdate = false;
        this.group.add(axes);
        this.frames.push(axes);
      }
      const g = new THREE.BufferGeometry();
      g.setAttribute('position', new THREE.BufferAttribute(new Float32Array(3 * (robot.joints.length + 1)), 3));
      this.skeleton = new THREE.Line(g, new THREE.LineBasicMaterial({ color: '#333333' }));
      this.skeleton.frustumCulled = false;
      this.group.add(this.skeleton);
    }
    this.linkColors = this.links.map(() => '#' + this.color.getHexString());
  }
  /** Places every capsule and frame at configuration q; colors links by clearance (m). */
  pose(q, obstacles, influence) {
    const frames = dhFrames(this.robot, q);
    const caps = capsulesAt(this.robot, frames);
    const clear = this.ghost ? null : capsuleClearances(this.robot, caps, obstacles);
    const up = new THREE.Vector3(0, 1, 0);
    for (const mesh of this.links) {
      const c = caps[mesh.userData.capsule];
      const a = new THREE.Vector3(...c.a);
      const b = new THREE.Vector3(...c.b);
      const dir = b.clone().sub(a);
      mesh.position.copy(a).add(b).multiplyScalar(0.5);
      if (dir.lengthSq() > 0) mesh.quaternion.setFromUnitVectors(up, dir.normalize());
    }
    let minClear = Infinity;
    if (clear) {
      this.links.forEach((mesh, k) => {
        const d = clear[mesh.userData.capsule];
        if (d < minClear) minClear = d;
        const t = influence > 0 ? Math.min(Math.max(d / influence, 0), 1) : 1;
        const color = d <= 0 ? DANGER.clone() : DANGER.clone().lerp(this.color, t);
        mesh.material.color.copy(color);
        mesh.material.emissive.set(d <= 0 ? '#550000' : '#000000');
        this.linkColors[k] = '#' + color.getHexString();
      });
      const m = new THREE.Matrix4();
      frames.slice(1).forEach((f, i) => {
        m.set(f.x[0], f.y[0], f.z[0], f.o[0], f.x[1], f.y[1], f.z[1], f.o[1], f.x[2], f.y[2], f.z[2], f.o[2], 0, 0, 0, 1);
        this.frames[i].matrix.copy(m);
      });
      const pos = this.skeleton.geometry.attributes.position;
      frames.forEach((f, i) => pos.setXYZ(i, f.o[0], f.o[1], f.o[2]));
      pos.needsUpdate = true;
    }
    return { frames, clearances: clear, minClearance: minClear };
  }
  setFramesVisible(v) {
    for (const f of this.frames) f.visible = v;
  }
}

function textSprite(text, color) {
  const canvas = document.createElement('canvas');
  canvas.width = 64;
  canvas.height = 64;
  const ctx = canvas.getContext('2d');
  ctx.fillStyle = color;
  ctx.font = 'bold 44px sans-serif';
  ctx.textAlign = 'center';
  ctx.textBaseline = 'middle';
  ctx.fillText(text, 32, 34);
  const sprite = new THREE.Sprite(new THREE.SpriteMaterial({ map: new THREE.CanvasTexture(canvas), depthTest: false }));
  sprite.scale.set(0.05, 0.05, 0.05);
  return sprite;
}

/** Viridis-like colormap, t in [0, 1]. */
function heightColor(t, out) {
  const stops = [
    [0.267, 0.005, 0.329],
    [0.229, 0.322, 0.546],
    [0.128, 0.567, 0.551],
    [0.369, 0.789, 0.383],
    [0.993, 0.906, 0.144],
  ];
  const x = Math.min(Math.max(t, 0), 1) * (stops.length - 1);
  const i = Math.min(Math.floor(x), stops.length - 2);
  const f = x - i;
  for (let k = 0; k < 3; ++k) out[k] = stops[i][k] + f * (stops[i + 1][k] - stops[i][k]);
  return out;
}

/** Flange positions along a path, each straight joint segment cut into steps of at most 1 degree. */
function tracePositions(robot, q) {
  const maxStep = Math.PI / 180;
  let steps = [];
  let total = 1;
  for (let k = 1; k < q.length; ++k) {
    let m = 0;
    for (let j = 0; j < 6; ++j) m = Math.max(m, Math.abs(q[k][j] - q[k - 1][j]));
    const n = Math.max(1, Math.ceil(m / maxStep));
    steps.push(n);
    total += n;
  }
  if (total > MAX_TRACE_POINTS) {
    steps = steps.map(() => 1);
    total = q.length;
  }
  const out = new Float32Array(3 * total);
  let w = 0;
  const put = (qq) => {
    const f = dhFrames(robot, qq)[robot.joints.length];
    out[w++] = f.o[0];
    out[w++] = f.o[1];
    out[w++] = f.o[2];
  };
  put(q[0]);
  const qq = new Array(6);
  for (let k = 1; k < q.length; ++k) {
    const n = steps[k - 1];
    for (let s = 1; s <= n; ++s) {
      for (let j = 0; j < 6; ++j) qq[j] = q[k - 1][j] + (s / n) * (q[k][j] - q[k - 1][j]);
      put(qq);
    }
  }
  return out;
}

/** The WebGL renderer's name ('' when unknown), from a throwaway context. */
function probeRenderer() {
  try {
    const gl = document.createElement('canvas').getContext('webgl2') || document.createElement('canvas').getContext('webgl');
    if (!gl) return '';
    const info = gl.getExtension('WEBGL_debug_renderer_info');
    const name = info ? String(gl.getParameter(info.UNMASKED_RENDERER_WEBGL)) : String(gl.getParameter(gl.RENDERER));
    const lose = gl.getExtension('WEBGL_lose_context');
    if (lose) lose.loseContext();
    return name;
  } catch {
    return '';
  }
}

function showMessage(text) {
  const m = $('message');
  m.textContent = text;
  m.hidden = false;
}

function main() {
  const data = JSON.parse($('apfstar-data').textContent);
  const robot = data.robot;
  const obstacles = data.obstacles || [];
  const influence = data.influence_m || 0.15;
  document.title = data.title || 'apfstar';
  $('title').textContent = data.title || 'apfstar';
  $('subtitle').textContent = [data.description !== data.title ? data.description : '', data.scenario].filter(Boolean).join(' — ');
  if (data.warning) {
    $('warning').textContent = `Start or goal not resolved: ${data.warning}`;
    $('warning').hidden = false;
  }

  // On a software rasterizer (no GPU: SwiftShader, llvmpipe) multisampling costs most of the
  // frame, so it is left off there; the resolution also adapts while moving (see frame()).
  const rendererName = probeRenderer();
  const software = /swiftshader|llvmpipe|softpipe|software/i.test(rendererName);
  let renderer;
  try {
    renderer = new THREE.WebGLRenderer({ antialias: !software });
  } catch (e) {
    showMessage('This page needs WebGL, which this browser does not provide (' + e.message + ').');
    window.apfstarScene = Object.freeze({ ready: true, webgl: false, error: String(e.message) });
    return;
  }
  const fullRatio = Math.min(window.devicePixelRatio || 1, 2);
  renderer.setPixelRatio(fullRatio);
  const view = $('view');
  view.appendChild(renderer.domElement);

  const scene = new THREE.Scene();
  scene.background = new THREE.Color('#f3f4f6');
  const camera = new THREE.PerspectiveCamera(40, 1, 0.01, 50);
  camera.up.set(0, 0, 1);
  // Frame the reachable sphere around the shoulder (and the obstacles near it).
  const reach = robot.scene_radius_m || 1;
  const center = new THREE.Vector3(...(robot.scene_center_m || [0, 0, 0]));
  const distance = (0.9 * reach) / Math.tan(THREE.MathUtils.degToRad(20));
  const home = {
    position: center.clone().add(new THREE.Vector3(1, 0.78, 0.55).normalize().multiplyScalar(distance)),
    target: center.clone().add(new THREE.Vector3(0, 0, -0.15 * reach)),
  };
  camera.position.copy(home.position);
  const controls = new OrbitControls(camera, renderer.domElement);
  controls.target.copy(home.target);
  controls.update();

  scene.add(new THREE.HemisphereLight('#ffffff', '#9a9a9a', 2.2));
  const sun = new THREE.DirectionalLight('#ffffff', 1.6);
  sun.position.set(2, 1.5, 3);
  scene.add(sun);

  // The floor (z = 0) and the base frame's axes.
  const gridSize = Math.ceil(2.6 * reach * 10) / 10;
  const grid = new THREE.GridHelper(gridSize, Math.round(gridSize / 0.1), '#9ca3af', '#d1d5db');
  grid.rotation.x = Math.PI / 2;
  scene.add(grid);
  const axisLength = Math.max(0.2, 0.55 * reach);
  const axes = new THREE.AxesHelper(axisLength);
  axes.setColors('#d62728', '#2ca02c', '#1f3fbf');
  scene.add(axes);
  const lab = 1.08 * axisLength;
  [['x', [lab, 0, 0], '#d62728'], ['y', [0, lab, 0], '#2ca02c'], ['z', [0, 0, lab], '#1f3fbf']].forEach(([t, p, c]) => {
    const s = textSprite(t, c);
    s.position.set(...p);
    scene.add(s);
  });

  // The base column (fixed) once for the scene.
  robot.capsules.forEach((c) => {
    if (c.moving) return;
    const len = Math.hypot(c.to[0] - c.from[0], c.to[1] - c.from[1], c.to[2] - c.from[2]);
    const mesh = new THREE.Mesh(new THREE.CapsuleGeometry(c.radius, len, 6, 20), new THREE.MeshPhongMaterial({ color: BASE }));
    const a = new THREE.Vector3(...c.from);
    const b = new THREE.Vector3(...c.to);
    mesh.position.copy(a).add(b).multiplyScalar(0.5);
    if (len > 0) mesh.quaternion.setFromUnitVectors(new THREE.Vector3(0, 1, 0), b.clone().sub(a).normalize());
    scene.add(mesh);
  });

  // Obstacles: translucent spheres, one instanced mesh.
  const obstacleCount = Math.floor(obstacles.length / 4);
  let obstacleMesh = null;
  if (obstacleCount > 0) {
    obstacleMesh = new THREE.InstancedMesh(
      new THREE.SphereGeometry(1, 40, 20),
      new THREE.MeshLambertMaterial({ color: OBSTACLE, transparent: true, opacity: 0.5, depthWrite: false }),
      obstacleCount,
    );
    const m = new THREE.Matrix4();
    for (let i = 0; i < obstacleCount; ++i) {
      const r = obstacles[4 * i + 3];
      m.makeScale(r, r, r).setPosition(obstacles[4 * i], obstacles[4 * i + 1], obstacles[4 * i + 2]);
      obstacleMesh.setMatrixAt(i, m);
    }
    obstacleMesh.renderOrder = 2;
    scene.add(obstacleMesh);
  }

  // Start and goal: faint ghost robots and markers at their flange positions.
  const ghosts = new THREE.Group();
  const markers = new THREE.Group();
  scene.add(ghosts, markers);
  const marker = (p, color) => {
    const m = new THREE.Mesh(new THREE.SphereGeometry(0.014, 20, 10), new THREE.MeshBasicMaterial({ color }));
    m.position.set(...p);
    markers.add(m);
  };
  const n = robot.joints.length;
  if (data.start) {
    const g = new RobotFigure(robot, START, { ghost: true });
    g.pose(data.start, obstacles, influence);
    ghosts.add(g.group);
    marker(dhFrames(robot, data.start)[n].o, START);
  }
  if (data.goal) {
    const g = new RobotFigure(robot, GOAL, { ghost: true });
    g.pose(data.goal, obstacles, influence);
    ghosts.add(g.group);
  }
  if (data.goal_position) marker(data.goal_position, GOAL);
  else if (data.goal) marker(dhFrames(robot, data.goal)[n].o, GOAL);

  // Paths: a robot and an end-effector trace each.
  const tracks = (data.paths || []).map((spec) => {
    const track = new PathTrack(spec);
    track.robot = new RobotFigure(robot, spec.color);
    const g = new THREE.BufferGeometry();
    const trace = tracePositions(robot, spec.path);
    g.setAttribute('position', new THREE.BufferAttribute(trace, 3));
    track.trace = new THREE.Line(g, new THREE.LineBasicMaterial({ color: spec.color }));
    track.tracePoints = trace.length / 3;
    track.visible = true;
    scene.add(track.robot.group, track.trace);
    return track;
  });
  if (data.mode !== 'workspace' && tracks.length === 0 && !data.start) {
    // Nothing to show in motion: a robot at home.
    const homeRobot = new RobotFigure(robot, '#1f77b4');
    homeRobot.pose(new Array(n).fill(0), obstacles, influence);
    scene.add(homeRobot.group);
  }

  // Workspace point cloud (Fig. 6), colored by height.
  let cloud = null;
  if (data.points && data.points.count > 0) {
    const p = decodeFloat32(data.points.base64);
    const colors = new Float32Array(p.length);
    let zmin = Infinity;
    let zmax = -Infinity;
    for (let i = 2; i < p.length; i += 3) {
      zmin = Math.min(zmin, p[i]);
      zmax = Math.max(zmax, p[i]);
    }
    const c = [0, 0, 0];
    for (let i = 0; i < p.length; i += 3) {
      heightColor((p[i + 2] - zmin) / Math.max(zmax - zmin, 1e-9), c);
      colors[i] = c[0];
      colors[i + 1] = c[1];
      colors[i + 2] = c[2];
    }
    const g = new THREE.BufferGeometry();
    g.setAttribute('position', new THREE.BufferAttribute(p, 3));
    g.setAttribute('color', new THREE.BufferAttribute(colors, 3));
    cloud = new THREE.Points(g, new THREE.PointsMaterial({ size: 2, sizeAttenuation: false, vertexColors: true }));
    scene.add(cloud);
    const home0 = new RobotFigure(robot, '#1f77b4');
    home0.pose(new Array(n).fill(0), obstacles, influence);
    scene.add(home0.group);
    const shown = `${data.points.count.toLocaleString('en')} flange positions shown` +
      (data.points.total > data.points.count ? ` (an even subset of ${data.points.total.toLocaleString('en')} samples)` : '');
    $('subtitle').textContent = [$('subtitle').textContent, shown].filter(Boolean).join(' — ');
  }

  // ---- The panel: legend, joint table, toggles. ----
  const legend = $('legend');
  tracks.forEach((t, i) => {
    const row = el('label', { class: 'item', 'data-path': String(i) });
    const box = el('input', { type: 'checkbox' });
    box.checked = true;
    box.addEventListener('change', () => {
      t.visible = box.checked;
      t.robot.group.visible = t.visible;
      t.trace.visible = t.visible && $('show-trace').checked;
      refresh();
    });
    row.append(box, el('span', { class: 'swatch', style: `background:${t.spec.color}` }));
    const s = t.spec;
    const status = s.success ? 'reached' : s.status || 'not reached';
    row.append(el('span', { class: 'name' }, s.label));
    row.append(el('span', { class: 'meta' }, `${status}, ${t.count.toLocaleString('en')} waypoints` +
      (Number.isFinite(s.min_clearance_m) ? `, min clearance ${fmt(1000 * s.min_clearance_m, 1)} mm` : '')));
    if (s.message) row.title = s.message;
    legend.appendChild(row);
  });
  const staticItem = (color, text, cls = 'swatch') => {
    const row = el('div', { class: 'item' });
    row.append(el('span', { class: cls, style: `background:${color}` }), el('span', { class: 'name' }, text));
    legend.appendChild(row);
  };
  if (obstacleCount > 0) staticItem(OBSTACLE, `obstacles (${obstacleCount})`, 'swatch round');
  if (data.start) staticItem(START, 'start', 'swatch round');
  if (data.goal || data.goal_position) staticItem(GOAL, 'goal', 'swatch round');
  if (tracks.length > 0) {
    const row = el('div', { class: 'item scale' });
    row.append(el('span', { class: 'ramp' }), el('span', {}, `link clearance 0 → ≥ d_o = ${fmt(1000 * influence, 0)} mm`));
    legend.appendChild(row);
  }
  if (cloud) staticItem('linear-gradient(90deg,#440154,#3a528b,#20908d,#5ec962,#fde725)', 'flange positions, low z → high z');

  const table = $('joints');
  const cells = [];
  if (tracks.length > 0) {
    const head = el('tr');
    head.append(el('th', {}, ''));
    tracks.forEach((t) => {
      const th = el('th', { title: t.spec.label });
      th.append(el('span', { class: 'swatch', style: `background:${t.spec.color}` }), document.createTextNode(' ' + t.spec.label));
      head.append(th);
    });
    table.appendChild(head);
    const rows = robot.joints.map((j, i) => `q${i + 1} (°)`).concat(['waypoint', 'clearance (mm)']);
    rows.forEach((name) => {
      const tr = el('tr');
      tr.append(el('th', {}, name));
      const r = tracks.map(() => {
        const td = el('td');
        tr.appendChild(td);
        return td;
      });
      cells.push(r);
      table.appendChild(tr);
    });
  } else {
    table.hidden = true;
  }

  const toggle = (id, fn) => $(id).addEventListener('change', (e) => {
    fn(e.target.checked);
    refresh();
  });
  toggle('show-frames', (v) => tracks.forEach((t) => t.robot.setFramesVisible(v)));
  toggle('show-trace', (v) => tracks.forEach((t) => (t.trace.visible = v && t.visible)));
  toggle('show-ghosts', (v) => (ghosts.visible = v));
  toggle('show-obstacles', (v) => {
    if (obstacleMesh) obstacleMesh.visible = v;
  });
  if (data.mode === 'workspace') {
    $('player').hidden = true;
    $('toggles').hidden = true;
  }

  // ---- Playback. ----
  const state = { u: 0, playing: false, speed: 1, rendered: 0, shown: [] };
  let last = performance.now();
  const play = $('play');
  const scrubber = $('scrubber');
  const readout = $('readout');
  const speed = $('speed');
  const hasMotion = tracks.some((t) => t.count > 1);
  play.disabled = !hasMotion;
  scrubber.disabled = tracks.length === 0;
  const setPlaying = (v) => {
    state.playing = v && hasMotion;
    play.textContent = state.playing ? '❚❚ Pause' : '▶ Play';
    play.setAttribute('aria-pressed', String(state.playing));
  };
  play.addEventListener('click', () => {
    if (!state.playing && state.u >= 1) state.u = 0;
    setPlaying(!state.playing);
    last = performance.now();
    refresh();
  });
  speed.addEventListener('change', () => (state.speed = Number(speed.value) || 1));
  scrubber.addEventListener('input', () => {
    setPlaying(false);
    seek(Number(scrubber.value) / Number(scrubber.max));
  });
  const stepWaypoint = (delta) => {
    const t = tracks.find((x) => x.visible) || tracks[0];
    if (!t) return;
    setPlaying(false);
    const cur = t.at(state.u).index;
    seek(t.fractionOf(cur + delta));
  };
  window.addEventListener('keydown', (e) => {
    if (e.target && (e.target.tagName === 'SELECT' || (e.target.tagName === 'INPUT' && e.target.type !== 'checkbox' && e.target.type !== 'range'))) return;
    const k = e.key;
    if (k === ' ') {
      play.click();
    } else if (k === 'ArrowRight' || k === 'ArrowLeft') {
      stepWaypoint(k === 'ArrowRight' ? 1 : -1);
    } else if (k === 'Home' || k === 'End') {
      setPlaying(false);
      seek(k === 'Home' ? 0 : 1);
    } else if (k === 'r') {
      camera.position.copy(home.position);
      controls.target.copy(home.target);
      controls.update();
      refresh();
    } else if (k === 'f' || k === 't' || k === 'g' || k === 'o') {
      const id = { f: 'show-frames', t: 'show-trace', g: 'show-ghosts', o: 'show-obstacles' }[k];
      $(id).click();
    } else {
      return;
    }
    e.preventDefault();
  });

  // The panel's text is redrawn at most 10 times a second while playing (it costs the browser
  // layout and paint on every change), at once otherwise.
  let lastText = -Infinity;
  function update() {
    const now = performance.now();
    const text = !state.playing || now - lastText >= 100;
    if (text) lastText = now;
    state.shown = tracks.map((t, i) => {
      const { q, index } = t.at(state.u);
      const pose = t.robot.pose(q, obstacles, influence);
      const c = cells;
      if (c.length && text) {
        for (let j = 0; j < n; ++j) c[j][i].textContent = fmt((q[j] * 180) / Math.PI, 1);
        c[n][i].textContent = `${index + 1} / ${t.count}`;
        c[n + 1][i].textContent = fmt(1000 * pose.minClearance, 1);
        c[n + 1][i].className = pose.minClearance <= 0 ? 'hit' : pose.minClearance < influence ? 'near' : '';
      }
      return { index, q, flange: pose.frames[n].o, clearance_m: pose.minClearance, link_colors: t.robot.linkColors.slice() };
    });
    if (!text) return;
    if (document.activeElement !== scrubber) scrubber.value = String(Math.round(state.u * Number(scrubber.max)));
    readout.textContent = tracks.length ? `${fmt(100 * state.u, 1)} %` : '';
  }

  let dirty = true;
  function refresh() {
    dirty = true;
  }
  /** Shows fraction u of the paths: the state (and window.apfstarScene.state()) at once, the picture at the next frame. */
  function seek(u) {
    state.u = Math.min(Math.max(u, 0), 1);
    update();
    refresh();
  }
  controls.addEventListener('change', refresh);

  function resize() {
    const w = view.clientWidth || window.innerWidth;
    const h = view.clientHeight || window.innerHeight;
    renderer.setSize(w, h, false);
    renderer.domElement.style.width = w + 'px';
    renderer.domElement.style.height = h + 'px';
    camera.aspect = w / Math.max(h, 1);
    // Center the scene in the part of the window the panel leaves free.
    const panel = $('panel').hidden ? 0 : $('panel').offsetWidth + 10;
    if (w > 2 * panel) camera.setViewOffset(w, h, -panel / 2, 0, w, h);
    else camera.clearViewOffset();
    camera.updateProjectionMatrix();
    refresh();
  }
  window.addEventListener('resize', resize);
  resize();

  // Adaptive resolution: while frames follow each other (playing, orbiting) slower than 40 per
  // second, draw fewer pixels (down to 0.35 of the full ratio: only software rasterizers get
  // there); once still for 0.3 s, draw at full resolution again.
  const quality = { ratio: fullRatio, streak: 0, slow: 0, lastDraw: 0, idleSince: 0 };
  const setRatio = (r) => {
    quality.ratio = r;
    renderer.setPixelRatio(r);
    resize();
  };
  function frame(now) {
    requestAnimationFrame(frame);
    const dt = Math.min((now - last) / 1000, 0.25);
    last = now;
    if (state.playing) {
      state.u += (dt * state.speed) / PLAY_SECONDS;
      if (state.u >= 1) {
        state.u = 1;
        setPlaying(false);
      }
      dirty = true;
    }
    if (!dirty) {
      quality.streak = 0;
      if (quality.ratio < fullRatio && now - quality.lastDraw > 300) setRatio(fullRatio);
      return;
    }
    dirty = false;
    if (quality.streak > 0) {
      quality.slow = 0.9 * quality.slow + 0.1 * (now - quality.lastDraw > 1000 / 40 ? 1 : 0);
      if (quality.streak % 10 === 0 && quality.slow > 0.5 && quality.ratio > 0.35 * fullRatio) {
        setRatio(Math.max(0.35 * fullRatio, 0.75 * quality.ratio));
        quality.slow = 0;
      }
    }
    quality.streak += 1;
    quality.lastDraw = now;
    update();
    renderer.render(scene, camera);
    state.rendered += 1;
  }
  update();
  renderer.render(scene, camera);
  state.rendered += 1;
  requestAnimationFrame(frame);

  const kinematics = (q) => {
    const f = dhFrames(robot, q);
    return {
      frames: f.map((x) => ({ x: x.x.slice(), y: x.y.slice(), z: x.z.slice(), o: x.o.slice() })),
      capsules: capsulesAt(robot, f).map((c) => ({ a: c.a, b: c.b, r: c.r })),
    };
  };

  // A read-only summary for tests and the curious (docs/viewer.md).
  window.apfstarScene = Object.freeze({
    ready: true,
    webgl: true,
    error: null,
    version: data.version,
    mode: data.mode,
    robot: robot.name,
    capsules: robot.capsules.length,
    obstacles: obstacleMesh ? obstacleMesh.count : 0,
    start: !!data.start,
    goal: !!(data.goal || data.goal_position),
    points: cloud ? cloud.geometry.attributes.position.count : 0,
    paths: Object.freeze(tracks.map((t) => Object.freeze({
      label: t.spec.label,
      planner: t.spec.planner,
      status: t.spec.status,
      success: t.spec.success,
      color: t.spec.color,
      waypoints: t.count,
      tracePoints: t.tracePoints,
    }))),
    colors: Object.freeze({ obstacle: OBSTACLE, start: START, goal: GOAL, danger: '#d62728', base: BASE }),
    state: () => ({ playing: state.playing, fraction: state.u, speed: state.speed, shown: state.shown.map((s) => ({ ...s, q: s.q.slice() })) }),
    stats: () => ({ frames: state.rendered, time_ms: performance.now(), pixel_ratio: quality.ratio, full_pixel_ratio: fullRatio,
      antialias: !software, renderer: rendererName }),
    kinematics,
  });
}

try {
  main();
} catch (e) {
  showMessage('The viewer failed: ' + (e && e.message ? e.message : String(e)));
  window.apfstarScene = Object.freeze({ ready: true, webgl: false, error: String(e && e.message ? e.message : e) });
  throw e;
}
