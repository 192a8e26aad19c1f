// Figures for the web build in headless Chromium (SwiftShader): tests/bench/web_bench.sh runs it.
//   node web_bench.mjs PAGE.html
// Prints: page opened from disk to its first frame, frames a second at 1280x720 while a spin
// animates with the HUD on (requestAnimationFrame frames the page drew), and the WebAssembly heap
// after every lecture scene has been played to its end.
import { createRequire } from 'node:module';
import path from 'node:path';

const [pagePath] = process.argv.slice(2);
const require = createRequire(path.resolve(process.env.GIMBAL_NODE_TOOLS || '.', 'x.js'));
const puppeteer = require('puppeteer-core');
const reps = parseInt(process.env.BENCH_REPS || '3', 10);
const median = (xs) => [...xs].sort((a, b) => a - b)[Math.floor(xs.length / 2)];

const browser = await puppeteer.launch({
  executablePath: process.env.GIMBAL_CHROMIUM || '/usr/bin/chromium',
  headless: true,
  args: ['--use-angle=swiftshader', '--enable-unsafe-swiftshader', '--no-sandbox'],
});
const url = 'file://' + path.resolve(pagePath);
const first = [], fps = [];
let heap = 0;
for (let i = 0; i < reps; i++) {
  const page = await browser.newPage();
  await page.setViewport({ width: 1280, height: 720, deviceScaleFactor: 1 });
  const t0 = Date.now();
  await page.goto(url);
  await page.waitForFunction(() => window.gimbal && window.gimbal.ready, { timeout: 60000, polling: 5 });
  first.push(Date.now() - t0);
  // A 4 s spin keeps every frame changing; frames drawn over 3 s of it.
  fps.push(await page.evaluate(async () => {
    window.gimbal.run('spin y 30 4');
    await new Promise((r) => setTimeout(r, 300));
    const n0 = window.gimbal.frames(), t = performance.now();
    await new Promise((r) => setTimeout(r, 3000));
    return (window.gimbal.frames() - n0) / ((performance.now() - t) / 1000);
  }));
  if (i === 0) {
    heap = await page.evaluate(() => {
      for (let n = 1; n <= 9; n++) window.gimbal.open(n, 1000);  // each scene at its end
      return Module.HEAP8.length;
    });
  }
  await page.close();
}
await browser.close();
console.log(`first frame (opened from disk)    ${median(first)} ms  (median of ${reps}: ${first.join(' ')})`);
console.log(`fps at 1280x720, HUD on, spinning ${median(fps).toFixed(1)}  (median of ${reps}: ${fps.map((f) => f.toFixed(1)).join(' ')})`);
console.log(`WebAssembly heap after the scenes ${(heap / 1048576).toFixed(1)} MB`);
