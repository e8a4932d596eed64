// Entry point: wires the Foxglove client to the scene, plots and playback
// bar, runs the render loop, frames the camera and keeps the HUD and the
// test counters (DOM spans + window.icosaViewer) current.

import * as THREE from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';
import { FoxgloveClient } from './foxglove_client.js';
import { SceneRenderer } from './scene_renderer.js';
import { MetricsPlots } from './plots.js';
import { PlaybackControls } from './playback_controls.js';

const BACKGROUND = 0x1c2330;  // dark blue-grey, far from the robots' orange
const ELEVATION = THREE.MathUtils.degToRad(50);
const AZIMUTH = THREE.MathUtils.degToRad(-65); // camera south-south-east of the target
const MIN_DISTANCE = 6;
const FIT_MARGIN = 0.8; // use 80% of the half-fov: margin around the robots
const FPS_WINDOW_MS = 2000;

const $ = (id) => document.getElementById(id);

// ------------------------------------------------------------- test hooks

// Updated in place, so a test can read it at any time.
const stats = { samples: 0, scenes: 0, robots: 0, fps: 0, frames: 0, connected: false };
window.icosaViewer = stats;

const el = {
  connection: $('connection'),
  samples: $('sample-count'),
  scenes: $('scene-count'),
  robots: $('robot-count'),
  fps: $('fps'),
  frames: $('frame-count'),
  mode: $('mode'),
  simTime: $('sim-time'),
  pois: $('pois'),
  reward: $('reward'),
  cameraHint: $('camera-hint'),
};

function showConnection() {
  el.connection.textContent = stats.connected ? 'connected' : 'disconnected';
  el.connection.className = stats.connected ? 'good' : 'bad';
}

// ---------------------------------------------------------------- three.js

const renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
renderer.setPixelRatio(Math.min(window.devicePixelRatio || 1, 2));
renderer.setSize(window.innerWidth, window.innerHeight);
$('view').appendChild(renderer.domElement);

const scene = new THREE.Scene();
scene.background = new THREE.Color(BACKGROUND);
scene.add(new THREE.AmbientLight(0xffffff, 0.55));
const sun = new THREE.DirectionalLight(0xffffff, 1.0);
sun.position.set(0.4, -0.6, 1.0); // from above, slightly toward the camera
scene.add(sun);

const camera = new THREE.PerspectiveCamera(50, window.innerWidth / window.innerHeight, 0.05, 5000);
camera.up.set(0, 0, 1); // world is Z-up; must precede OrbitControls
camera.position.set(8, -12, 12);
camera.lookAt(0, 0, 0);

const controls = new OrbitControls(camera, renderer.domElement);
controls.target.set(0, 0, 0);
let autoFrame = true;
controls.addEventListener('start', () => {
  autoFrame = false;
  el.cameraHint.textContent = 'camera: manual (double-click to follow robots)';
});
renderer.domElement.addEventListener('dblclick', () => {
  autoFrame = true;
  framedOnce = false;
  el.cameraHint.textContent = 'camera: following robots (drag to take over)';
});

const entities = new SceneRenderer(scene);
// Non-enumerable, so JSON.stringify(window.icosaViewer) shows only the counters.
Object.defineProperty(stats, 'debug', { value: { THREE, scene, camera, renderer, entities } });

function onResize() {
  const w = window.innerWidth, h = window.innerHeight;
  renderer.setSize(w, h);
  camera.aspect = w / h;
  camera.updateProjectionMatrix();
  entities.setResolution(w, h);
  plots.markDirty();
}
window.addEventListener('resize', onResize);

// ------------------------------------------------------------ camera frame

const boxes = [];
const boxPool = [];
const centroid = new THREE.Vector3();
const corner = new THREE.Vector3();
const goalPos = new THREE.Vector3();
const goalTarget = new THREE.Vector3();
const viewDir = new THREE.Vector3();
const fwd = new THREE.Vector3();
const right = new THREE.Vector3();
const upv = new THREE.Vector3();
let framedOnce = false;
let framedCount = 0;

/**
 * Frames all robots (or, before any arrives, terrain and obstacles): looks
 * at their centroid from 50 degrees elevation, just far enough that their
 * bounding box fits the view with a margin (never closer than 6 m).
 */
function frameCamera(dtS) {
  let groups = entities.groupsWithPrefix('robot/');
  if (!groups.length) {
    groups = entities.groupsWithPrefix('terrain').concat(entities.groupsWithPrefix('obstacle/'));
  }
  if (!groups.length) return;
  entities.root.updateMatrixWorld(true);
  // Per-entity boxes, not one world-aligned union box: seen at an angle,
  // the empty corners of a union box would push the camera far back.
  boxes.length = 0;
  centroid.set(0, 0, 0);
  for (const g of groups) {
    const b = boxPool[boxes.length] || (boxPool[boxes.length] = new THREE.Box3());
    entities.boxOf(g, b);
    if (b.isEmpty()) continue;
    boxes.push(b);
    b.getCenter(corner);
    centroid.add(corner);
  }
  const n = boxes.length;
  if (!n) return;
  centroid.divideScalar(n);
  // View direction is fixed (50 deg elevation, fixed azimuth); find the
  // distance at which every box corner is inside both fovs.
  viewDir.set(
    Math.cos(ELEVATION) * Math.cos(AZIMUTH),
    Math.cos(ELEVATION) * Math.sin(AZIMUTH),
    Math.sin(ELEVATION)); // from target toward camera
  fwd.copy(viewDir).negate();
  right.crossVectors(fwd, camera.up).normalize();
  upv.crossVectors(right, fwd);
  const tanV = Math.tan(THREE.MathUtils.degToRad(camera.fov) / 2) * FIT_MARGIN;
  const tanH = tanV * camera.aspect;
  let dist = MIN_DISTANCE;
  for (const b of boxes) {
    for (let i = 0; i < 8; i++) {
      corner.set(
        i & 1 ? b.max.x : b.min.x,
        i & 2 ? b.max.y : b.min.y,
        i & 4 ? b.max.z : b.min.z).sub(centroid);
      const depth = corner.dot(fwd);
      dist = Math.max(dist,
        Math.abs(corner.dot(right)) / tanH - depth,
        Math.abs(corner.dot(upv)) / tanV - depth);
    }
  }
  goalTarget.copy(centroid);
  goalPos.copy(viewDir).multiplyScalar(dist).add(centroid);
  // Ease toward the goal so moving robots do not shake the view; snap when
  // the set of framed entities changes (first data, robots joining) so a
  // screenshot right after load is already framed.
  const snap = !framedOnce || n !== framedCount;
  const k = snap ? 1 : 1 - Math.exp(-3 * Math.min(dtS, 0.2));
  framedOnce = true;
  framedCount = n;
  camera.position.lerp(goalPos, k);
  controls.target.lerp(goalTarget, k);
  camera.lookAt(controls.target);
  const far = Math.max(500, dist * 10);
  if (camera.far !== far) {
    camera.far = far;
    camera.updateProjectionMatrix();
  }
}

// ------------------------------------------------------------------- panels

const plots = new MetricsPlots($('plot-speed'), $('plot-energy'), $('plot-score'));

function updateRobotCount() {
  const n = entities.countWithPrefix('robot/');
  if (n !== stats.robots) {
    stats.robots = n;
    el.robots.textContent = String(n);
  }
}

function onScene(update) {
  entities.apply(update);
  stats.scenes++;
  el.scenes.textContent = String(stats.scenes);
  updateRobotCount();
}

function onMetrics(m) {
  plots.add(m);
  const t = Number(m.sim_time_s);
  if (Number.isFinite(t)) el.simTime.textContent = t.toFixed(1);
  const s = m.score;
  if (s) {
    el.pois.textContent = `${s.pois_observed ?? '-'}/${s.pois_total ?? '-'}`;
    const g = Number(s.global_reward);
    el.reward.textContent = Number.isFinite(g) ? g.toFixed(3) : '-';
  } else {
    el.pois.textContent = '-';
    el.reward.textContent = '-';
  }
}

// -------------------------------------------------------------- connection

function serverUrl() {
  const q = new URLSearchParams(location.search).get('ws');
  if (q) return q;
  const proto = location.protocol === 'https:' ? 'wss:' : 'ws:';
  return `${proto}//${location.host}/`;
}

let playback = null;
const client = new FoxgloveClient(serverUrl(), {
  topics: {
    '/scene': onScene,
    '/icosa/metrics': onMetrics,
    '/icosa/playback': (pb) => {
      playback.update(pb);
      el.mode.textContent = pb.mode === 'bag' ? 'bag' : 'live';
    },
  },
  onStatus: (connected) => {
    stats.connected = connected;
    showConnection();
    if (!connected) {
      // The server re-sends the full scene on reconnect; start clean.
      entities.apply({ deletions: [{ type: 1 }] });
      updateRobotCount();
      playback.update(null);
      el.mode.textContent = '-';
    }
  },
  onBinary: () => {
    stats.samples++;
    el.samples.textContent = String(stats.samples);
  },
});
playback = new PlaybackControls($('playback'), (msg) => client.send(msg));
showConnection();
client.start();

// ------------------------------------------------------------- render loop

const frameTimes = [];
let lastFrameMs = performance.now();
let lastFpsShown = 0;

function loop(now) {
  requestAnimationFrame(loop);
  const dtS = Math.max(0, (now - lastFrameMs) / 1000);
  lastFrameMs = now;

  entities.expire(performance.now());
  updateRobotCount();
  if (autoFrame) frameCamera(dtS);
  else controls.update();
  entities.beforeRender(camera);
  renderer.render(scene, camera);
  plots.draw();

  stats.frames++;
  frameTimes.push(now);
  while (frameTimes.length > 2 && now - frameTimes[0] > FPS_WINDOW_MS) frameTimes.shift();
  if (now - lastFpsShown > 250) {
    lastFpsShown = now;
    const span = frameTimes[frameTimes.length - 1] - frameTimes[0];
    stats.fps = span > 0 ? ((frameTimes.length - 1) * 1000) / span : 0;
    el.fps.textContent = stats.fps.toFixed(1);
    el.frames.textContent = String(stats.frames);
  }
}
onResize();
requestAnimationFrame(loop);
