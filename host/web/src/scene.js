// The 3-D view (source document Fig. 5): a 747-class aircraft built from primitives with its
// 20 control surfaces on their hinge lines, wings that bend and twist with the elastic modes,
// sky, horizon and ground; chase, cockpit and free cameras; mono, side-by-side, red-cyan
// anaglyph and WebXR output.
//
// Axes: the aircraft is built in body axes X forward, Y right, Z up (metres, origin at the
// centre of gravity) and mapped to three.js as (Y, Z, -X), so north is -z, east +x, up +y.

import * as THREE from 'three';
import { StereoEffect } from 'three/examples/jsm/effects/StereoEffect.js';
import { AnaglyphEffect } from 'three/examples/jsm/effects/AnaglyphEffect.js';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';
import { VRButton } from 'three/examples/jsm/webxr/VRButton.js';

const EARTH_RADIUS_M = 6371000;
const HALF_SPAN_M = 29.8;
const GROUND_TILE_M = 2000;

// Colours of a surface by what the simulation and the FCC know about it.
export const SURFACE_COLOURS = {
  healthy: 0xc9ced4,
  fault: 0xff1a1a, // faulty (acting in the simulation) or excluded by the FCC
  compensated: 0xffa000, // identified, compensated in the feed-forward path
  recovering: 0x2f8cff, // fault gone, awaiting t_norm or being re-admitted
};

/// The colour class of one input from its snapshot view.
export function surfaceClass(view) {
  if (view.stage === 'compensated') return 'compensated';
  if (view.stage === 'excluded' || view.injected ||
      view.fdd === 'detected' || view.fdd === 'isolated' || view.fdd === 'identified') return 'fault';
  if (view.stage === 'awaiting_normal' || view.stage === 'readmitting' || view.fdd === 'cleared') {
    return 'recovering';
  }
  return 'healthy';
}

const v3 = (X, Y, Z) => new THREE.Vector3(Y, Z, -X);

// Wing planform: leading edge and chord along the span (body axes).
function wingAt(Y) {
  const s = (Math.abs(Y) - 3.2) / (HALF_SPAN_M - 3.2);
  return { le: 8 - 20.4 * s, chord: 14 - 10 * s, thick: 1.0 - 0.7 * s };
}
function tailAt(Y) {
  const s = (Math.abs(Y) - 1.5) / (11 - 1.5);
  return { le: -25 - 7 * s, chord: 7 - 4.5 * s, thick: 0.5 - 0.3 * s };
}

// A slab from y0 to y1 between chord fractions c0 and c1 of a planform, as one geometry with
// `n` spanwise stations (so a flexing wing bends smoothly).
function slab(planform, y0, y1, c0, c1, n, z0 = 0) {
  const pos = [];
  const idx = [];
  for (let i = 0; i <= n; i++) {
    const Y = y0 + (y1 - y0) * i / n;
    const p = planform(Y);
    const xa = p.le - c0 * p.chord;
    const xb = p.le - c1 * p.chord;
    const t = p.thick * 0.5;
    for (const [X, Z] of [[xa, t * 0.8], [xb, t * 0.3], [xb, -t * 0.3], [xa, -t * 0.8]]) {
      const q = v3(X, Y, Z + z0);
      pos.push(q.x, q.y, q.z);
    }
  }
  for (let i = 0; i < n; i++) {
    for (let k = 0; k < 4; k++) {
      const a = 4 * i + k, b = 4 * i + (k + 1) % 4, c = a + 4, d = b + 4;
      idx.push(a, c, b, b, c, d);
    }
  }
  idx.push(0, 1, 2, 0, 2, 3);
  const e = 4 * n;
  idx.push(e, e + 2, e + 1, e, e + 3, e + 2);
  const g = new THREE.BufferGeometry();
  g.setAttribute('position', new THREE.Float32BufferAttribute(pos, 3));
  g.setIndex(idx);
  g.computeVertexNormals();
  return g;
}

// A control surface: a slab whose hinge is its leading edge, on a pivot that rotates about the
// hinge line. `sign` maps the project's positive deflection to a rotation about the axis.
function controlSurface(planform, y0, y1, c0, c1, axisSign, sign) {
  const pa = planform(y0), pb = planform(y1);
  const ha = v3(pa.le - c0 * pa.chord, y0, 0);
  const hb = v3(pb.le - c0 * pb.chord, y1, 0);
  const geometry = slab(planform, y0, y1, c0, c1, 2);
  geometry.translate(-ha.x, -ha.y, -ha.z);
  const material = new THREE.MeshLambertMaterial({ color: SURFACE_COLOURS.healthy });
  const mesh = new THREE.Mesh(geometry, material);
  const pivot = new THREE.Group();
  pivot.position.copy(ha);
  pivot.add(mesh);
  const axis = hb.clone().sub(ha).normalize().multiplyScalar(axisSign);
  return { pivot, mesh, material, axis, sign, midY: 0.5 * (y0 + y1), base: ha.clone() };
}

// Bending and twist of the wing at span station Y from the elastic modes η (plant order:
// symmetric bending, antisymmetric bending (tip displacements, m), torsion (tip twist, rad),
// fuselage bending).
function flexAt(Y, eta, gain) {
  const r = Math.min(Math.abs(Y) / HALF_SPAN_M, 1);
  const side = Math.sign(Y);
  return {
    dz: gain * (eta[0] + side * eta[1]) * r * r,
    slope: gain * (eta[0] + side * eta[1]) * 2 * r / HALF_SPAN_M * side,
    twist: gain * eta[2] * r,
  };
}

function skyDome() {
  const geometry = new THREE.SphereGeometry(300000, 32, 16);
  const colours = [];
  const p = geometry.attributes.position;
  const top = new THREE.Color(0x1b5fbf), horizon = new THREE.Color(0xbcd8f0);
  for (let i = 0; i < p.count; i++) {
    const h = Math.max(0, p.getY(i) / 300000);
    const c = horizon.clone().lerp(top, Math.pow(h, 0.5));
    colours.push(c.r, c.g, c.b);
  }
  geometry.setAttribute('color', new THREE.Float32BufferAttribute(colours, 3));
  const material = new THREE.MeshBasicMaterial({ vertexColors: true, side: THREE.BackSide, fog: false, depthWrite: false });
  return new THREE.Mesh(geometry, material);
}

function groundTexture() {
  const canvas = document.createElement('canvas');
  canvas.width = canvas.height = 256;
  const g = canvas.getContext('2d');
  g.fillStyle = '#5d7a3a';
  g.fillRect(0, 0, 256, 256);
  g.fillStyle = '#6f8c45';
  g.fillRect(0, 0, 128, 128);
  g.fillRect(128, 128, 128, 128);
  g.strokeStyle = '#3f5526';
  g.lineWidth = 4;
  g.strokeRect(0, 0, 256, 256);
  const t = new THREE.CanvasTexture(canvas);
  t.wrapS = t.wrapT = THREE.RepeatWrapping;
  t.colorSpace = THREE.SRGBColorSpace;
  return t;
}

export class AircraftView {
  constructor(canvas, layout) {
    this.canvas = canvas;
    this.renderer = new THREE.WebGLRenderer({ canvas, antialias: true, preserveDrawingBuffer: true, logarithmicDepthBuffer: true });
    this.renderer.setPixelRatio(Math.min(window.devicePixelRatio || 1, 2));
    this.scene = new THREE.Scene();
    this.scene.fog = new THREE.Fog(0xbcd8f0, 20000, 140000);
    this.scene.add(skyDome());
    this.scene.add(new THREE.HemisphereLight(0xdde8ff, 0x4a5a30, 1.6));
    const sun = new THREE.DirectionalLight(0xffffff, 2.0);
    sun.position.set(0.4, 1, 0.3);
    this.scene.add(sun);

    const tex = groundTexture();
    tex.repeat.set(400000 / GROUND_TILE_M, 400000 / GROUND_TILE_M);
    this.ground = new THREE.Mesh(new THREE.PlaneGeometry(400000, 400000),
      new THREE.MeshLambertMaterial({ map: tex }));
    this.ground.rotation.x = -Math.PI / 2;
    this.scene.add(this.ground);

    this.aircraft = new THREE.Group();
    this.aircraft.rotation.order = 'YXZ';
    this.scene.add(this.aircraft);
    this.buildAircraft(layout);

    this.camera = new THREE.PerspectiveCamera(55, 1, 0.5, 400000);
    this.cockpitCamera = new THREE.PerspectiveCamera(60, 1, 0.3, 400000);
    this.cockpitCamera.position.copy(v3(30, 0, 2.6));
    this.aircraft.add(this.cockpitCamera);
    this.freeCamera = new THREE.PerspectiveCamera(55, 1, 0.5, 400000);
    this.freeCamera.position.set(60, 30, 60);
    this.orbit = new OrbitControls(this.freeCamera, canvas);
    this.orbit.enabled = false;

    this.stereo = new StereoEffect(this.renderer);
    this.anaglyph = new AnaglyphEffect(this.renderer, 512, 512);
    this.mode = 'mono';
    this.cameraMode = 'chase';
    this.flexGain = 1;
    this.frames = 0;
    this.origin = null;
    this.xrButton = null;
    if (navigator.xr) {
      this.renderer.xr.enabled = true;
      this.xrButton = VRButton.createButton(this.renderer);
    }
    this.resize();
    window.addEventListener('resize', () => this.resize());
  }

  buildAircraft(layout) {
    const skin = new THREE.MeshLambertMaterial({ color: 0xf4f4f4 });
    const wingSkin = new THREE.MeshLambertMaterial({ color: 0xaab2ba });
    const add = (mesh) => { this.aircraft.add(mesh); return mesh; };

    // Fuselage along the body X axis, with the 747's upper deck hump.
    const body = new THREE.CylinderGeometry(3.25, 3.25, 56, 24, 1, true);
    body.rotateX(Math.PI / 2);
    add(new THREE.Mesh(body, skin)).position.copy(v3(2, 0, 0));
    const nose = new THREE.SphereGeometry(3.25, 24, 12, 0, Math.PI * 2, 0, Math.PI / 2);
    nose.rotateX(-Math.PI / 2);
    nose.scale(1, 1, 2.2);
    add(new THREE.Mesh(nose, skin)).position.copy(v3(30, 0, 0));
    const tail = new THREE.ConeGeometry(3.25, 12, 24, 1, true);
    tail.rotateX(Math.PI / 2);
    add(new THREE.Mesh(tail, skin)).position.copy(v3(-32, 0, 0.6));
    const hump = new THREE.CapsuleGeometry(2.2, 16, 8, 16);
    hump.rotateX(Math.PI / 2);
    add(new THREE.Mesh(hump, skin)).position.copy(v3(20, 0, 2.4));
    const windows = new THREE.Mesh(new THREE.BoxGeometry(2.6, 0.5, 0.6), new THREE.MeshLambertMaterial({ color: 0x1a2430 }));
    add(windows).position.copy(v3(31.5, 0, 3.0));

    // Engines under the wings.
    this.engines = [];
    for (const Y of [-21, -12, 12, 21]) {
      const p = wingAt(Y);
      const nacelle = new THREE.CylinderGeometry(1.35, 1.1, 6.5, 16);
      nacelle.rotateX(Math.PI / 2);
      const material = new THREE.MeshLambertMaterial({ color: 0xdddddd });
      const m = add(new THREE.Mesh(nacelle, material));
      m.position.copy(v3(p.le + 2.0, Y, -2.2));
      this.engines.push({ mesh: m, material, Y, base: m.position.clone() });
    }

    // Wings: the box to 78 % chord, fixed flaps behind it where there is no aileron.
    this.wingParts = [];
    for (const side of [-1, 1]) {
      const g = slab(wingAt, side * 3.2, side * HALF_SPAN_M, 0, 0.78, 16);
      const mesh = add(new THREE.Mesh(g, wingSkin));
      this.wingParts.push({ mesh, base: g.attributes.position.array.slice() });
      for (const [a, b] of [[3.2, 11], [14, 21.5]]) {
        const fg = slab(wingAt, side * a, side * b, 0.78, 1.0, 4);
        const fm = add(new THREE.Mesh(fg, wingSkin));
        this.wingParts.push({ mesh: fm, base: fg.attributes.position.array.slice() });
      }
    }
    const htail = [];
    for (const side of [-1, 1]) htail.push(slab(tailAt, side * 1.5, side * 11, 0, 0.72, 2));
    this.stabilizer = new THREE.Group();
    const stabHinge = v3(-27, 0, 0);
    this.stabilizer.position.copy(stabHinge);
    this.aircraft.add(this.stabilizer);
    const stabMaterial = new THREE.MeshLambertMaterial({ color: SURFACE_COLOURS.healthy });
    for (const g of htail) {
      g.translate(-stabHinge.x, -stabHinge.y, -stabHinge.z);
      this.stabilizer.add(new THREE.Mesh(g, stabMaterial));
    }
    const finPlan = (Y) => { const s = Y / 19; return { le: -22 - 11 * s, chord: 11 - 7 * s, thick: 0.7 - 0.4 * s }; };
    const fin = slab(finPlan, 2.5, 19, 0, 0.7, 2);
    fin.rotateZ(Math.PI / 2); // span up: the slab's Y (three x) becomes three y
    add(new THREE.Mesh(fin, wingSkin));

    // The 20 surfaces, keyed by input name.
    const s = {};
    const wingSurface = (name, y0, y1, c0, c1, kind) => {
      const left = y0 < 0;
      // Axis along the hinge pointing to the right, so a positive rotation is trailing edge
      // down; spoilers deflect up, so their sign is negative.
      const axisSign = left ? -1 : 1;
      const sign = kind === 'spoiler' ? -1 : 1;
      s[name] = controlSurface(wingAt, y0, y1, c0, c1, axisSign, sign);
    };
    for (const [side, lr] of [[-1, 'left'], [1, 'right']]) {
      wingSurface(`aileron_outer_${lr}`, side * 21.5, side * 27.5, 0.78, 1.0, 'aileron');
      wingSurface(`aileron_inner_${lr}`, side * 11, side * 14, 0.78, 1.0, 'aileron');
      const spans = [[4.5, 7.75], [7.75, 11], [14, 15.9], [15.9, 17.8], [17.8, 19.7], [19.7, 21.5]];
      spans.forEach(([a, b], k) => {
        const sp = controlSurface(wingAt, side * a, side * b, 0.62, 0.77, side < 0 ? -1 : 1, -1);
        sp.mesh.position.y += 0.45;
        s[`spoiler_${lr}_${k + 1}`] = sp;
      });
      const el = controlSurface(tailAt, side * 1.5, side * 11, 0.72, 1.0, side < 0 ? -1 : 1, 1);
      el.pivot.position.sub(stabHinge);
      el.base = el.pivot.position.clone();
      this.stabilizer.add(el.pivot);
      s[`elevator_${lr}`] = el;
    }
    for (const [name, v] of Object.entries(s)) {
      if (!name.startsWith('elevator')) this.aircraft.add(v.pivot);
    }
    // Rudder: built like a tail surface lying along three's x, then stood up with the fin
    // (a quarter turn about z). About its hinge a positive angle then moves the trailing edge
    // right, so the project's positive (trailing edge left) is a negative angle.
    const r = controlSurface(finPlan, 2.5, 19, 0.7, 1.0, 1, -1);
    const rudder = new THREE.Group();
    rudder.rotation.z = Math.PI / 2;
    rudder.add(r.pivot);
    this.aircraft.add(rudder);
    s.rudder = r;
    s.stabilizer = { pivot: this.stabilizer, material: stabMaterial, axis: new THREE.Vector3(1, 0, 0), sign: 1, midY: 0, base: stabHinge.clone(), whole: true };
    this.surfaces = s;
    this.layout = layout;
  }

  resize() {
    const w = this.canvas.clientWidth || 640, h = this.canvas.clientHeight || 400;
    this.renderer.setSize(w, h, false);
    this.stereo.setSize(w, h);
    this.anaglyph.setSize(w, h);
    for (const c of [this.camera, this.cockpitCamera, this.freeCamera]) {
      c.aspect = this.mode === 'sbs' ? w / 2 / h : w / h;
      c.updateProjectionMatrix();
    }
  }

  setStereo(mode) {
    this.mode = mode;
    this.resize();
  }

  setCamera(mode) {
    this.cameraMode = mode;
    this.orbit.enabled = mode === 'free';
  }

  activeCamera() {
    return this.cameraMode === 'cockpit' ? this.cockpitCamera
      : this.cameraMode === 'free' ? this.freeCamera : this.camera;
  }

  update(state) {
    if (!state) return;
    const rad = Math.PI / 180;
    const [phi, theta, psi] = state.attitude_deg;
    this.aircraft.rotation.set(theta * rad, -psi * rad, -phi * rad, 'YXZ');

    // The aircraft stays at the origin; the ground moves under it, modulo its tile.
    const lat = state.position.latitude_deg * rad, lon = state.position.longitude_deg * rad;
    if (!this.origin) this.origin = { lat, lon };
    const north = (lat - this.origin.lat) * EARTH_RADIUS_M;
    const east = (lon - this.origin.lon) * EARTH_RADIUS_M * Math.cos(this.origin.lat);
    const mod = (v) => ((v % GROUND_TILE_M) + GROUND_TILE_M) % GROUND_TILE_M;
    this.ground.position.set(-mod(east), -state.position.altitude_m, mod(north));

    const eta = state.eta;
    for (const part of this.wingParts) {
      const p = part.mesh.geometry.attributes.position;
      const b = part.base;
      for (let i = 0; i < p.count; i++) {
        const Y = b[3 * i];
        const f = flexAt(Y, eta, this.flexGain);
        const X = -b[3 * i + 2];
        const chordArm = X - wingAt(Y).le + 0.35 * wingAt(Y).chord; // about the elastic axis
        p.setY(i, b[3 * i + 1] + f.dz + f.twist * chordArm);
      }
      p.needsUpdate = true;
      part.mesh.geometry.computeVertexNormals();
    }

    const q = new THREE.Quaternion();
    state.inputs.forEach((view, i) => {
      const name = this.layout.inputs[i].name;
      const cls = surfaceClass(view);
      const colour = SURFACE_COLOURS[cls];
      const s = this.surfaces[name];
      if (s) {
        s.material.color.setHex(colour);
        s.colourClass = cls;
        s.pivot.quaternion.setFromAxisAngle(s.axis, s.sign * view.position * rad);
        if (name.startsWith('aileron') || name.startsWith('spoiler')) {
          const f = flexAt(s.midY, eta, this.flexGain);
          s.pivot.position.set(s.base.x, s.base.y + f.dz, s.base.z);
          q.setFromAxisAngle(new THREE.Vector3(0, 0, 1), -f.slope);
          s.pivot.quaternion.premultiply(q);
        }
      } else if (name.startsWith('throttle')) {
        const e = this.engines[i - 20];
        if (e) {
          e.material.color.setHex(cls === 'healthy' ? 0xdddddd : colour);
          e.colourClass = cls;
          const f = flexAt(e.Y, eta, this.flexGain);
          e.mesh.position.set(e.base.x, e.base.y + f.dz, e.base.z);
        }
      }
    });

    // Chase camera: behind and above along the heading, level.
    const back = new THREE.Vector3(0, 14, 95).applyAxisAngle(new THREE.Vector3(0, 1, 0), -psi * rad);
    this.camera.position.copy(back);
    this.camera.lookAt(0, 2, 0);
    const sep = this.cameraMode === 'cockpit' ? 0.064 : 0.8;
    this.stereo.setEyeSeparation(sep);
    this.anaglyph.eyeSep = sep;
  }

  render() {
    if (this.cameraMode === 'free') this.orbit.update();
    const camera = this.activeCamera();
    if (this.renderer.xr.enabled && this.renderer.xr.isPresenting) {
      this.renderer.render(this.scene, camera);
    } else if (this.mode === 'sbs') {
      this.stereo.render(this.scene, camera);
    } else if (this.mode === 'anaglyph') {
      this.anaglyph.render(this.scene, camera);
    } else {
      this.renderer.setScissorTest(false);
      this.renderer.setViewport(0, 0, this.canvas.clientWidth, this.canvas.clientHeight);
      this.renderer.render(this.scene, camera);
    }
    this.frames += 1;
  }

  surfaceColour(name) {
    const s = this.surfaces[name];
    if (s) return '#' + s.material.color.getHexString();
    const k = ['throttle_1', 'throttle_2', 'throttle_3', 'throttle_4'].indexOf(name);
    return k >= 0 ? '#' + this.engines[k].material.color.getHexString() : null;
  }

  // Where a surface's centre is on the canvas (CSS pixels), seen by the active camera in mono.
  surfaceScreenPoint(name) {
    const s = this.surfaces[name];
    if (!s) return null;
    const box = new THREE.Box3().setFromObject(s.mesh || s.pivot);
    const c = box.getCenter(new THREE.Vector3()).project(this.activeCamera());
    return { x: (c.x + 1) / 2 * this.canvas.clientWidth, y: (1 - c.y) / 2 * this.canvas.clientHeight };
  }

  surfaceColourClass(name) {
    const s = this.surfaces[name];
    if (s) return s.colourClass || 'healthy';
    const k = ['throttle_1', 'throttle_2', 'throttle_3', 'throttle_4'].indexOf(name);
    return k >= 0 ? this.engines[k].colourClass || 'healthy' : null;
  }
}
