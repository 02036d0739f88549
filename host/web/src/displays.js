// Cockpit displays (source document Fig. 6), drawn on 2-D canvases from each state message:
// PFD (attitude, speed and altitude tapes, vertical speed, heading, mode annunciations), HSI,
// EICAS (four engines, surface position synoptic, alerts) and the fault monitoring display
// (each input's monitoring state, θ against J_th, identified fault, reconfiguration stage).

import { surfaceClass, SURFACE_COLOURS } from './scene.js';

const GREEN = '#3dff6e', WHITE = '#f2f2f2', MAGENTA = '#ff5cf0', AMBER = '#ffb000', RED = '#ff3030', CYAN = '#4fe3ff';
const hex = (n) => '#' + n.toString(16).padStart(6, '0');

function setup(canvas) {
  const g = canvas.getContext('2d');
  const w = canvas.width, h = canvas.height;
  g.setTransform(1, 0, 0, 1, 0, 0);
  g.fillStyle = '#000';
  g.fillRect(0, 0, w, h);
  g.font = '12px monospace';
  g.textBaseline = 'middle';
  return { g, w, h };
}

export function drawPfd(canvas, s) {
  const { g, w, h } = setup(canvas);
  const cx = w / 2, cy = h / 2 + 10, r = Math.min(w, h) * 0.32;
  const [roll, pitch, heading] = s.attitude_deg;
  const pxPerDeg = r / 20;
  // Attitude: sky and ground rotated by roll and moved by pitch, clipped to a square.
  g.save();
  g.beginPath();
  g.rect(cx - r, cy - r, 2 * r, 2 * r);
  g.clip();
  g.translate(cx, cy);
  g.rotate(-roll * Math.PI / 180);
  g.translate(0, pitch * pxPerDeg);
  g.fillStyle = '#2a7fd4';
  g.fillRect(-3 * r, -6 * r, 6 * r, 6 * r);
  g.fillStyle = '#8a5a2b';
  g.fillRect(-3 * r, 0, 6 * r, 6 * r);
  g.strokeStyle = WHITE;
  g.fillStyle = WHITE;
  g.lineWidth = 2;
  g.beginPath();
  g.moveTo(-3 * r, 0);
  g.lineTo(3 * r, 0);
  g.stroke();
  g.lineWidth = 1;
  for (let p = -30; p <= 30; p += 5) {
    if (p === 0) continue;
    const y = -p * pxPerDeg, half = p % 10 === 0 ? r * 0.3 : r * 0.15;
    g.beginPath();
    g.moveTo(-half, y);
    g.lineTo(half, y);
    g.stroke();
    if (p % 10 === 0) g.fillText(String(Math.abs(p)), half + 4, y);
  }
  g.restore();
  // Aircraft symbol and roll pointer.
  g.strokeStyle = AMBER;
  g.lineWidth = 4;
  g.beginPath();
  g.moveTo(cx - r * 0.45, cy); g.lineTo(cx - r * 0.15, cy); g.lineTo(cx - r * 0.15, cy + 8);
  g.moveTo(cx + r * 0.45, cy); g.lineTo(cx + r * 0.15, cy); g.lineTo(cx + r * 0.15, cy + 8);
  g.stroke();
  g.fillStyle = AMBER;
  g.fillRect(cx - 3, cy - 3, 6, 6);
  g.save();
  g.translate(cx, cy);
  g.strokeStyle = WHITE;
  g.lineWidth = 1.5;
  for (const a of [-60, -45, -30, -20, -10, 0, 10, 20, 30, 45, 60]) {
    const t = (a - 90) * Math.PI / 180, len = a % 30 === 0 ? 12 : 6;
    g.beginPath();
    g.moveTo(Math.cos(t) * (r + 4), Math.sin(t) * (r + 4));
    g.lineTo(Math.cos(t) * (r + 4 + len), Math.sin(t) * (r + 4 + len));
    g.stroke();
  }
  g.rotate(-roll * Math.PI / 180);
  g.fillStyle = WHITE;
  g.beginPath();
  g.moveTo(0, -r - 2); g.lineTo(-7, -r + 10); g.lineTo(7, -r + 10);
  g.fill();
  g.restore();

  // Speed tape (left) and altitude tape (right).
  const tape = (x, value, step, label, fmt, target) => {
    const tw = 58, th = 2 * r;
    g.fillStyle = '#333';
    g.fillRect(x, cy - r, tw, th);
    g.save();
    g.beginPath();
    g.rect(x, cy - r, tw, th);
    g.clip();
    g.strokeStyle = WHITE;
    g.fillStyle = WHITE;
    const px = th / (8 * step);
    const first = Math.floor((value - 4 * step) / step) * step;
    for (let v = first; v <= value + 4 * step; v += step) {
      const y = cy - (v - value) * px;
      g.beginPath(); g.moveTo(x + tw - 8, y); g.lineTo(x + tw, y); g.stroke();
      g.fillText(fmt(v), x + 4, y);
    }
    if (target !== null && target !== undefined) {
      const y = cy - (target - value) * px;
      g.fillStyle = MAGENTA;
      g.fillRect(x + tw - 10, Math.max(cy - r, Math.min(cy + r, y)) - 4, 10, 8);
    }
    g.restore();
    g.fillStyle = '#000';
    g.fillRect(x, cy - 11, tw, 22);
    g.strokeStyle = WHITE;
    g.strokeRect(x, cy - 11, tw, 22);
    g.fillStyle = WHITE;
    g.font = 'bold 14px monospace';
    g.fillText(fmt(value), x + 4, cy);
    g.font = '12px monospace';
    g.fillStyle = CYAN;
    g.fillText(label, x + 4, cy - r - 10);
  };
  const ft = s.position.altitude_m / 0.3048;
  tape(cx - r - 70, s.calibrated_airspeed_kt, 10, 'KT', (v) => v.toFixed(0), s.modes.airspeed_hold_kt);
  tape(cx + r + 12, ft, 100, 'FT', (v) => v.toFixed(0),
    s.modes.altitude_hold_m === null ? null : s.modes.altitude_hold_m / 0.3048);
  // Vertical speed (ft/min).
  const fpm = s.vertical_speed_m_s * 196.85;
  const vx = cx + r + 78;
  g.fillStyle = '#333';
  g.fillRect(vx, cy - r * 0.8, 18, r * 1.6);
  const vy = cy - Math.max(-1, Math.min(1, fpm / 4000)) * r * 0.8;
  g.strokeStyle = WHITE;
  g.lineWidth = 2;
  g.beginPath(); g.moveTo(vx, cy); g.lineTo(vx + 18, vy); g.stroke();
  g.fillStyle = WHITE;
  g.fillText(fpm.toFixed(0), vx - 6, cy + r * 0.8 + 12);
  // Heading strip (bottom).
  g.fillStyle = '#333';
  g.fillRect(cx - r, h - 28, 2 * r, 24);
  g.save();
  g.beginPath(); g.rect(cx - r, h - 28, 2 * r, 24); g.clip();
  g.fillStyle = WHITE;
  g.strokeStyle = WHITE;
  for (let d = Math.floor(heading / 10) * 10 - 40; d <= heading + 40; d += 10) {
    const x = cx + (d - heading) * (r / 40);
    g.beginPath(); g.moveTo(x, h - 28); g.lineTo(x, h - 20); g.stroke();
    g.fillText(String(((d % 360) + 360) % 360 / 10 | 0).padStart(2, '0'), x - 7, h - 12);
  }
  g.restore();
  g.strokeStyle = AMBER;
  g.beginPath(); g.moveTo(cx, h - 30); g.lineTo(cx, h - 4); g.stroke();
  // Flight mode annunciations (top): thrust | lateral | longitudinal.
  const fma = [
    s.modes.airspeed_hold_kt !== null ? `SPD ${s.modes.airspeed_hold_kt.toFixed(0)}` : 'THR MAN',
    s.modes.heading_hold_deg !== null ? `HDG ${((s.modes.heading_hold_deg % 360 + 360) % 360).toFixed(0)}` : 'ROLL CWS',
    s.modes.altitude_hold_m !== null ? 'ALT HOLD' : 'PITCH CWS',
  ];
  g.font = 'bold 13px monospace';
  fma.forEach((t, k) => {
    const x = 10 + k * (w - 20) / 3;
    g.strokeStyle = '#666';
    g.strokeRect(x, 4, (w - 20) / 3 - 6, 22);
    g.fillStyle = GREEN;
    g.fillText(t, x + 6, 15);
  });
  const ap = s.modes.heading_hold_deg !== null || s.modes.altitude_hold_m !== null;
  g.fillStyle = ap ? GREEN : '#777';
  g.fillText(ap ? 'A/P' : 'A/P OFF', w - 72, 40);
  if (s.paused) { g.fillStyle = AMBER; g.fillText('PAUSED', 10, 40); }
  if (s.degraded) { g.fillStyle = RED; g.fillText('FCC DEGRADED', 10, 56); }
}

export function drawHsi(canvas, s) {
  const { g, w, h } = setup(canvas);
  const cx = w / 2, cy = h / 2 + 6, r = Math.min(w, h) * 0.4;
  const heading = s.attitude_deg[2];
  g.save();
  g.translate(cx, cy);
  g.rotate(-heading * Math.PI / 180);
  g.strokeStyle = WHITE;
  g.fillStyle = WHITE;
  g.font = 'bold 13px monospace';
  g.textAlign = 'center';
  for (let d = 0; d < 360; d += 5) {
    const t = d * Math.PI / 180, len = d % 10 === 0 ? 12 : 6;
    g.beginPath();
    g.moveTo(Math.sin(t) * r, -Math.cos(t) * r);
    g.lineTo(Math.sin(t) * (r - len), -Math.cos(t) * (r - len));
    g.stroke();
    if (d % 30 === 0) {
      g.save();
      g.rotate(t);
      g.fillText({ 0: 'N', 90: 'E', 180: 'S', 270: 'W' }[d] || String(d / 10), 0, -r + 24);
      g.restore();
    }
  }
  if (s.modes.heading_hold_deg !== null) {
    g.rotate(s.modes.heading_hold_deg * Math.PI / 180);
    g.fillStyle = MAGENTA;
    g.fillRect(-8, -r - 2, 16, 8);
  }
  g.restore();
  // Track from the ground velocity, and the aircraft symbol.
  const [vn, ve] = s.velocity_ned_m_s;
  const track = Math.atan2(ve, vn) * 180 / Math.PI;
  g.save();
  g.translate(cx, cy);
  g.rotate((track - heading) * Math.PI / 180);
  g.strokeStyle = GREEN;
  g.setLineDash([6, 4]);
  g.beginPath(); g.moveTo(0, 0); g.lineTo(0, -r + 14); g.stroke();
  g.restore();
  g.strokeStyle = WHITE;
  g.lineWidth = 3;
  g.beginPath();
  g.moveTo(cx, cy - 16); g.lineTo(cx, cy + 16);
  g.moveTo(cx - 14, cy - 2); g.lineTo(cx + 14, cy - 2);
  g.moveTo(cx - 6, cy + 13); g.lineTo(cx + 6, cy + 13);
  g.stroke();
  g.textAlign = 'left';
  g.fillStyle = GREEN;
  g.font = 'bold 13px monospace';
  g.fillText(`HDG ${heading.toFixed(0).padStart(3, '0')}`, 8, 14);
  g.fillText(`TRK ${((track + 360) % 360).toFixed(0).padStart(3, '0')}`, 8, 30);
  g.fillStyle = WHITE;
  g.fillText(`GS ${(Math.hypot(vn, ve) * 1.94384).toFixed(0)}`, w - 70, 14);
  g.fillText(`TAS ${s.true_airspeed_kt.toFixed(0)}`, w - 78, 30);
}

export function drawEicas(canvas, s, layout) {
  const { g, w, h } = setup(canvas);
  // Four N1 dials.
  for (let k = 0; k < 4; k++) {
    const cx = 40 + k * ((w - 80) / 3), cy = 50, r = 28;
    const n1 = s.n1_pct[k];
    const cls = surfaceClass(s.inputs[20 + k]);
    g.strokeStyle = '#888';
    g.lineWidth = 2;
    g.beginPath(); g.arc(cx, cy, r, Math.PI * 0.75, Math.PI * 2.25); g.stroke();
    const a = Math.PI * 0.75 + Math.max(0, Math.min(1.1, n1 / 100)) * Math.PI * 1.5;
    g.strokeStyle = cls === 'healthy' ? WHITE : hex(SURFACE_COLOURS[cls]);
    g.lineWidth = 3;
    g.beginPath(); g.moveTo(cx, cy); g.lineTo(cx + Math.cos(a) * r, cy + Math.sin(a) * r); g.stroke();
    g.fillStyle = WHITE;
    g.textAlign = 'center';
    g.fillText(n1.toFixed(1), cx, cy + r + 8);
    g.fillStyle = CYAN;
    g.fillText(`N1 ${k + 1}`, cx, cy - r - 8);
    g.textAlign = 'left';
  }
  // Surface position synoptic: one bar per surface between its limits, coloured by state.
  const surfaces = layout.inputs.slice(0, 20);
  const top = 110, rowH = Math.max(10, (h - top - 70) / 20);
  g.font = '11px monospace';
  surfaces.forEach((inp, i) => {
    const y = top + i * rowH;
    const v = s.inputs[i];
    const cls = surfaceClass(v);
    g.fillStyle = cls === 'healthy' ? '#bbb' : hex(SURFACE_COLOURS[cls]);
    g.fillText(inp.name.replace('aileron_', 'ail_').replace('spoiler_', 'spl_').replace('elevator_', 'elev_'), 4, y + rowH / 2);
    const x0 = 130, bw = w - x0 - 10;
    const span = inp.max - inp.min || 1;
    const zero = x0 + (0 - inp.min) / span * bw;
    const pos = x0 + (v.position - inp.min) / span * bw;
    const cmd = x0 + (v.command - inp.min) / span * bw;
    g.fillStyle = '#222';
    g.fillRect(x0, y + 2, bw, rowH - 4);
    g.fillStyle = cls === 'healthy' ? GREEN : hex(SURFACE_COLOURS[cls]);
    g.fillRect(Math.min(zero, pos), y + 3, Math.abs(pos - zero) + 1, rowH - 6);
    g.fillStyle = WHITE;
    g.fillRect(cmd - 1, y + 1, 2, rowH - 2);
  });
  // Alerts.
  const alerts = [];
  s.inputs.forEach((v, i) => {
    const name = layout.inputs[i].name.toUpperCase();
    if (v.stage === 'excluded') alerts.push([RED, `${name} EXCLUDED`]);
    else if (v.stage === 'compensated') alerts.push([AMBER, `${name} COMPENSATED`]);
    else if (v.fdd === 'detected') alerts.push([AMBER, `${name} FAULT DETECTED`]);
    else if (v.stage === 'awaiting_normal' || v.stage === 'readmitting') alerts.push([CYAN, `${name} ${v.stage.toUpperCase()}`]);
  });
  s.sensors.forEach((v) => {
    const name = v.name.toUpperCase();
    if (v.state === 'isolated') alerts.push([AMBER, `${name} SENSOR FAULT${v.synthetic ? ' (SYNTH)' : ''}`]);
    else if (v.synthetic) alerts.push([CYAN, `${name} SYNTHETIC`]);
  });
  if (s.sensor_unexplained) alerts.push([AMBER, 'SENSOR DISAGREE']);
  if (s.degraded) alerts.unshift([RED, 'FCC DEGRADED']);
  g.font = 'bold 12px monospace';
  alerts.slice(0, 4).forEach(([c, t], k) => {
    g.fillStyle = c;
    g.fillText(t, 6, h - 58 + k * 15);
  });
}

/// The fault monitoring display as an HTML table (so tests and screen readers can read it).
export function updateFaultTable(table, s, layout) {
  if (table.rows.length !== layout.inputs.length + 1) {
    table.innerHTML = '<tr><th>input</th><th>state</th><th>θ / J<sub>th</sub></th><th>identified</th><th>stage</th></tr>';
    layout.inputs.forEach((inp) => {
      const row = table.insertRow();
      row.dataset.input = inp.name;
      row.insertCell().textContent = inp.name;
      for (let k = 0; k < 4; k++) row.insertCell();
      row.cells[2].innerHTML = '<div class="bar"><div class="fill"></div><div class="jth"></div></div><span></span>';
    });
  }
  s.inputs.forEach((v, i) => {
    const row = table.rows[i + 1];
    const cls = surfaceClass(v);
    row.className = cls;
    row.dataset.state = v.fdd;
    row.dataset.stage = v.stage;
    row.cells[1].textContent = v.injected ? `${v.fdd} (${v.injected})` : v.fdd;
    const ratio = v.threshold > 0 ? v.theta / v.threshold : 0;
    const fill = row.cells[2].querySelector('.fill');
    fill.style.width = `${Math.min(100, Math.max(0, ratio * 50))}%`;
    fill.style.background = ratio >= 1 ? RED : GREEN;
    row.cells[2].querySelector('span').textContent =
      v.threshold > 0 ? `${v.theta.toPrecision(3)} / ${v.threshold.toPrecision(3)}` : '—';
    const id = v.identified;
    const unit = layout.inputs[i].kind === 'throttle' ? '' : (id && id.kind === 'runaway' ? '°/s' : '°');
    row.cells[3].textContent = id
      ? `${id.kind} ${id.kind === 'loss_of_efficiency' ? id.value.toFixed(2) : id.value.toFixed(2) + unit}` +
        `${id.kind === 'oscillatory' ? ` ${id.frequency_hz.toFixed(2)} Hz` : ''}${id.confident ? '' : ' ?'}`
      : '';
    row.cells[4].textContent = v.stage;
  });
}

/// The flight sensors' monitoring as an HTML table: state, flown on the analytical estimate
/// or not, the identified fault.
export function updateSensorTable(table, s) {
  if (table.rows.length !== s.sensors.length + 1) {
    table.innerHTML = '<tr><th>sensor</th><th>state</th><th>flown</th><th>identified</th></tr>';
    s.sensors.forEach((v) => {
      const row = table.insertRow();
      row.dataset.sensor = v.name;
      row.insertCell().textContent = v.name;
      for (let k = 0; k < 3; k++) row.insertCell();
    });
  }
  s.sensors.forEach((v, i) => {
    const row = table.rows[i + 1];
    row.dataset.state = v.state;
    row.className = v.state === 'isolated' ? 'fault' : (v.state === 'suspected' ? 'compensated' : '');
    row.cells[1].textContent = v.state;
    row.cells[2].textContent = v.synthetic ? 'estimate' : 'measured';
    row.cells[3].textContent = v.fault ? `${v.fault} ${v.value.toPrecision(3)}` : '';
  });
}
