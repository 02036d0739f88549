// Browser test of the visualisation: Debian's headless Chromium, driven by playwright-core,
// against the real closed loop: `ftc run scenarios/viz-cruise.toml --viz --realtime` (plant
// and FCC over the bus at 100 Hz on the wall clock, behind the VizServer).
//
// Checks: the 3-D canvas renders non-blank pixels in mono, side-by-side and anaglyph; a fault
// injected from the panel turns that surface red in the 3-D view and shows in the fault
// monitoring display within a second; a key press (and a gamepad's stick) reaches the server as pilot input and comes
// back in the next state message. Screenshots go to out/browser-test/.
//
// Environment: FTC (the ftc binary, default target/release/ftc), CHROMIUM (default
// /usr/bin/chromium).

import { spawn } from 'node:child_process';
import { mkdirSync, mkdtempSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, resolve } from 'node:path';
import { chromium } from 'playwright-core';

const ROOT = resolve(import.meta.dirname, '..', '..');
const OUT = join(ROOT, 'out', 'browser-test');
const FTC = process.env.FTC ||
  join(process.env.CARGO_TARGET_DIR || join(ROOT, 'target'), 'release', 'ftc');
const CHROMIUM = process.env.CHROMIUM || '/usr/bin/chromium';
const FLAGS = ['--headless', '--no-sandbox', '--disable-gpu', '--enable-unsafe-swiftshader',
  '--disable-background-networking', '--disable-component-update', '--disable-sync',
  '--no-first-run', '--disable-quic'];
const SURFACE = 'aileron_inner_left';

const results = [];
function check(name, ok, detail = '') {
  results.push({ name, ok });
  console.log(`${ok ? 'ok  ' : 'FAIL'} ${name}${detail ? ` — ${detail}` : ''}`);
}

function startRun() {
  return new Promise((resolveStart, reject) => {
    const child = spawn(FTC, ['run', join(ROOT, 'scenarios', 'viz-cruise.toml'), '--out',
      join(ROOT, 'out', 'browser-test', 'run'), '--viz', '--viz-bind', '127.0.0.1:0', '--realtime'],
      { stdio: ['ignore', 'inherit', 'pipe'] });
    const timer = setTimeout(() => reject(new Error('ftc run --viz did not start in 20 s')), 20000);
    let buffer = '';
    child.stderr.on('data', (d) => {
      buffer += d;
      process.stderr.write(d);
      const m = buffer.match(/visualisation on (http:\/\/\S+)/);
      if (m) { clearTimeout(timer); resolveStart({ child, url: m[1] }); }
    });
    child.on('error', (e) => { clearTimeout(timer); reject(e); });
    child.on('exit', (code) => { clearTimeout(timer); reject(new Error(`ftc run exited (${code})`)); });
  });
}

async function waitFor(page, fn, arg, timeoutMs) {
  const t0 = Date.now();
  try {
    await page.waitForFunction(fn, arg, { timeout: timeoutMs, polling: 20 });
    return Date.now() - t0;
  } catch {
    return null;
  }
}

// Pixel statistics of the 3-D canvas (its drawing buffer is preserved).
async function canvasStats(page) {
  return page.evaluate(() => {
    const src = document.getElementById('view3d');
    const c = document.createElement('canvas');
    c.width = src.width; c.height = src.height;
    const g = c.getContext('2d');
    g.drawImage(src, 0, 0);
    const half = (x0, x1) => {
      const d = g.getImageData(x0, 0, x1 - x0, c.height).data;
      const colours = new Set();
      let lit = 0, redOnly = 0, cyanOnly = 0;
      for (let i = 0; i < d.length; i += 16) {
        const [r, gr, b] = [d[i], d[i + 1], d[i + 2]];
        colours.add((r >> 3) << 10 | (gr >> 3) << 5 | (b >> 3));
        if (r + gr + b > 30) lit++;
        if (r > gr + 60 && r > b + 60) redOnly++;
        if (b > r + 60 && gr > r + 60) cyanOnly++;
      }
      return { colours: colours.size, litFraction: lit / (d.length / 16), redOnly, cyanOnly };
    };
    return { width: c.width, left: half(0, c.width >> 1), right: half(c.width >> 1, c.width) };
  });
}

async function main() {
  mkdirSync(OUT, { recursive: true });
  const { child, url } = await startRun();
  const profile = mkdtempSync(join(tmpdir(), 'ftc-chromium-'));
  let context;
  try {
    context = await chromium.launchPersistentContext(profile, {
      executablePath: CHROMIUM, headless: true, args: FLAGS, viewport: { width: 1500, height: 1150 },
    });
    const page = context.pages()[0] || await context.newPage();
    const errors = [];
    page.on('pageerror', (e) => errors.push(String(e)));
    page.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
    await page.goto(url);
    const up = await waitFor(page, () => window.__ftc && window.__ftc.state && window.__ftc.frames() > 10, null, 20000);
    check('page loads, connects and renders frames', up !== null, up !== null ? `${up} ms` : 'no state or frames');
    if (up === null) throw new Error('page did not come up');

    // Stream rate as the browser sees it.
    const rate = await page.evaluate(async () => {
      const n0 = window.__ftc.counters.states;
      await new Promise((r) => setTimeout(r, 2000));
      return (window.__ftc.counters.states - n0) / 2;
    });
    check('state messages arrive at 30 Hz or more', rate >= 30, `${rate.toFixed(1)} per second`);

    for (const mode of ['mono', 'sbs', 'anaglyph']) {
      await page.evaluate((m) => window.__ftc.setStereo(m), mode);
      const f0 = await page.evaluate(() => window.__ftc.frames());
      await waitFor(page, (f) => window.__ftc.frames() > f + 5, f0, 5000);
      const s = await canvasStats(page);
      await page.locator('#view3d').screenshot({ path: join(OUT, `view-${mode}.png`) });
      const nonBlank = (h) => h.colours > 8 && h.litFraction > 0.5;
      let ok = nonBlank(s.left) && nonBlank(s.right);
      if (mode === 'anaglyph') ok = ok && s.left.redOnly + s.right.redOnly + s.left.cyanOnly + s.right.cyanOnly > 0;
      check(`3-D view renders in ${mode}`, ok,
        `${s.left.colours}/${s.right.colours} colours in the left/right halves, lit ${(s.left.litFraction * 100).toFixed(0)}%` +
        (mode === 'anaglyph' ? `, red/cyan fringe samples ${s.left.redOnly + s.right.redOnly}/${s.left.cyanOnly + s.right.cyanOnly}` : ''));
    }
    await page.evaluate(() => window.__ftc.setStereo('mono'));
    await page.screenshot({ path: join(OUT, 'page-before-fault.png'), fullPage: true });

    // The flight sensors' monitoring: one row per sensor from the FCC's status frames, every
    // sensor measured and healthy in this fault-free cruise.
    const sensors = await page.evaluate(() => Array.from(
      document.querySelectorAll('#sensor-table tr[data-sensor]'),
      (r) => `${r.dataset.sensor}:${r.dataset.state}:${r.cells[2].textContent}`));
    check('the sensor table shows the 16 flight sensors healthy and measured',
      sensors.length === 16 && sensors.every((t) => t.endsWith(':healthy:measured')),
      sensors.filter((t) => !t.endsWith(':healthy:measured')).join(', ') || `${sensors.length} rows`);

    // A fault from the panel: stuck at 10° on the inner left aileron.
    const before = await page.evaluate((n) => window.__ftc.surfaceColourClass(n), SURFACE);
    check('the surface is healthy before the fault', before === 'healthy', before);
    await page.selectOption('#f-input', SURFACE);
    await page.selectOption('#f-type', 'stuck');
    await page.fill('#f-position', '10');
    await page.click('#f-activate');
    const red = await waitFor(page, (n) => window.__ftc.surfaceColourClass(n) === 'fault' &&
      window.__ftc.surfaceColour(n) === '#ff1a1a', SURFACE, 1000);
    check('the injected fault turns the surface red in the 3-D view within 1 s', red !== null,
      red !== null ? `${red} ms` : await page.evaluate((n) => window.__ftc.surfaceColour(n), SURFACE));
    const shown = await waitFor(page, (n) => {
      const row = document.querySelector(`#fault-table tr[data-input="${n}"]`);
      return row && row.dataset.state !== 'healthy' && row.dataset.state !== undefined;
    }, SURFACE, 1000);
    const row = await page.evaluate((n) => {
      const r = document.querySelector(`#fault-table tr[data-input="${n}"]`);
      return r ? Array.from(r.cells).map((c) => c.textContent).join(' | ') : null;
    }, SURFACE);
    check('the fault monitoring display shows it within 1 s', shown !== null,
      `${shown !== null ? `${shown} ms` : 'not shown'}: ${row}`);
    // The pixel at the surface, for the record.
    const pixel = await page.evaluate((n) => {
      const p = window.__ftc.surfaceScreenPoint(n);
      const src = document.getElementById('view3d');
      const scale = src.width / src.clientWidth;
      const c = document.createElement('canvas');
      c.width = src.width; c.height = src.height;
      const g = c.getContext('2d');
      g.drawImage(src, 0, 0);
      const d = g.getImageData(Math.round(p.x * scale) - 3, Math.round(p.y * scale) - 3, 7, 7).data;
      let best = [0, 0, 0];
      for (let i = 0; i < d.length; i += 4) {
        if (d[i] - Math.max(d[i + 1], d[i + 2]) > best[0] - Math.max(best[1], best[2])) best = [d[i], d[i + 1], d[i + 2]];
      }
      return { at: p, rgb: best };
    }, SURFACE);
    console.log(`     reddest pixel near the surface at (${pixel.at.x.toFixed(0)}, ${pixel.at.y.toFixed(0)}): rgb(${pixel.rgb.join(', ')})`);
    await page.waitForTimeout(1500);
    await page.screenshot({ path: join(OUT, 'page-fault.png'), fullPage: true });
    await page.evaluate(() => window.__ftc.setCamera('free'));
    await page.waitForTimeout(300);
    await page.locator('#view3d').screenshot({ path: join(OUT, 'view-fault-free-camera.png') });
    await page.evaluate(() => window.__ftc.setCamera('chase'));

    // A key press: right arrow deflects the sidestick; the server's next frame carries it.
    await page.locator('#view3d').click();
    const roll0 = await page.evaluate(() => window.__ftc.state.pilot.stick_roll);
    await page.keyboard.down('ArrowRight');
    const rolled = await waitFor(page, () => window.__ftc.state.pilot.stick_roll > 0.5, null, 2000);
    const roll1 = await page.evaluate(() => window.__ftc.state.pilot.stick_roll);
    await page.waitForTimeout(1000);
    const bank = await page.evaluate(() => window.__ftc.state.attitude_deg[0]);
    await page.screenshot({ path: join(OUT, 'page-roll.png'), fullPage: true });
    await page.keyboard.up('ArrowRight');
    check('a key press changes the commanded roll in the next state', roll0 === 0 && rolled !== null,
      `stick_roll ${roll0} → ${roll1} in ${rolled} ms; bank after 1 s more ${bank.toFixed(1)}°`);

    // A gamepad on the standard mapping, read through the Gamepad API as the page polls it.
    // Headless Chromium has no gamepad device, so one is plugged in behind
    // navigator.getGamepads: left stick held left must roll left.
    await page.evaluate(() => {
      const buttons = Array.from({ length: 17 }, () => ({ pressed: false, touched: false, value: 0 }));
      const pad = { id: 'test pad', index: 0, connected: true, mapping: 'standard', axes: [-0.9, 0, 0, 0], buttons };
      window.__testPad = pad;
      navigator.getGamepads = () => [pad, null, null, null];
    });
    const padRolled = await waitFor(page, () => window.__ftc.state.pilot.stick_roll < -0.5, null, 2000);
    const padRoll = await page.evaluate(() => window.__ftc.state.pilot.stick_roll);
    await page.evaluate(() => { window.__testPad.axes[0] = 0; });
    check('a gamepad stick changes the commanded roll in the next state', padRolled !== null,
      `stick_roll ${padRoll} in ${padRolled} ms`);

    // Deactivate from the panel.
    await page.click('#f-deactivate');
    const cleared = await waitFor(page, (n) => {
      const i = window.__ftc.layout.inputs.findIndex((x) => x.name === n);
      return window.__ftc.state.inputs[i].injected === null;
    }, SURFACE, 2000);
    check('deactivating from the panel ends the fault', cleared !== null, cleared !== null ? `${cleared} ms` : '');

    check('no errors in the page', errors.length === 0, errors.slice(0, 3).join(' / '));
  } finally {
    if (context) await context.close();
    child.kill('SIGTERM');
    rmSync(profile, { recursive: true, force: true });
  }
}

try {
  await main();
} catch (e) {
  check('browser test ran to the end', false, String(e && e.stack || e));
}
const failed = results.filter((r) => !r.ok).length;
console.log(`browser: ${results.length - failed} passed, ${failed} failed`);
process.exit(failed === 0 ? 0 : 1);
