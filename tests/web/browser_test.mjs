// The web build in headless Chromium against the native program (tests/web/CMakeLists.txt):
//   node browser_test.mjs NATIVE_PROGRAM PAGE.html SCENES_DIR OUT_DIR
// Exit 77 (skipped) only where chromium, puppeteer-core or the page is missing.
import { execFileSync, spawn } from 'node:child_process';
import { existsSync, mkdirSync, readdirSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { createRequire } from 'node:module';
import path from 'node:path';

const [native, pagePath, scenesDir, outDir] = process.argv.slice(2);
const SKIP = 77;
const skip = (why) => { console.log('SKIPPED: ' + why); process.exit(SKIP); };
const chromium = process.env.GIMBAL_CHROMIUM || '/usr/bin/chromium';
if (!existsSync(chromium)) skip(chromium + ' not found (apt-get install chromium)');
if (!existsSync(pagePath)) skip(pagePath + ' not built (bash .ci/web)');
let puppeteer;
try {
  // GIMBAL_NODE_TOOLS: the folder whose node_modules/ holds it (build-tools/).
  const require = createRequire(path.resolve(process.env.GIMBAL_NODE_TOOLS || '.', 'x.js'));
  puppeteer = require('puppeteer-core');
} catch (e) {
  skip('puppeteer-core not installed (bash .ci/web installs it into build-tools/)');
}
mkdirSync(outDir, { recursive: true });

// The canvas against the native headless render of the same script, 640x360, no MSAA. SwiftShader
// (Chromium's WebGL) and llvmpipe (the native build) rasterise and round differently at triangle
// edges and in the text's blending: the measured worst over all scenes and steps is printed, and
// these bounds sit above it.
const W = 640, H = 360;
// Measured (2026-12-22, Chromium 156, Mesa 22.3.6): at most 0.220% of pixels beyond 24 levels, mean
// absolute error at most 0.145 (earlier in December 0.351% and 0.125, in scene 6's plots: thin
// lines at the curve's steep rise).
const TOLERANCE = { level: 24, share: 0.01, mean: 0.5 };
// State and layout numbers: the same float code on both sides, within a few float ulps of each
// other (WebAssembly and x86-64 may contract and order float operations differently), so 1e-5 of
// the number's size (a pixel coordinate near 38 was seen 1.4e-5 apart: 4 ulps).
const EPS = 1e-5;

let failures = 0;
const fail = (what) => { failures++; console.log('FAIL: ' + what); };
const ok = (what) => console.log('ok: ' + what);

function run(args, input) {
  return execFileSync(native, args, { input, encoding: 'utf8', stdio: ['pipe', 'pipe', 'pipe'] });
}
const nativeState = (script) => JSON.parse(run(['--script', '-', '--print-state'], script));
const nativeLayout = (script, w, h) =>
  JSON.parse(run(['--print-layout', '--size', `${w}x${h}`, '--script', '-'], script));

// Where `a` and `b` differ: numbers by more than EPS, anything else at all ('' when equal).
function differ(a, b, at = '') {
  if (typeof a === 'number' && typeof b === 'number')
    return Math.abs(a - b) <= EPS * Math.max(1, Math.abs(a), Math.abs(b)) ? '' : `${at}: ${a} vs ${b}`;
  if (Array.isArray(a) && Array.isArray(b)) {
    if (a.length !== b.length) return `${at}: length ${a.length} vs ${b.length}`;
    for (let i = 0; i < a.length; i++) { const d = differ(a[i], b[i], `${at}[${i}]`); if (d) return d; }
    return '';
  }
  if (a && b && typeof a === 'object' && typeof b === 'object') {
    const keys = new Set([...Object.keys(a), ...Object.keys(b)]);
    for (const k of keys) { const d = differ(a[k], b[k], `${at}.${k}`); if (d) return d; }
    return '';
  }
  return a === b ? '' : `${at}: ${JSON.stringify(a)} vs ${JSON.stringify(b)}`;
}

// A scene's script up to its step n (the lines before its n-th `step`); n past the last: all.
function upToStep(text, n) {
  const lines = text.split('\n');
  let seen = 0;
  for (let i = 0; i < lines.length; i++) {
    if (/^\s*step\b/.test(lines[i]) && ++seen === n) return lines.slice(0, i).join('\n') + '\n';
  }
  return text;
}
const stepsOf = (text) => text.split('\n').filter((l) => /^\s*step\b/.test(l)).length;

// Section 1's native side in one process (--batch) while the browser starts: every scene's script
// up to each of its steps (and all of it), its 640x360 image and its --print-state JSON. A batch
// image is the one-shot image of the same script (batch.oneshot_identical checks that).
const scenes = readdirSync(scenesDir).filter((f) => f.endsWith('.txt')).sort();
const nativeDir = path.join(outDir, 'native');
rmSync(nativeDir, { recursive: true, force: true });
mkdirSync(nativeDir, { recursive: true });
const cases = [];
for (let n = 1; n <= scenes.length; n++) {
  const text = readFileSync(path.join(scenesDir, scenes[n - 1]), 'utf8');
  const steps = stepsOf(text);
  for (let k = 1; k <= steps + 1; k++) {
    const base = path.join(nativeDir, `native_${n}_${k}`);
    writeFileSync(base + '.txt', upToStep(text, k));
    cases.push({ n, k, steps, base });
  }
}
writeFileSync(path.join(nativeDir, 'list.txt'),
              cases.map((c) => `${c.base}.txt ${c.base}.png ${W}x${H}\n`).join(''));
const nativeBatch = new Promise((resolve) => {
  const p = spawn(native, ['--headless', '--batch', path.join(nativeDir, 'list.txt'), '--print-state'],
                  { stdio: ['ignore', 'pipe', 'pipe'] });
  let said = '';
  p.stdout.on('data', (d) => { said += d; });
  p.stderr.on('data', (d) => { said += d; });
  p.on('error', (e) => resolve({ code: -1, said: String(e) }));
  p.on('close', (code) => resolve({ code, said }));
});

const browser = await puppeteer.launch({
  executablePath: chromium,
  headless: true,
  args: ['--use-angle=swiftshader', '--enable-unsafe-swiftshader', '--no-sandbox',
         '--allow-file-access-from-files'],
});
const page = await browser.newPage();
const logs = [];
page.on('console', (m) => logs.push(m.text()));
page.on('pageerror', (e) => fail('page error: ' + e.message));
const url = 'file://' + path.resolve(pagePath);

// A window whose canvas is w x h: the bar below the canvas takes the rest of the height, which
// depends on the width (it wraps on a narrow window). Before a page is loaded: the last height.
let barHeight = null;
async function canvasSize(w, h) {
  await page.setViewport({ width: w, height: h + (barHeight || 0), deviceScaleFactor: 1,
                          hasTouch: true });
  if (barHeight === null) return;
  const bar = await page.evaluate(() => window.innerHeight -
                                        document.getElementById('canvas').clientHeight);
  if (bar !== barHeight) {
    barHeight = bar;
    await page.setViewport({ width: w, height: h + bar, deviceScaleFactor: 1, hasTouch: true });
  }
}

async function open(hash = '') {
  await canvasSize(W, H);
  await page.goto('about:blank');  // a new document: a changed hash alone would not reload it
  const t0 = Date.now();
  await page.goto(url + hash);
  await page.waitForFunction(() => window.gimbal && (window.gimbal.ready || window.gimbal.error),
                             { timeout: 60000 });
  const error = await page.evaluate(() => window.gimbal.error);
  if (error) throw new Error('the page failed: ' + error);
  const took = Date.now() - t0;
  if (barHeight === null) barHeight = 0;
  const [cw, ch] = await page.evaluate(() => [document.getElementById('canvas').width,
                                             document.getElementById('canvas').height]);
  if (cw !== W || ch !== H) {
    await canvasSize(W, H);
    await drawn();
  }
  return took;
}
// Waits until a frame is drawn after whatever the page was just told.
async function drawn() {
  const before = await page.evaluate(() => window.gimbal.frames());
  await page.evaluate(() => Module._gimbal_redraw());
  await page.waitForFunction((n) => window.gimbal.frames() > n, { timeout: 20000 }, before);
}
const state = async () => JSON.parse(await page.evaluate(() => window.gimbal.state()));
const layout = async () => JSON.parse(await page.evaluate(() => window.gimbal.layout()));
// A passing message (a loader's error 4 s, a key's note such as "mode: quaternion" 2 s); where it
// meets the stage the stage is placed around it. gimbal.layout() is --print-layout's, without the
// page's messages: wait until none shows.
const noMessage = () => page.waitForFunction(() => window.gimbal.message() === '',
                                             { timeout: 10000, polling: 50 });

// The canvas against a PNG file, compared in the page (its 2D canvas decodes both).
async function compareCanvas(pngFile) {
  const png = 'data:image/png;base64,' + readFileSync(pngFile).toString('base64');
  return page.evaluate(async (png, level) => {
    const img = new Image();
    img.src = png;
    await img.decode();
    const c = document.getElementById('canvas');
    const grab = (src) => {
      const t = document.createElement('canvas');
      t.width = c.width; t.height = c.height;
      const g = t.getContext('2d');
      g.drawImage(src, 0, 0);
      return g.getImageData(0, 0, t.width, t.height).data;
    };
    if (img.width !== c.width || img.height !== c.height)
      return { error: `size ${c.width}x${c.height} vs ${img.width}x${img.height}` };
    const a = grab(c), b = grab(img);
    let beyond = 0, sum = 0, max = 0;
    for (let i = 0; i < a.length; i += 4) {
      let m = 0;
      for (let k = 0; k < 3; k++) { const d = Math.abs(a[i + k] - b[i + k]); sum += d; m = Math.max(m, d); }
      if (m > level) beyond++;
      max = Math.max(max, m);
    }
    const pixels = a.length / 4;
    return { share: beyond / pixels, mean: sum / (pixels * 3), max };
  }, png, TOLERANCE.level);
}
async function canvasPng(file) {
  const data = await page.evaluate(() => document.getElementById('canvas').toDataURL('image/png'));
  writeFileSync(file, Buffer.from(data.split(',')[1], 'base64'));
}

const firstFrameMs = await open();
ok(`page opened from disk, first frame after ${firstFrameMs} ms`);
// No script time passes while a frame is compared: a plot would scroll on between the script and
// the picture.
await page.evaluate(() => window.gimbal.hold(true));

// 1. Every scene at every step: the deep link's state equals --print-state of the script up to
// that step; the canvas equals the native render of the same script.
let worst = { share: 0, mean: 0, max: 0 };
const batch = await nativeBatch;
if (batch.code !== 0) fail(`the native batch of the scenes' steps: exit ${batch.code}: ${batch.said.trim()}`);
for (const { n, k, steps, base } of cases) {
  const name = `scene ${n} step ${k <= steps ? k : 'end'}`;
  const ref = base + '.png';
  if (!existsSync(ref) || !existsSync(base + '.json')) { fail(`${name}: no native render`); continue; }
  const m = await page.evaluate((n, k) => window.gimbal.open(n, k), n, k);
  if (m) { fail(`${name}: ${m}`); continue; }
  const d = differ(await state(), JSON.parse(readFileSync(base + '.json', 'utf8')));
  if (d) fail(`${name}: state differs at ${d}`);
  const e = await page.evaluate((s) => window.gimbal.script(s, 'scene'), readFileSync(base + '.txt', 'utf8'));
  if (e) { fail(`${name}: gimbal.script: ${e}`); continue; }
  await drawn();
  const c = await compareCanvas(ref);
  if (c.error) { fail(`${name}: canvas ${c.error}`); continue; }
  worst = { share: Math.max(worst.share, c.share), mean: Math.max(worst.mean, c.mean),
            max: Math.max(worst.max, c.max) };
  if (c.share > TOLERANCE.share || c.mean > TOLERANCE.mean) {
    const actual = path.join(outDir, `web_${n}_${k}.png`);
    await canvasPng(actual);
    fail(`${name}: canvas differs: ${(c.share * 100).toFixed(2)}% of pixels beyond ` +
         `${TOLERANCE.level} levels, mean ${c.mean.toFixed(3)}; ${actual} vs ${ref}`);
  }
  if (k === steps + 1) ok(`scene ${n}: ${steps} steps and the end, state and canvas`);
}
console.log(`canvas vs native, worst over all steps: ${(worst.share * 100).toFixed(3)}% of pixels ` +
            `beyond ${TOLERANCE.level} levels, mean absolute error ${worst.mean.toFixed(3)}, ` +
            `largest channel difference ${worst.max}`);

// 2. Real key events do what the desktop's key table says (--key-table), from the default state.
const table = run(['--key-table']).split('\n').map((l) => l.split('\t'));
const keyCode = { W: 'KeyW', S: 'KeyS', A: 'KeyA', D: 'KeyD', Q: 'KeyQ', E: 'KeyE', M: 'KeyM',
                  H: 'KeyH', B: 'KeyB' };
for (const [key, code] of Object.entries(keyCode)) {
  const row = table.find((r) => r[0] === key && r[1] === '-');
  if (!row) { fail(`key ${key}: not in --key-table`); continue; }
  await page.evaluate(() => window.gimbal.script('', 'reset'));
  await page.focus('#canvas');
  await page.keyboard.press(code);
  const line = row[2] + '\n';
  const d = differ(await state(), nativeState(line)) ||
            differ(await layout(), nativeLayout(line, W, H));
  if (d) fail(`key ${key} (${row[2]}): differs from the desktop at ${d}`);
  else ok(`key ${key}: ${row[2]}`);
}
// PgDn: the next step of a scene (scene 6's step 3 is a 0.2 s spin on from step 2).
{
  const text = readFileSync(path.join(scenesDir, scenes[5]), 'utf8');
  await page.evaluate(() => window.gimbal.hold(false));
  await page.evaluate(() => window.gimbal.open(6, 2));
  await page.keyboard.press('PageDown');
  // The scene plays on to its step 3 in time; the address says when it is there.
  await page.waitForFunction(() => location.hash === '#scene=6&step=3', { timeout: 20000 });
  const d = differ(await state(), nativeState(upToStep(text, 3)));
  if (d) fail(`PgDn: scene 6 step 3 differs at ${d}`);
  else ok('PgDn goes to the next step');
}

// 3. The mouse and touch, as the desktop window maps them (app/verbs/pointer_map.h). The page's
//    points are read off the layout's `drag_squares` (where a script's drag points 0..1 lie), so
//    a canvas pixel (X, Y) is the script point ((X - l) / (r - l), (Y - t) / (b - t)); the state
//    after a real drag must be --print-state's of the script with that `drag` line.
{
  const start = 'euler 0 0 0\n';
  const canvasAt = async () => page.evaluate(() => {
    const r = document.getElementById('canvas').getBoundingClientRect();
    return [r.left, r.top];
  });
  const [cx, cy] = await canvasAt();
  // Press at canvas pixel a, four moves to b, release: by mouse (button) or by one finger.
  async function dragBy(how, a, b) {
    const at = (k) => [cx + a[0] + (b[0] - a[0]) * k / 4, cy + a[1] + (b[1] - a[1]) * k / 4];
    if (how === 'finger') {
      const t = await page.touchscreen.touchStart(...at(0));
      for (let k = 1; k <= 4; k++) await t.move(...at(k));
      await t.end();
    } else {
      await page.mouse.move(...at(0));
      await page.mouse.down({ button: how });
      for (let k = 1; k <= 4; k++) await page.mouse.move(...at(k));
      await page.mouse.up({ button: how });
    }
    await drawn();
  }
  const scriptPoint = ([x, y], [l, t, r, b]) => [(x - l) / (r - l), (y - t) / (b - t)];
  for (const how of ['left', 'finger']) {
    await page.evaluate((t) => window.gimbal.script(t, 'grab'), start);
    await drawn();
    const l = await layout();
    const ring = l.items.find((i) => i.name === 'ring middle').rect;
    // The middle ring (X, drawn flat at rest) at the bottom of its ellipse, dragged down.
    const a = [Math.round((ring[0] + ring[2]) / 2), Math.round(ring[3] - 2)];
    const b = [a[0], a[1] + 40];
    const [u0, v0] = scriptPoint(a, l.drag_squares[0]);
    const [u1, v1] = scriptPoint(b, l.drag_squares[0]);
    const line = `drag ${u0.toFixed(12)} ${v0.toFixed(12)} ${u1.toFixed(12)} ${v1.toFixed(12)}\n`;
    const want = nativeState(start + line);
    if (want.drag.target !== 'ring middle') fail(`${how} drag: the script ${line.trim()} grabs ${want.drag.target}`);
    await dragBy(how, a, b);
    const got = await state();
    const d = differ(got, want);
    if (d) fail(`${how} drag on the middle ring: state differs from '${line.trim()}' at ${d}`);
    else ok(`${how} drag on the middle ring turns it alone as the script's drag does: b = ${got.angles_deg[1].toFixed(1)}`);
  }
  // The right button orbits: the picture turns, the orientation does not.
  await page.evaluate(() => window.gimbal.script('euler 30 20 10\n', 'orbit'));
  // The pictures below are compared with one another: none may hold a passing message (a key's
  // note, 2 s) that a later one does not. The stage is framed around a message it meets, so one
  // that goes changes much of the picture (gimbal.layout() leaves the messages out).
  await noMessage();
  await drawn();
  const ref = path.join(outDir, 'before_orbit.png');
  await canvasPng(ref);
  const s0 = await state();
  await dragBy('right', [300, 180], [360, 190]);
  let c = await compareCanvas(ref);
  let d = differ(await state(), s0);
  if (d || c.share < 0.01) fail(`right drag: state ${d || 'same'}, ${(c.share * 100).toFixed(2)}% of pixels changed`);
  else ok(`right drag orbits: ${(c.share * 100).toFixed(1)}% of pixels changed, state the same`);
  // Two fingers apart: a pinch (zoom) and no grab; the state stays. Puppeteer's input calls can
  // return before the page has handled their events: a listener added after the page's own
  // counts the fingers lifted, and the check waits for both (pointer events come in order, so
  // every move was handled before).
  await canvasPng(ref);
  await page.evaluate(() => {
    window.fingersUp = 0;
    // Up or cancelled: the page ends a finger's touch on either (page.js).
    for (const type of ['pointerup', 'pointercancel']) {
      document.getElementById('canvas').addEventListener(type, (e) => {
        if (e.pointerType === 'touch') window.fingersUp += 1;
      });
    }
  });
  const f1 = await page.touchscreen.touchStart(cx + 280, cy + 180);
  const f2 = await page.touchscreen.touchStart(cx + 360, cy + 180);
  for (let k = 1; k <= 4; k++) {
    await f1.move(cx + 280 - 15 * k, cy + 180);
    await f2.move(cx + 360 + 15 * k, cy + 180);
  }
  await f1.end();
  await f2.end();
  await page.waitForFunction(() => window.fingersUp === 2, { timeout: 10000, polling: 50 });
  await drawn();
  c = await compareCanvas(ref);
  d = differ(await state(), s0);
  if (d || c.share < 0.01) fail(`two-finger pinch: state ${d || 'same'}, ${(c.share * 100).toFixed(2)}% of pixels changed`);
  else ok(`two fingers pinch: ${(c.share * 100).toFixed(1)}% of pixels changed, state the same`);
  // The wheel zooms: three notches out (deltaY > 0; the pinch left the camera near its closest),
  // then as many in give the picture back. The pointer rests first: a ring under it is lit.
  // As for the pinch, a listener added after the page's own sums the deltas it is given, and each
  // turn waits until it has them all (Chromium may merge notches into one event), so the page has
  // zoomed by all of them.
  await page.evaluate(() => {
    window.wheelSeen = 0;
    document.getElementById('canvas').addEventListener('wheel', (e) => {
      window.wheelSeen += e.deltaY;
    });
  });
  const notches = async (deltaY) => {
    const goal = (await page.evaluate(() => window.wheelSeen)) + 3 * deltaY;
    for (let k = 0; k < 3; k++) await page.mouse.wheel({ deltaY });
    await page.waitForFunction((g) => window.wheelSeen === g, { timeout: 10000, polling: 50 },
                               goal);
    await drawn();
  };
  // The gimbal's rectangle in the layout at each stage, for the failure's message.
  const gimbalRect = async () =>
    JSON.stringify((await layout()).items.find((i) => i.name === 'gimbal').rect);
  // And for the pointer's move: the ring it lights must be lit in the reference picture. The
  // reference is also taken without a message: under load the key checks' "mode: quaternion"
  // still showed in it, and the picture after the wheel differed by a third (5 of 17 runs under
  // ctest -j3 and once in CI, with the gimbal's rectangle in the layout the same throughout).
  await page.evaluate(() => {
    window.mouseAt = null;
    document.getElementById('canvas').addEventListener('pointermove', (e) => {
      if (e.pointerType === 'mouse') window.mouseAt = [e.clientX, e.clientY];
    });
  });
  await page.mouse.move(cx + 320, cy + 180);
  await page.waitForFunction((x, y) => window.mouseAt && Math.abs(window.mouseAt[0] - x) < 1 &&
                                       Math.abs(window.mouseAt[1] - y) < 1,
                             { timeout: 10000, polling: 50 }, cx + 320, cy + 180);
  await noMessage();
  await drawn();
  await canvasPng(ref);
  const rects = [await gimbalRect()];
  await notches(100);
  c = await compareCanvas(ref);
  d = differ(await state(), s0);
  rects.push(await gimbalRect());
  await notches(-100);
  const back = await compareCanvas(ref);
  rects.push(await gimbalRect());
  if (d || c.share < 0.01 || back.share > TOLERANCE.share)
    fail(`wheel: state ${d || 'same'}, ${(c.share * 100).toFixed(2)}% of pixels changed in, ` +
         `${(back.share * 100).toFixed(2)}% differ after as many notches in; the gimbal at ` +
         `${rects.join(', ')}`);
  else ok(`wheel: ${(c.share * 100).toFixed(1)}% of pixels changed, state the same, as many notches back the same picture`);
}

// 4. A dropped bad model: the loader's message on the page, the old model still drawn.
{
  await page.evaluate(() => window.gimbal.script('euler 30 20 10\n', 'drop'));
  // An earlier step's message may still show: the picture before the drop is taken without one,
  // as the one after.
  await noMessage();
  await drawn();
  const ref = path.join(outDir, 'before_drop.png');
  await canvasPng(ref);
  // A GLB header whose length field says 99 bytes in a file of 12.
  const bad = [103, 108, 84, 70, 2, 0, 0, 0, 99, 0, 0, 0];
  writeFileSync(path.join(outDir, 'bad.glb'), Buffer.from(bad));
  await page.evaluate(async (bad) => {
    const dt = new DataTransfer();
    dt.items.add(new File([new Uint8Array(bad)], 'bad.glb'));
    document.getElementById('canvas').dispatchEvent(
      new DragEvent('drop', { dataTransfer: dt, bubbles: true, cancelable: true }));
  }, bad);
  await page.waitForFunction(() => document.getElementById('reply').textContent !== '',
                             { timeout: 10000 });
  const [said, onCanvas] = await page.evaluate(() => [document.getElementById('reply').textContent,
                                                      window.gimbal.message()]);
  const native = (() => {
    try { run(['--headless', '--model', path.join(outDir, 'bad.glb'), '--out', path.join(outDir, 'x.png')]); }
    catch (e) { return String(e.stderr); }
    return '';
  })();
  // The loader's message shows on the canvas too, for 4 s; then the picture is the old one.
  await noMessage();
  await drawn();
  const c = await compareCanvas(ref);
  if (!said.startsWith('bad.glb: ') || !onCanvas.includes('truncated GLB') || c.share > TOLERANCE.share)
    fail(`bad model: page says "${said}", canvas "${onCanvas}", ${(c.share * 100).toFixed(2)}% of pixels changed`);
  else ok(`bad model: "${said}" (native: ${native.trim()}); the old model stays`);
}

// 5. A deep link opens its step, and the address follows the steps.
{
  const text = readFileSync(path.join(scenesDir, scenes[5]), 'utf8');
  // Step 2, whose next step is a 0.2 s spin on.
  await open('#scene=6&step=2');
  let d = differ(await state(), nativeState(upToStep(text, 2)));
  if (d) fail(`#scene=6&step=2: differs at ${d}`);
  await page.focus('#canvas');
  await page.keyboard.press('PageDown');
  await page.waitForFunction(() => location.hash === '#scene=6&step=3', { timeout: 20000 })
    .catch(() => {});
  const hash = await page.evaluate(() => location.hash);
  if (hash !== '#scene=6&step=3') fail(`after PgDn the address is ${hash}, not #scene=6&step=3`);
  if (!d && hash === '#scene=6&step=3') ok('#scene=6&step=2 opens its step; PgDn makes it step=3');
  await open('#mode=split&order=ZXY');
  const s = await state();
  if (s.mode !== 'split' || s.order !== 'ZXY') fail(`#mode=split&order=ZXY gave ${s.mode} ${s.order}`);
  else ok('#mode=split&order=ZXY');
}

// 6. A resize lays the page out again at the new size.
{
  await canvasSize(900, 700);
  await drawn();
  const size = await page.evaluate(() => [document.getElementById('canvas').width,
                                          document.getElementById('canvas').height]);
  if (size[0] !== 900 || size[1] !== 700) fail(`resize: the canvas is ${size.join('x')}, not 900x700`);
  // Nothing of the page lies over the picture: the bar (buttons, command box, reply) is below it.
  const over = await page.evaluate(() => {
    const c = document.getElementById('canvas').getBoundingClientRect();
    return ['bar', 'reply', 'command', 'next'].filter((id) => {
      const r = document.getElementById(id).getBoundingClientRect();
      return r.top < c.bottom && r.bottom > c.top && r.width > 0;
    });
  });
  if (over.length) fail(`over the canvas: ${over.join(', ')}`);
  else ok('the bar lies below the canvas, none of it over the picture');
  const d = differ(await layout(), nativeLayout('mode split\norder ZXY\n', 900, 700));
  if (d) fail(`resize to 900x700: layout differs at ${d}`);
  else ok('resize: the layout is the native one at 900x700');
  await canvasSize(W, H);
}

// 7. A lost WebGL context comes back and draws the same picture.
{
  await page.evaluate(() => window.gimbal.script('euler 30 20 10\n', 'lost'));
  await noMessage();  // the picture without an earlier step's message, as after the loss
  await drawn();
  const ref = path.join(outDir, 'before_loss.png');
  await canvasPng(ref);
  const restored = await page.evaluate(async () => {
    const c = document.getElementById('canvas');
    const ext = c.getContext('webgl2').getExtension('WEBGL_lose_context');
    if (!ext) return 'no WEBGL_lose_context';
    const back = new Promise((r) => c.addEventListener('webglcontextrestored', r, { once: true }));
    ext.loseContext();
    await new Promise((r) => setTimeout(r, 100));
    ext.restoreContext();
    await back;
    return '';
  });
  if (restored) fail('context loss: ' + restored);
  await drawn();
  const c = await compareCanvas(ref);
  if (c.share > TOLERANCE.share) fail(`after a lost context ${(c.share * 100).toFixed(2)}% of pixels differ`);
  else if (!restored) ok('a lost context comes back and draws the same picture');
}

// 8. P saves the canvas as a PNG download; Shift+P starts and stops a WebM download.
{
  const dir = path.join(outDir, 'downloads');
  mkdirSync(dir, { recursive: true });
  for (const f of readdirSync(dir)) rmSync(path.join(dir, f));
  const cdp = await browser.target().createCDPSession();
  await cdp.send('Browser.setDownloadBehavior', { behavior: 'allow', downloadPath: dir });
  const fileIn = async (suffix) => {
    for (let i = 0; i < 200; i++) {
      const f = readdirSync(dir).find((n) => n.endsWith(suffix));
      if (f) return path.join(dir, f);
      await new Promise((r) => setTimeout(r, 100));
    }
    return null;
  };
  await page.evaluate(() => window.gimbal.script('euler 30 20 10\n', 'save'));
  await drawn();
  await page.focus('#canvas');
  await page.keyboard.press('KeyP');
  const png = await fileIn('.png');
  const b = png ? readFileSync(png) : Buffer.alloc(0);
  // The signature, then IHDR's width and height (big-endian) at bytes 16 and 20.
  const isPng = b.length > 24 && b.subarray(1, 4).toString() === 'PNG';
  if (!isPng || b.readUInt32BE(16) !== W || b.readUInt32BE(20) !== H)
    fail(`P: ${png ? `${path.basename(png)} is not a ${W}x${H} PNG` : 'no PNG downloaded in 20 s'}`);
  else ok(`P downloads ${path.basename(png)}, ${W}x${H}, ${b.length} bytes`);
  await page.keyboard.down('Shift');
  await page.keyboard.press('KeyP');
  await page.keyboard.up('Shift');
  await page.evaluate(() => window.gimbal.run('spin y 30 2'));
  await new Promise((r) => setTimeout(r, 1500));
  await page.keyboard.down('Shift');
  await page.keyboard.press('KeyP');
  await page.keyboard.up('Shift');
  const webm = await fileIn('.webm');
  const v = webm ? readFileSync(webm) : Buffer.alloc(0);
  // A WebM file is EBML: it starts with 1A 45 DF A3.
  if (v.length < 1000 || v.readUInt32BE(0) !== 0x1a45dfa3)
    fail(`Shift+P: ${webm ? `${path.basename(webm)} is not WebM (${v.length} bytes)` : 'no WebM downloaded in 20 s'}`);
  else ok(`Shift+P twice downloads ${path.basename(webm)}, ${v.length} bytes of WebM`);
  await cdp.detach();
}

// 9. A hidden tab draws nothing, and draws again when shown.
{
  await page.evaluate(() => window.gimbal.run('spin y 20 30'));
  await drawn();
  const other = await browser.newPage();
  await other.bringToFront();
  const hidden = await page.evaluate(() => document.visibilityState);
  const f0 = await page.evaluate(() => window.gimbal.frames());
  await new Promise((r) => setTimeout(r, 1000));
  const f1 = await page.evaluate(() => window.gimbal.frames());
  await page.bringToFront();
  await other.close();
  await page.waitForFunction((n) => window.gimbal.frames() > n + 3, { timeout: 10000 }, f1)
    .catch(() => {});
  const f2 = await page.evaluate(() => window.gimbal.frames());
  if (hidden !== 'hidden' || f1 !== f0 || f2 <= f1 + 3)
    fail(`hidden tab: visibility ${hidden}, ${f1 - f0} frames while hidden, ${f2 - f1} after`);
  else ok(`hidden tab: no frame in 1 s hidden, ${f2 - f1} frames once shown again`);
  await page.evaluate(() => window.gimbal.script('', 'still'));
}

// 10. No WebGL 2 (getContext('webgl2') gives null): a plain message naming what is missing.
{
  const bare = await browser.newPage();
  await bare.evaluateOnNewDocument(() => {
    const get = HTMLCanvasElement.prototype.getContext;
    HTMLCanvasElement.prototype.getContext = function (type, ...rest) {
      return type === 'webgl2' ? null : get.call(this, type, ...rest);
    };
  });
  await bare.goto(url);
  await bare.waitForFunction(() => window.gimbal && (window.gimbal.ready || window.gimbal.error),
                             { timeout: 60000 });
  const [error, shown] = await bare.evaluate(() => [window.gimbal.error,
                                                    document.getElementById('failed').textContent]);
  if (!/WebGL 2/.test(error) || !shown.includes(error))
    fail(`no WebGL 2: error "${error}", the page shows "${shown}"`);
  else ok(`no WebGL 2: the page says "${shown}"`);
  await bare.close();
}

// The page as a student sees it (README, "In a browser").
await open('#scene=1&step=3');
// hasTouch as everywhere in this test: Puppeteer reloads the page when it changes, and a frame
// asked for before the reloaded page's WebAssembly was up failed (2 of 17 runs under ctest -j3).
await page.setViewport({ width: 1280, height: 720, deviceScaleFactor: 1, hasTouch: true });
await drawn();
await page.screenshot({ path: path.join(outDir, 'web_page.png') });
console.log('screenshot: ' + path.join(outDir, 'web_page.png'));

await browser.close();
if (failures) {
  console.log(logs.slice(-20).join('\n'));
  console.log(`${failures} failure(s)`);
  process.exit(1);
}
console.log('all passed');
