// The page: one WebSocket to the server (`/ws`), the 3-D view, the cockpit displays, the fault
// monitoring display, the fault control panel (Fig. 4) and the pilot's controls.
//
// `window.__ftc` is the test hook the browser test reads: the last state, the surface colours
// the 3-D view shows, the stereo mode, and counters.

import { AircraftView, surfaceClass } from './scene.js';
import { drawPfd, drawHsi, drawEicas, updateFaultTable, updateSensorTable } from './displays.js';
import { PilotControls } from './controls.js';

const $ = (id) => document.getElementById(id);
const token = new URLSearchParams(location.search).get('token');

let layout = null;
let state = null;
let view = null;
let socket = null;
let nextId = 1;
let lastReply = null;
const counters = { states: 0, pilotSent: 0, replies: 0 };
const pending = new Map();

function send(message, describe) {
  if (!socket || socket.readyState !== WebSocket.OPEN) {
    $('f-reply').textContent = 'not connected';
    return;
  }
  const id = nextId++;
  if (describe) pending.set(id, describe);
  socket.send(JSON.stringify({ ...message, id }));
}

function connect() {
  const scheme = location.protocol === 'https:' ? 'wss' : 'ws';
  const query = token ? `?token=${encodeURIComponent(token)}` : '';
  socket = new WebSocket(`${scheme}://${location.host}/ws${query}`);
  socket.onopen = () => { $('link').textContent = 'connected'; $('link').className = 'good'; };
  socket.onclose = () => {
    $('link').textContent = 'disconnected';
    $('link').className = 'bad';
    setTimeout(connect, 1000);
  };
  socket.onmessage = (event) => {
    let m;
    try { m = JSON.parse(event.data); } catch { return; }
    if (m.type === 'layout') {
      layout = m;
      setup();
    } else if (m.type === 'state') {
      state = m;
      counters.states += 1;
      pilot.adopt(m.pilot);
    } else if (m.type === 'reply') {
      counters.replies += 1;
      lastReply = m;
      const what = pending.get(m.id);
      pending.delete(m.id);
      if (what || !m.ok) $('f-reply').textContent = m.ok ? `${what}: done` : `refused: ${m.error}`;
    }
  };
}

function setup() {
  if (!view) {
    view = new AircraftView($('view3d'), layout);
    view.renderer.setAnimationLoop(frame);
    if (view.xrButton) {
      view.xrButton.style.position = 'static';
      $('xr').appendChild(view.xrButton);
    }
  }
  const select = $('f-input');
  select.innerHTML = '';
  for (const inp of layout.inputs) select.add(new Option(inp.name, inp.name));
  select.value = 'aileron_inner_left';
}

function faultMessage() {
  const type = $('f-type').value;
  const num = (id) => parseFloat($(id).value);
  const rad = (deg) => deg * Math.PI / 180;
  let fault;
  switch (type) {
    case 'stuck': {
      const p = $('f-position').value.trim();
      fault = p === '' ? { kind: 'stuck_current' } : { kind: 'stuck_at', position: rad(parseFloat(p)) };
      break;
    }
    case 'runaway': fault = { kind: 'runaway', rate: rad(num('f-rate')) }; break;
    case 'oscillatory':
      fault = { kind: 'oscillatory', mode: 'liquid', amplitude: rad(num('f-amplitude')), frequency_hz: num('f-frequency') };
      break;
    case 'loss_of_efficiency': fault = { kind: 'loss_of_efficiency', factor: num('f-factor') }; break;
    default: fault = { kind: type };
  }
  return { type: 'inject_fault', input: $('f-input').value, fault };
}

function showParameters() {
  const type = $('f-type').value;
  document.querySelectorAll('#panel label[data-for]').forEach((l) => {
    l.style.display = l.dataset.for === type ? '' : 'none';
  });
}

const pilot = new PilotControls({
  onPilot: (p) => { counters.pilotSent += 1; send({ type: 'pilot', ...p }); },
  onAutopilot: () => toggleAutopilot(),
  onPause: () => togglePause(),
});

function autopilotEngaged() {
  return state && (state.modes.heading_hold_deg !== null || state.modes.altitude_hold_m !== null);
}
function toggleAutopilot() {
  const engage = !autopilotEngaged();
  send({ type: 'autopilot', engage }, engage ? 'autopilot engage' : 'autopilot disengage');
}
function togglePause() {
  send({ type: state && state.paused ? 'resume' : 'pause' }, 'pause/resume');
}

$('f-type').addEventListener('change', showParameters);
$('f-activate').addEventListener('click', () => send(faultMessage(), `inject ${$('f-input').value}`));
$('f-deactivate').addEventListener('click', () =>
  send({ type: 'clear_fault', input: $('f-input').value }, `clear ${$('f-input').value}`));
$('stereo').addEventListener('change', (e) => view && view.setStereo(e.target.value));
$('camera').addEventListener('change', (e) => view && view.setCamera(e.target.value));
$('flex').addEventListener('change', (e) => { if (view) view.flexGain = parseFloat(e.target.value); });
$('pause').addEventListener('click', togglePause);
$('autopilot').addEventListener('click', toggleAutopilot);
showParameters();

let last = performance.now();
let drawn = null;
function frame(now) {
  const dt = Math.min(0.1, (now - last) / 1000);
  last = now;
  pilot.tick(dt);
  if (view && state) {
    if (drawn !== state) {
      view.update(state);
      drawPfd($('pfd'), state);
      drawHsi($('hsi'), state);
      drawEicas($('eicas'), state, layout);
      updateFaultTable($('fault-table'), state, layout);
      updateSensorTable($('sensor-table'), state);
      $('clock').textContent = `t = ${state.t_s.toFixed(2)} s${state.paused ? ' (paused)' : ''}`;
      $('pause').textContent = state.paused ? 'resume' : 'pause';
      $('autopilot').textContent = autopilotEngaged() ? 'A/P disengage' : 'A/P engage';
      drawn = state;
    }
    view.render();
  }
  // Once the 3-D view exists its renderer drives the loop (through the XR session's frames
  // while one is presenting).
  if (!view) requestAnimationFrame(frame);
}
requestAnimationFrame(frame);

window.__ftc = {
  get state() { return state; },
  get layout() { return layout; },
  get lastReply() { return lastReply; },
  counters,
  frames: () => (view ? view.frames : 0),
  surfaceColour: (name) => (view ? view.surfaceColour(name) : null),
  surfaceColourClass: (name) => (view ? view.surfaceColourClass(name) : null),
  expectedClass: (name) => {
    const i = layout ? layout.inputs.findIndex((x) => x.name === name) : -1;
    return state && i >= 0 ? surfaceClass(state.inputs[i]) : null;
  },
  setStereo: (mode) => { $('stereo').value = mode; view.setStereo(mode); },
  setCamera: (mode) => { $('camera').value = mode; view.setCamera(mode); },
  // The 3-D canvas position of a surface's centre, for reading its pixel.
  surfaceScreenPoint: (name) => view.surfaceScreenPoint(name),
};

connect();
