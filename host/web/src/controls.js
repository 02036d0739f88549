// Manual flying: keyboard and Gamepad API input become the pilot's controls (sidestick,
// pedals, throttle levers, speed brake), plus autopilot engage/disengage and pause/resume.
//
// Keys: arrows = sidestick (left/right roll, up push, down pull), Z/X = pedals, R/F = throttle
// levers up/down, B = speed brake in/out, A = autopilot engage/disengage, P = pause/resume.
// Gamepad (standard mapping): left stick = sidestick, right stick x = pedals, d-pad up/down =
// throttle, button 0 = autopilot, button 1 = speed brake.

const STICK_RATE_PER_S = 3; // keys move the stick to full travel in a third of a second
const THROTTLE_STEP = 0.02;
const DEADBAND = 0.08;

export class PilotControls {
  constructor({ onPilot, onAutopilot, onPause }) {
    this.onPilot = onPilot;
    this.onAutopilot = onAutopilot;
    this.onPause = onPause;
    this.keys = new Set();
    this.pilot = null; // set from the first state, so the levers start where the aircraft is
    this.sent = null;
    this.lastSend = 0;
    this.padButtons = [];
    window.addEventListener('keydown', (e) => this.key(e, true));
    window.addEventListener('keyup', (e) => this.key(e, false));
  }

  adopt(statePilot) {
    if (!this.pilot) this.pilot = { ...statePilot, throttle_levers: [...statePilot.throttle_levers] };
  }

  key(e, down) {
    const t = e.target;
    if (t && (t.tagName === 'INPUT' || t.tagName === 'SELECT' || t.tagName === 'TEXTAREA')) return;
    const k = e.key.length === 1 ? e.key.toLowerCase() : e.key;
    const held = ['ArrowLeft', 'ArrowRight', 'ArrowUp', 'ArrowDown', 'z', 'x'];
    if (held.includes(k)) {
      e.preventDefault();
      if (down) this.keys.add(k); else this.keys.delete(k);
      return;
    }
    if (!down || !this.pilot) return;
    if (k === 'r' || k === 'f') {
      const d = k === 'r' ? THROTTLE_STEP : -THROTTLE_STEP;
      this.pilot.throttle_levers = this.pilot.throttle_levers.map((v) => Math.min(1, Math.max(0, v + d)));
    } else if (k === 'b') {
      this.pilot.speed_brake_lever = this.pilot.speed_brake_lever > 0.5 ? 0 : 1;
    } else if (k === 'a' && !e.repeat) {
      this.onAutopilot();
    } else if (k === 'p' && !e.repeat) {
      this.onPause();
    }
  }

  // Called every animation frame with the time step (s).
  tick(dt) {
    if (!this.pilot) return;
    const p = this.pilot;
    const towards = (v, target) => {
      const step = STICK_RATE_PER_S * dt;
      return Math.abs(target - v) <= step ? target : v + Math.sign(target - v) * step;
    };
    const axis = (neg, pos) => (this.keys.has(pos) ? 1 : 0) - (this.keys.has(neg) ? 1 : 0);
    let roll = towards(p.stick_roll, axis('ArrowLeft', 'ArrowRight'));
    let pitch = towards(p.stick_pitch, axis('ArrowUp', 'ArrowDown'));
    let pedals = towards(p.pedals, axis('z', 'x'));
    const pads = navigator.getGamepads ? Array.from(navigator.getGamepads()).filter(Boolean) : [];
    const pad = pads[0];
    if (pad) {
      const dz = (v) => (Math.abs(v) < DEADBAND ? 0 : v);
      if (dz(pad.axes[0] || 0)) roll = dz(pad.axes[0]);
      if (dz(pad.axes[1] || 0)) pitch = dz(pad.axes[1]); // stick forward is negative: push
      if (dz(pad.axes[2] || 0)) pedals = dz(pad.axes[2]);
      const pressed = pad.buttons.map((b) => b.pressed);
      const edge = (i) => pressed[i] && !this.padButtons[i];
      if (pressed[12]) p.throttle_levers = p.throttle_levers.map((v) => Math.min(1, v + THROTTLE_STEP * dt * 10));
      if (pressed[13]) p.throttle_levers = p.throttle_levers.map((v) => Math.max(0, v - THROTTLE_STEP * dt * 10));
      if (edge(0)) this.onAutopilot();
      if (edge(1)) p.speed_brake_lever = p.speed_brake_lever > 0.5 ? 0 : 1;
      this.padButtons = pressed;
    }
    const clamp = (v) => Math.min(1, Math.max(-1, v));
    p.stick_roll = clamp(roll);
    p.stick_pitch = clamp(pitch);
    p.pedals = clamp(pedals);
    const now = performance.now();
    const changed = JSON.stringify(p) !== this.sent;
    // Send at most 30 times a second, and only when something moved.
    if (changed && now - this.lastSend > 1000 / 30) {
      this.sent = JSON.stringify(p);
      this.lastSend = now;
      this.onPilot({ ...p });
    }
  }
}
