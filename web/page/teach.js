// The page of `ilosa teach` and `ilosa view`: a three.js view of the simulated Panda, its scene
// and the learner's view, and the controls of the session through the HTTP API (docs/teach.md).
import * as THREE from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';
import { draggedHandForce, KeyRamp, TELEOP_KEYS, COMMAND_KEYS } from '/static/input_mapping.js';
import { startPlayback, viewPanelRows } from '/static/playback.js';

// Set by /api/scene when the page plays a recorded run (`ilosa view`) instead of a session.
let viewSummary = null;

const clientId = sessionStorage.getItem('ilosaClient') ||
  (() => { const id = 'tab-' + Math.random().toString(36).slice(2, 10);
           sessionStorage.setItem('ilosaClient', id); return id; })();
const token = new URLSearchParams(location.search).get('token');
const withToken = (url) => token ? url + (url.includes('?') ? '&' : '?') + 'token=' + encodeURIComponent(token) : url;

// What an end-to-end test or a benchmark reads.
// renderMs and frameMs: how long the last draws and stream frames held the page's one thread (a
// key press or a stream event waits behind them), for the key round-trip benchmark.
const probe = window.__ilosa = { state: null, frames: 0, keyLatenciesMs: [], pendingKey: null,
                                 errors: [], fieldUpdates: 0, renderMs: [], frameMs: [] };
const keepLast = (list, x) => { list.push(x); if (list.length > 500) list.shift(); };

// ---------- scene ----------
const container = document.getElementById('view');
const renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
// A browser without a GPU (software WebGL: SwiftShader, llvmpipe) rasterises every frame on the
// CPU that the simulation, the server and the page's inputs also need: at 1280 × 800 on 2 cores
// that alone made a key press take 60 ms to reach the robot. There the page draws "light" (half
// resolution, at most 20 frames/s); `?draw=full` or `?draw=light` overrides the choice.
function rendererName() {
  const gl = renderer.getContext(), info = gl.getExtension('WEBGL_debug_renderer_info');
  return String(info ? gl.getParameter(info.UNMASKED_RENDERER_WEBGL) : gl.getParameter(gl.RENDERER));
}
const drawParam = new URLSearchParams(location.search).get('draw');
const webglRenderer = rendererName();
const lightDrawing = drawParam === 'light' ||
  (drawParam !== 'full' && /swiftshader|llvmpipe|softpipe|software/i.test(webglRenderer));
const minFrameIntervalMs = lightDrawing ? 50 : 30;
renderer.setPixelRatio(lightDrawing ? 0.5 : 1);
probe.drawing = { renderer: webglRenderer, light: lightDrawing };
container.appendChild(renderer.domElement);
const scene = new THREE.Scene();
scene.background = new THREE.Color(0x1e2229);
const camera = new THREE.PerspectiveCamera(45, 1, 0.01, 20);
camera.up.set(0, 0, 1);
camera.position.set(1.55, -1.25, 0.95);
const orbit = new OrbitControls(camera, renderer.domElement);
orbit.target.set(0.35, 0, 0.3);
orbit.mouseButtons = { LEFT: null, MIDDLE: THREE.MOUSE.DOLLY, RIGHT: THREE.MOUSE.ROTATE };
orbit.update();
scene.add(new THREE.HemisphereLight(0xffffff, 0x303040, 1.6));
const sun = new THREE.DirectionalLight(0xffffff, 1.4);
sun.position.set(1, -1, 2);
scene.add(sun);
const grid = new THREE.GridHelper(2, 20, 0x556070, 0x363c46);
grid.rotation.x = Math.PI / 2;
scene.add(grid);
scene.add(new THREE.AxesHelper(0.15));

function resize() {
  const w = container.clientWidth, h = container.clientHeight;
  renderer.setSize(w, h);
  camera.aspect = w / h;
  camera.updateProjectionMatrix();
}
window.addEventListener('resize', resize);
resize();

const v3 = (a) => new THREE.Vector3(a[0], a[1], a[2]);
const setPose = (obj, p) => { obj.position.set(p[0], p[1], p[2]); obj.quaternion.set(p[4], p[5], p[6], p[3]); };

// The arm: a link from each joint frame's origin to the next (base, links 1..7, TCP).
const linkMaterial = new THREE.MeshStandardMaterial({ color: 0xeeeeee, roughness: 0.5 });
const jointMaterial = new THREE.MeshStandardMaterial({ color: 0xff9a3c, roughness: 0.5 });
const arm = new THREE.Group();
scene.add(arm);
const segments = [], joints = [];
for (let i = 0; i < 8; ++i) {
  const seg = new THREE.Mesh(new THREE.CylinderGeometry(0.045, 0.045, 1, 16), linkMaterial);
  arm.add(seg); segments.push(seg);
  const j = new THREE.Mesh(new THREE.SphereGeometry(0.052, 16, 12), jointMaterial);
  arm.add(j); joints.push(j);
}
const hand = new THREE.Mesh(new THREE.BoxGeometry(0.05, 0.2, 0.06), linkMaterial);
arm.add(hand);
const fingers = [0, 1].map(() => { const f = new THREE.Mesh(new THREE.BoxGeometry(0.02, 0.015, 0.05), jointMaterial); arm.add(f); return f; });
const baseMesh = new THREE.Mesh(new THREE.CylinderGeometry(0.1, 0.11, 0.06, 24), linkMaterial);
baseMesh.rotation.x = Math.PI / 2; baseMesh.position.z = 0.03; scene.add(baseMesh);

function placeSegment(mesh, a, b) {
  const d = new THREE.Vector3().subVectors(b, a);
  const len = d.length();
  mesh.visible = len > 1e-3;
  if (!mesh.visible) return;
  mesh.position.copy(a).addScaledVector(d, 0.5);
  mesh.scale.set(1, len, 1);
  mesh.quaternion.setFromUnitVectors(new THREE.Vector3(0, 1, 0), d.normalize());
}

function drawArm(links, gripper) {
  const points = [new THREE.Vector3(0, 0, 0), ...links.map((p) => v3(p))];
  for (let i = 0; i < 8; ++i) {
    placeSegment(segments[i], points[i], points[i + 1]);
    joints[i].position.copy(points[i + 1]);
    joints[i].visible = i < 7;
  }
  // The hand sits between the flange and the TCP, across the TCP frame's y axis.
  const tcp = links[7];
  const q = new THREE.Quaternion(tcp[4], tcp[5], tcp[6], tcp[3]);
  const z = new THREE.Vector3(0, 0, 1).applyQuaternion(q), y = new THREE.Vector3(0, 1, 0).applyQuaternion(q);
  hand.position.copy(v3(tcp)).addScaledVector(z, -0.065);
  hand.quaternion.copy(q);
  fingers.forEach((f, k) => {
    f.position.copy(v3(tcp)).addScaledVector(z, -0.02).addScaledVector(y, (k ? 1 : -1) * (gripper / 2 + 0.008));
    f.quaternion.copy(q);
  });
}

// Scene bodies, half-spaces, goal and path (from /api/scene).
const sceneBodies = [];
function shapeMesh(shape, color, opacity) {
  const m = new THREE.MeshStandardMaterial({ color, roughness: 0.7, transparent: opacity < 1, opacity });
  let g;
  if (shape.kind === 'brick') g = new THREE.BoxGeometry(2 * shape.size[0], 2 * shape.size[1], 2 * shape.size[2]);
  else g = new THREE.SphereGeometry(1, 20, 14);
  const mesh = new THREE.Mesh(g, m);
  if (shape.kind === 'sphere') mesh.scale.setScalar(shape.size[0]);
  if (shape.kind === 'ellipsoid') mesh.scale.set(shape.size[0], shape.size[1], shape.size[2]);
  setPose(mesh, shape.pose);
  return mesh;
}
function buildScene(s) {
  const palette = [0x5b8def, 0xd9a441, 0x9b6bd6, 0x4fbf9f, 0xd46a6a];
  (s.bodies || []).forEach((b, i) => {
    const group = new THREE.Group();
    b.shapes.forEach((sh) => group.add(shapeMesh(sh, palette[i % palette.length], b.fixed ? 0.75 : 1)));
    scene.add(group); sceneBodies.push(group);
  });
  (s.half_spaces || []).forEach((h) => {
    const plane = new THREE.Mesh(new THREE.PlaneGeometry(1.4, 1.4),
      new THREE.MeshStandardMaterial({ color: 0x8a7a66, transparent: true, opacity: 0.55, side: THREE.DoubleSide }));
    plane.position.copy(v3(h.point));
    plane.quaternion.setFromUnitVectors(new THREE.Vector3(0, 0, 1), v3(h.normal).normalize());
    if (Math.abs(h.normal[2]) > 0.9) { plane.position.x = Math.max(plane.position.x, 0.5); }
    scene.add(plane);
  });
  (s.hand_shapes || []).forEach((sh) => { const m = shapeMesh(sh, 0xcccccc, 1); m.userData.local = sh.pose; handShapes.push(m); scene.add(m); });
  (s.props || []).forEach((pr) => {
    const m = new THREE.MeshStandardMaterial({ color: new THREE.Color(pr.color), roughness: 0.6 });
    const g = pr.kind === 'cylinder'
      ? new THREE.CylinderGeometry(pr.size[0], pr.size[0], 2 * pr.size[1], 24).rotateX(Math.PI / 2)
      : new THREE.BoxGeometry(2 * pr.size[0], 2 * pr.size[1], 2 * pr.size[2]);
    const mesh = new THREE.Mesh(g, m);
    if (pr.frame === 'tcp') { mesh.userData.local = pr.pose; handShapes.push(mesh); } else setPose(mesh, pr.pose);
    scene.add(mesh);
  });
  if (s.goal) {
    const goal = new THREE.Mesh(new THREE.SphereGeometry(s.goal_tolerance, 20, 14),
      new THREE.MeshBasicMaterial({ color: 0x3ddc84, transparent: true, opacity: 0.3 }));
    goal.position.copy(v3(s.goal)); scene.add(goal);
  }
  if (s.path && s.path.length > 1) {
    const line = new THREE.Line(new THREE.BufferGeometry().setFromPoints(s.path.map(v3)),
      new THREE.LineDashedMaterial({ color: 0x8899aa, dashSize: 0.01, gapSize: 0.01 }));
    line.computeLineDistances(); scene.add(line);
  }
}
const handShapes = [];

// TCP trail, attractor and the line to it, stiffness ellipsoid, hand handle.
const TRAIL = 600;
const trailGeometry = new THREE.BufferGeometry();
trailGeometry.setAttribute('position', new THREE.BufferAttribute(new Float32Array(3 * TRAIL), 3));
const trail = new THREE.Line(trailGeometry, new THREE.LineBasicMaterial({ color: 0x66e0ff }));
trail.frustumCulled = false;
scene.add(trail);
let trailCount = 0, lastPhase = null, lastRow = null;
const attractor = new THREE.Mesh(new THREE.SphereGeometry(0.014, 16, 12), new THREE.MeshBasicMaterial({ color: 0xff5050 }));
scene.add(attractor);
const attractorLineGeometry = new THREE.BufferGeometry().setFromPoints([new THREE.Vector3(), new THREE.Vector3()]);
const attractorLine = new THREE.Line(attractorLineGeometry, new THREE.LineBasicMaterial({ color: 0xff5050 }));
attractorLine.frustumCulled = false;
scene.add(attractorLine);
const ellipsoid = new THREE.Mesh(new THREE.SphereGeometry(1, 24, 16),
  new THREE.MeshStandardMaterial({ color: 0x4aa3ff, transparent: true, opacity: 0.28, depthWrite: false }));
scene.add(ellipsoid);
const ellipsoidWire = new THREE.LineSegments(new THREE.WireframeGeometry(new THREE.SphereGeometry(1, 12, 8)),
  new THREE.LineBasicMaterial({ color: 0x4aa3ff, transparent: true, opacity: 0.5 }));
scene.add(ellipsoidWire);
const handle = new THREE.Mesh(new THREE.SphereGeometry(0.03, 20, 14), new THREE.MeshBasicMaterial({ color: 0xffd23f }));
handle.visible = false;
scene.add(handle);
const springGeometry = new THREE.BufferGeometry().setFromPoints([new THREE.Vector3(), new THREE.Vector3()]);
const spring = new THREE.Line(springGeometry, new THREE.LineBasicMaterial({ color: 0xffd23f }));
spring.frustumCulled = false; spring.visible = false;
scene.add(spring);

// The learner's view under the TCP: variance as a coloured plane, K·Δx as arrows on it.
const fieldCanvas = document.createElement('canvas');
fieldCanvas.width = fieldCanvas.height = 128;
const fieldTexture = new THREE.CanvasTexture(fieldCanvas);
const fieldPlane = new THREE.Mesh(new THREE.PlaneGeometry(1, 1),
  new THREE.MeshBasicMaterial({ map: fieldTexture, transparent: true, opacity: 0.55, side: THREE.DoubleSide, depthWrite: false }));
fieldPlane.visible = false;
scene.add(fieldPlane);
const arrows = new THREE.LineSegments(new THREE.BufferGeometry(), new THREE.LineBasicMaterial({ color: 0xffffff }));
arrows.frustumCulled = false; arrows.visible = false;
scene.add(arrows);

function drawField(f) {
  if (!f) { fieldPlane.visible = arrows.visible = false; return; }
  probe.fieldUpdates++; needsRender = true;
  const [a, b] = f.axes, k = f.fixed_axis;
  const point = (u, v) => { const p = [0, 0, 0]; p[a] = u; p[b] = v; p[k] = f.value; return new THREE.Vector3(...p); };
  const [u0, u1] = f.u_range, [w0, w1] = f.v_range;
  // Variance heat map: purple where the learner is unsure, clear where it is sure.
  const n = f.samples, ctx = fieldCanvas.getContext('2d');
  const img = ctx.createImageData(n, n);
  for (let r = 0; r < n; ++r) for (let c = 0; c < n; ++c) {
    const s = Math.min(1, Math.max(0, f.variance[r * n + c] / f.prior_variance));
    const o = 4 * ((n - 1 - r) * n + c);
    img.data[o] = 60 + 150 * s; img.data[o + 1] = 40 + 40 * (1 - s); img.data[o + 2] = 90 + 140 * s; img.data[o + 3] = 40 + 200 * s;
  }
  fieldCanvas.width = fieldCanvas.height = n;
  ctx.putImageData(img, 0, 0);
  fieldTexture.needsUpdate = true;
  const center = point((u0 + u1) / 2, (w0 + w1) / 2);
  fieldPlane.position.copy(center);
  const eu = point(u1, 0).sub(point(u0, 0)).normalize(), ev = point(0, w1).sub(point(0, w0)).normalize();
  fieldPlane.quaternion.setFromRotationMatrix(new THREE.Matrix4().makeBasis(eu, ev, new THREE.Vector3().crossVectors(eu, ev)));
  fieldPlane.scale.set(u1 - u0, w1 - w0, 1);
  fieldPlane.visible = true;
  // Arrows: length ∝ force, the longest a grid cell.
  const m = f.arrows, cell = (u1 - u0) / (m - 1);
  let fmax = 1e-9;
  f.force.forEach(([fu, fv]) => { fmax = Math.max(fmax, Math.hypot(fu, fv)); });
  const pts = [];
  for (let r = 0; r < m; ++r) for (let c = 0; c < m; ++c) {
    const [fu, fv] = f.force[r * m + c];
    const u = u0 + c * (u1 - u0) / (m - 1), w = w0 + r * (w1 - w0) / (m - 1);
    const s = 0.9 * cell / fmax;
    const p0 = point(u, w), p1 = point(u + s * fu, w + s * fv);
    pts.push(p0, p1);
    const d = new THREE.Vector3().subVectors(p1, p0), side = new THREE.Vector3().crossVectors(d, new THREE.Vector3().crossVectors(eu, ev)).multiplyScalar(0.25);
    pts.push(p1, p1.clone().addScaledVector(d, -0.3).add(side), p1, p1.clone().addScaledVector(d, -0.3).sub(side));
  }
  arrows.geometry.dispose();
  arrows.geometry = new THREE.BufferGeometry().setFromPoints(pts);
  arrows.visible = true;
}

// ---------- panel ----------
const $ = (id) => document.getElementById(id);
const fmt = (a, d = 3) => Array.isArray(a) ? '[' + a.map((x) => x.toFixed(d)).join(', ') + ']' : (typeof a === 'number' ? a.toFixed(d) : String(a));
function showPanel(s) {
  $('phase').textContent = s.phase + (s.busy ? ' (' + s.busy + '…)' : '');
  $('busy').hidden = !s.busy; $('busy').textContent = s.busy ? s.busy + '… the simulation waits' : '';
  const mine = !s.controller || s.controller === clientId;
  $('readonly').hidden = mine;
  $('readonly').textContent = mine ? '' : 'another tab or client (' + s.controller + ') has control: this tab watches read-only';
  const rows = viewSummary ? viewPanelRows(s, fmt, viewSummary) : [
    ['t', fmt(s.t, 2) + ' s'], ['real-time factor', fmt(s.real_time_factor, 2) + ' (speed ' + s.speed + ')'],
    ['missed deadlines', s.missed_deadlines], ['database', s.n_data + ' points, ' + s.demonstrations + ' demo(s)' +
      (s.phase === 'demonstrate' ? ', recording ' + s.demonstration_samples : '')],
    ['round', s.rounds], ['TCP', fmt(s.tcp)], ['Δx', fmt(s.attractor_distance)],
    ['K (N/m)', fmt(s.stiffness, 0)], ['variance', s.has_learner ? (s.variance / s.prior_variance * 100).toFixed(0) + ' % of prior' : '–'],
    ['stabilising f', fmt(s.stabilizing_force, 2) + ' N'], ['hand force', fmt(s.hand_force, 1) + ' N'],
    ['teleop u', fmt(s.teleop, 2) + (s.feedback ? ' (feedback)' : '')], ['last input', s.last_input || '–'],
    ['drawing', lightDrawing ? 'light (software renderer; ?draw=full)' : 'full'],
  ];
  $('numbers').innerHTML = rows.map(([k, v]) => `<tr><td>${k}</td><td>${v}</td></tr>`).join('');
  $('variance-bar').style.width = (s.has_learner ? Math.min(100, 100 * s.variance / s.prior_variance) : 0) + '%';
  $('notice').textContent = s.notice || '';
}
function showError(message) {
  probe.errors.push(message);
  $('error').textContent = message;
  clearTimeout(showError.timer);
  showError.timer = setTimeout(() => { $('error').textContent = ''; }, 5000);
}

// ---------- API ----------
async function post(route, body) {
  try {
    const r = await fetch(withToken(route), { method: 'POST', body: JSON.stringify(body),
      headers: { 'Content-Type': 'application/json', 'X-Ilosa-Client': clientId } });
    const reply = await r.json();
    if (!r.ok) showError(reply.error || ('HTTP ' + r.status));
    return reply;
  } catch (e) { showError('the session does not answer: ' + e); return null; }
}
// Inputs go one request at a time, newest first: concurrent requests could arrive out of order
// (a released key's zero before the last ramp step), so a later value waits for the one in
// flight and replaces any older one still waiting.
const inputQueue = { inFlight: false, pending: null };
function sendInput(body) {
  inputQueue.pending = Object.assign(inputQueue.pending || {}, body);
  if (inputQueue.inFlight) return;
  const next = inputQueue.pending;
  inputQueue.pending = null;
  inputQueue.inFlight = true;
  post('/api/input', next).finally(() => {
    inputQueue.inFlight = false;
    if (inputQueue.pending) sendInput({});
  });
}
const command = (name) => post('/api/command', name === 'save' ? { command: 'save', path: $('save-path').value } : { command: name });
document.querySelectorAll('#buttons button').forEach((b) => b.addEventListener('click', () => command(b.dataset.command)));

// ---------- state stream ----------
function applyFrame(s) {
  probe.state = s; probe.frames++; needsRender = true;
  drawArm(s.links, s.gripper);
  (s.bodies || []).forEach((p, i) => sceneBodies[i] && setPose(sceneBodies[i], p));
  const tcp = v3(s.tcp), tq = s.links[7];
  handShapes.forEach((m) => {
    const q = new THREE.Quaternion(tq[4], tq[5], tq[6], tq[3]), l = m.userData.local;
    m.position.copy(v3(l).applyQuaternion(q).add(tcp));
    m.quaternion.copy(q).multiply(new THREE.Quaternion(l[4], l[5], l[6], l[3]));
  });
  // A new trail for each demonstration and run, so that it shows this motion only.
  // (A recorded run: for each episode; and anew after a jump of the slider.)
  const motion = viewSummary ? s.phase + s.episode : s.phase;
  const jumped = viewSummary && probe.state && lastRow !== null && Math.abs(s.row - lastRow) > 50;
  if ((motion !== lastPhase && (viewSummary || s.phase === 'demonstrate' || s.phase === 'run')) || jumped) trailCount = 0;
  lastPhase = motion;
  lastRow = viewSummary ? s.row : null;
  const pos = trailGeometry.attributes.position;
  if (trailCount === 0 || tcp.distanceTo(new THREE.Vector3().fromBufferAttribute(pos, (trailCount - 1) % TRAIL)) > 0.002) {
    if (trailCount >= TRAIL) { pos.array.copyWithin(0, 3); trailCount = TRAIL - 1; }
    pos.setXYZ(trailCount++, tcp.x, tcp.y, tcp.z);
    pos.needsUpdate = true; trailGeometry.setDrawRange(0, trailCount);
  }
  attractor.position.copy(v3(s.attractor));
  attractorLineGeometry.setFromPoints([tcp, v3(s.attractor)]);
  // Radii ∝ stiffness: 10 cm at the learner's highest stiffness (2000 N/m).
  const r = s.stiffness.map((k) => Math.max(0.004, 0.1 * k / 2000));
  ellipsoid.position.copy(tcp); ellipsoid.scale.set(r[0], r[1], r[2]);
  ellipsoidWire.position.copy(tcp); ellipsoidWire.scale.set(r[0], r[1], r[2]);
  handle.visible = s.phase === 'demonstrate';
  if (!dragging) handle.position.copy(tcp);
  showPanel(s);
  if (probe.pendingKey && s.teleop.some((u, i) => Math.sign(u) === probe.pendingKey.sign[i] && probe.pendingKey.sign[i] !== 0)) {
    probe.keyLatenciesMs.push(performance.now() - probe.pendingKey.t);
    probe.pendingKey = null;
  }
}
function connect() {
  const source = new EventSource(withToken('/api/stream'));
  source.onmessage = (e) => {
    const t0 = performance.now();
    applyFrame(JSON.parse(e.data));
    keepLast(probe.frameMs, performance.now() - t0);
  };
  source.onerror = () => { $('phase').textContent = 'disconnected'; };
}

// ---------- kinesthetic drag ----------
const raycaster = new THREE.Raycaster(), mouse = new THREE.Vector2();
let dragging = false, dragPlane = null, lastY = 0, handTimer = null;
function mouseRay(e) {
  const rect = renderer.domElement.getBoundingClientRect();
  mouse.set(((e.clientX - rect.left) / rect.width) * 2 - 1, -((e.clientY - rect.top) / rect.height) * 2 + 1);
  raycaster.setFromCamera(mouse, camera);
}
function sendHand() {
  if (!probe.state) return;
  const f = dragging ? draggedHandForce(handle.position.toArray(), probe.state.tcp, probe.state.tcp_velocity) : [0, 0, 0];
  sendInput({ hand_force: f });
  spring.visible = dragging;
  springGeometry.setFromPoints([handle.position.clone(), v3(probe.state.tcp)]);
}
renderer.domElement.addEventListener('pointerdown', (e) => {
  if (e.button !== 0 || !handle.visible) return;
  mouseRay(e);
  // The handle is grabbed within 1.5 of its radius (the drawn matrices may be a frame old).
  if (raycaster.ray.distanceToPoint(handle.position) > 0.045) return;
  dragging = true; lastY = e.clientY;
  const normal = camera.getWorldDirection(new THREE.Vector3());
  dragPlane = new THREE.Plane().setFromNormalAndCoplanarPoint(normal, handle.position);
  renderer.domElement.setPointerCapture(e.pointerId);
  handTimer = setInterval(sendHand, 20);
});
renderer.domElement.addEventListener('pointermove', (e) => {
  if (!dragging) return;
  if (e.shiftKey) {  // depth: along the view direction
    const normal = camera.getWorldDirection(new THREE.Vector3());
    handle.position.addScaledVector(normal, (lastY - e.clientY) * 0.002);
    dragPlane.setFromNormalAndCoplanarPoint(normal, handle.position);
  } else {
    mouseRay(e);
    const hit = new THREE.Vector3();
    if (raycaster.ray.intersectPlane(dragPlane, hit)) handle.position.copy(hit);
  }
  lastY = e.clientY;
});
const endDrag = () => { if (!dragging) return; dragging = false; clearInterval(handTimer); sendHand(); };
renderer.domElement.addEventListener('pointerup', endDrag);
renderer.domElement.addEventListener('pointercancel', endDrag);

// ---------- keyboard ----------
const ramp = new KeyRamp();
let lastSent = [0, 0, 0];
setInterval(() => {
  const u = ramp.value(performance.now() / 1000);
  if (u.some((x, i) => x !== lastSent[i])) { lastSent = u; sendInput({ teleop: u }); }
}, 20);
window.addEventListener('keydown', (e) => {
  if (viewSummary || e.target.tagName === 'INPUT') return;
  const key = e.key.toLowerCase();
  if (TELEOP_KEYS[key]) {
    e.preventDefault();
    if (!e.repeat) {
      ramp.press(key, performance.now() / 1000);
      probe.pendingKey = { t: performance.now(), sign: TELEOP_KEYS[key] };
      const u = ramp.value(performance.now() / 1000);  // at once, not at the next interval
      lastSent = u; sendInput({ teleop: u });
    }
    return;
  }
  const name = COMMAND_KEYS[e.key] || COMMAND_KEYS[key];
  if (name && !e.repeat) { e.preventDefault(); command(name); }
});
window.addEventListener('keyup', (e) => ramp.release(e.key.toLowerCase()));
window.addEventListener('blur', () => ramp.releaseAll());

// ---------- field refresh and rendering ----------
let fieldBusy = false;
setInterval(async () => {
  if (fieldBusy || !probe.state || !probe.state.has_learner) { if (probe.state && !probe.state.has_learner) drawField(null); return; }
  fieldBusy = true;
  const route = viewSummary ? '/api/field?row=' + probe.state.row : '/api/field';
  try { const r = await fetch(withToken(route)); if (r.ok) drawField(await r.json()); } catch (e) { /* next time */ }
  fieldBusy = false;
}, 250);

// Screen coordinates (CSS pixels of the page) of a world point, for tests.
probe.project = (p) => {
  const v = new THREE.Vector3(p[0], p[1], p[2]).project(camera), rect = renderer.domElement.getBoundingClientRect();
  return [rect.left + (v.x + 1) / 2 * rect.width, rect.top + (1 - v.y) / 2 * rect.height];
};

// The colour [r, g, b] drawn at CSS pixel (x, y) of the page's view, for tests.
probe.pixel = (x, y) => {
  const rect = renderer.domElement.getBoundingClientRect(), c = document.createElement('canvas');
  c.width = 1; c.height = 1;
  const ctx = c.getContext('2d');
  ctx.drawImage(renderer.domElement, x - rect.left, y - rect.top, 1, 1, 0, 0, 1, 1);
  return Array.from(ctx.getImageData(0, 0, 1, 1).data.slice(0, 3));
};

// Drawn only when something changed (a frame, the field, the camera): software rendering in a
// busy machine's browser must not starve the page's handling of the stream and the keys.
let needsRender = true;
orbit.addEventListener('change', () => { needsRender = true; });
let lastRender = 0;
function animate(now) {
  requestAnimationFrame(animate);
  if ((!needsRender && !dragging) || now - lastRender < minFrameIntervalMs) return;
  lastRender = now;
  needsRender = false;
  if (dragging && probe.state) springGeometry.setFromPoints([handle.position.clone(), v3(probe.state.tcp)]);
  const t0 = performance.now();
  renderer.render(scene, camera);
  keepLast(probe.renderMs, performance.now() - t0);
}

fetch(withToken('/api/scene')).then((r) => r.json()).then((s) => {
  buildScene(s);
  if (s.view) {
    viewSummary = s.view;
    startPlayback(s.view, { applyFrame, withToken, probe, $ });
  } else {
    connect();
  }
  animate();
});
