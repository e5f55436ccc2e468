// The replay page's entry: reads the run inlined by `cargo xtask replay` (<script id="replay-data">),
// builds the scene and plays it. The page states its frame on <body> (data-frame, data-time in s,
// data-payload: the payload's position in F_W, m; data-payload-screen: its pixel on the canvas;
// data-playing) so a test or a user's script can follow it.
import * as THREE from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';
import { legend } from './colour.js';
import { controls, overlay } from './overlay.js';
import { System } from './system.js';
import { addGround, addWorld } from './world.js';

const data = JSON.parse(document.getElementById('replay-data').textContent);
const frames = data.frames;
const n = frames.t.length;

const renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
renderer.setPixelRatio(window.devicePixelRatio);
renderer.setSize(window.innerWidth, window.innerHeight);
document.body.appendChild(renderer.domElement);

const scene = new THREE.Scene();
scene.background = new THREE.Color(0xb8c9d6);
scene.add(new THREE.HemisphereLight(0xdde8ff, 0x303030, 1.5));
const sun = new THREE.DirectionalLight(0xffffff, 2);
sun.position.set(10, -20, 30);
scene.add(sun);

const extent = addWorld(scene, data.world);
for (let k = 0; k < n; k += 1) extent.expandByPoint(new THREE.Vector3(...frames.payload_p.slice(3 * k, 3 * k + 3)));
addGround(scene, extent);
const system = new System(scene, data.geometry);

system.pose(frames, 0); // the camera starts on the payload and follows it from there
const camera = new THREE.PerspectiveCamera(50, window.innerWidth / window.innerHeight, 0.05, 500);
camera.up.set(0, 0, 1); // F_W is z up
const orbit = new OrbitControls(camera, renderer.domElement);
orbit.target.copy(system.payload.position);
camera.position.copy(system.payload.position).add(new THREE.Vector3(3.5, -5, 2.5));
orbit.update();

document.body.appendChild(legend(data.geometry.tension_scale, data.geometry.tension_bounds));
const show = overlay(document.body, data);
let playing = false;
let frame = 0;
let clock = frames.t[0]; // s of run time shown
let last = null; // ms of the wall clock at the previous animation frame
let dirty = true;
const ui = controls(document.body, n, (k) => seek(k), () => setPlaying(!playing));

/** The last frame at or before run time `t` (s). */
function frameAt(t) {
  let lo = 0;
  let hi = n - 1;
  while (lo < hi) {
    const mid = (lo + hi + 1) >> 1;
    if (frames.t[mid] <= t) lo = mid;
    else hi = mid - 1;
  }
  return lo;
}

function seek(k) {
  frame = Math.min(Math.max(k, 0), n - 1);
  clock = frames.t[frame];
  dirty = true;
}

function setPlaying(on) {
  playing = on;
  if (playing && frame === n - 1) seek(0);
  last = null;
  ui.setPlaying(playing);
  document.body.dataset.playing = String(playing);
}

const moved = new THREE.Vector3();
function draw() {
  const before = system.payload.position.clone();
  system.pose(frames, frame);
  if (ui.follow.checked) {
    moved.subVectors(system.payload.position, before);
    orbit.target.add(moved);
    camera.position.add(moved);
    orbit.update();
  }
  renderer.render(scene, camera);
  show(frame);
  ui.slider.value = String(frame);
  const p = system.payload.position;
  const s = p.clone().project(camera);
  const body = document.body.dataset;
  body.frame = String(frame);
  body.time = frames.t[frame].toFixed(3);
  body.payload = [p.x, p.y, p.z].map((v) => v.toFixed(4)).join(',');
  body.payloadScreen = [((s.x + 1) / 2) * window.innerWidth, ((1 - s.y) / 2) * window.innerHeight]
    .map((v) => v.toFixed(1))
    .join(',');
  body.ready = 'true';
}

function tick(now) {
  if (playing) {
    if (last !== null) clock += (now - last) / 1000;
    last = now;
    const k = frameAt(clock);
    if (k !== frame) {
      frame = k;
      dirty = true;
    }
    if (frame === n - 1) setPlaying(false);
  }
  if (dirty) {
    dirty = false;
    draw();
  }
  requestAnimationFrame(tick);
}

orbit.addEventListener('change', () => {
  dirty = true;
});
window.addEventListener('resize', () => {
  camera.aspect = window.innerWidth / window.innerHeight;
  camera.updateProjectionMatrix();
  renderer.setSize(window.innerWidth, window.innerHeight);
  dirty = true;
});
window.addEventListener('keydown', (e) => {
  // On the button or the slider the browser already acts on the key.
  if (e.key === ' ' && !(e.target instanceof HTMLButtonElement || e.target instanceof HTMLInputElement)) {
    setPlaying(!playing);
  }
});
document.body.dataset.playing = 'false';
requestAnimationFrame(tick);
