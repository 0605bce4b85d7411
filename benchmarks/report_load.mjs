// How fast a report page becomes interactive in headless Chromium (docs/report.md "Sizes and times"): for each
// page, the time from navigation to the load event and to body[data-rendered] (every figure drawn), median of 3
// fresh pages. A benchmark, never a test gate.
//   node benchmarks/report_load.mjs out/reproduce/report.html [more.html ...]
// Environment: UUVSMC_CHROMIUM (default /usr/bin/chromium).
import { createRequire } from 'node:module';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

const root = path.dirname(path.dirname(fileURLToPath(import.meta.url)));
const require = createRequire(path.join(root, 'tools', 'report', 'node_modules', 'noop.js'));
const { chromium } = require('playwright-core');

const browser = await chromium.launch({
  executablePath: process.env.UUVSMC_CHROMIUM || '/usr/bin/chromium',
  args: ['--no-sandbox', '--use-angle=swiftshader', '--enable-unsafe-swiftshader'],
});
const median = (v) => [...v].sort((a, b) => a - b)[Math.floor(v.length / 2)];
for (const file of process.argv.slice(2)) {
  const loads = [];
  const renders = [];
  for (let i = 0; i < 3; ++i) {
    const page = await browser.newPage({ viewport: { width: 1280, height: 900 } });
    const t0 = performance.now();
    await page.goto('file://' + path.resolve(file), { waitUntil: 'load' });
    loads.push(performance.now() - t0);
    await page.waitForSelector('body[data-rendered]', { timeout: 600000 });
    renders.push(performance.now() - t0);
    await page.close();
  }
  console.log(`${file}: load ${median(loads).toFixed(0)} ms, every figure drawn ${median(renders).toFixed(0)} ms ` +
              `(median of 3)`);
}
await browser.close();
