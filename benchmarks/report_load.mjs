// How fast a report page becomes interactive in headless Chromium (docs/report.md "Sizes and times"). For each page,
// from navigation: the load event, the first figure drawn (body's data-first-figure-ms), body[data-interactive] (the
// figures of the first screen drawn, data-interactive-ms: the page answers input; the others are drawn as they near
// the viewport), and every figure drawn
// (window.uuvsmcRenderAll() called at data-interactive, until body[data-rendered]); median of 3 fresh pages. First
// the floors: a blank page, and per plotly.js bundle a report embeds (basic, cartesian, gl3d from
// tools/report/node_modules) a page holding only that bundle, to its load event. A benchmark, never a test gate.
//   node benchmarks/report_load.mjs out/reproduce/report.html [more.html ...]
// Environment: UUVSMC_CHROMIUM (default /usr/bin/chromium).
import fs from 'node:fs';
import os from 'node:os';
import { createRequire } from 'node:module';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

const root = path.dirname(path.dirname(fileURLToPath(import.meta.url)));
const modules = path.join(root, 'tools', 'report', 'node_modules');
const require = createRequire(path.join(modules, 'noop.js'));
const { chromium } = require('playwright-core');

const browser = await chromium.launch({
  executablePath: process.env.UUVSMC_CHROMIUM || '/usr/bin/chromium',
  args: ['--no-sandbox', '--use-angle=swiftshader', '--enable-unsafe-swiftshader'],
});
const median = (v) => [...v].sort((a, b) => a - b)[Math.floor(v.length / 2)];
const ms = (v) => `${median(v).toFixed(0)} ms`;

// The floors: a blank page, and each bundle alone, inline as in a report.
const scratch = fs.mkdtempSync(path.join(os.tmpdir(), 'uuvsmc-load-'));
const floors = [['blank page', '']];
for (const bundle of ['basic', 'cartesian', 'gl3d']) {
  floors.push([`plotly.js ${bundle} only`, fs.readFileSync(
    path.join(modules, `plotly.js-${bundle}-dist-min`, `plotly-${bundle}.min.js`), 'utf8')]);
}
for (const [name, js] of floors) {
  const floor = path.join(scratch, 'floor.html');
  fs.writeFileSync(floor, '<!DOCTYPE html><html><head><meta charset="utf-8"><script>\n' + js +
    '\n</script></head><body></body></html>\n');
  const loads = [];
  for (let i = 0; i < 3; ++i) {
    const page = await browser.newPage({ viewport: { width: 1280, height: 900 } });
    const t0 = performance.now();
    await page.goto('file://' + floor, { waitUntil: 'load' });
    loads.push(performance.now() - t0);
    await page.close();
  }
  console.log(`floor (${name}, ${(fs.statSync(floor).size / 1e6).toFixed(2)} MB): load ${ms(loads)} (median of 3)`);
}
fs.rmSync(scratch, { recursive: true, force: true });

for (const file of process.argv.slice(2)) {
  const loads = [];
  const firsts = [];
  const interactives = [];
  const renders = [];
  let counts = '';
  for (let i = 0; i < 3; ++i) {
    const page = await browser.newPage({ viewport: { width: 1280, height: 900 } });
    const t0 = performance.now();
    await page.goto('file://' + path.resolve(file), { waitUntil: 'load' });
    loads.push(performance.now() - t0);
    await page.waitForSelector('body[data-interactive]', { state: 'attached', timeout: 600000 });
    // The page's own clock (ms since navigation) for the first figure and the first screen.
    interactives.push(Number(await page.evaluate(() => document.body.dataset.interactiveMs)));
    const drawn = await page.evaluate(() => document.querySelectorAll('.plot.js-plotly-plot').length);
    await page.evaluate(() => window.uuvsmcRenderAll());
    await page.waitForSelector('body[data-rendered]', { state: 'attached', timeout: 600000 });
    renders.push(performance.now() - t0);
    firsts.push(Number(await page.evaluate(() => document.body.dataset.firstFigureMs)));
    counts = `${drawn} of ${await page.evaluate(() => document.body.dataset.rendered)} figures at interactive`;
    await page.close();
  }
  const bundle = fs.readFileSync(file, 'utf8').match(/<script id="uuvsmc-plotly" data-bundle="([a-z0-9]+)">/);
  console.log(`${file} (${(fs.statSync(file).size / 1e6).toFixed(1)} MB, plotly.js ${bundle ? bundle[1] : '?'}): load ${ms(loads)}, first figure ` +
              `${ms(firsts)}, interactive ${ms(interactives)} (${counts}), every figure drawn ${ms(renders)} ` +
              '(median of 3)');
}
await browser.close();
