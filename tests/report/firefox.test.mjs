// The report in Firefox (docs/report.md "Tests"), ctest report_firefox, label report: Debian's firefox-esr
// (/usr/bin/firefox-esr, or UUVSMC_FIREFOX) headless, driven over WebDriver BiDi by puppeteer-core (pinned in
// tools/report/package-lock.json). For a simulate, a reproduce --quick and a campaign report (the fixtures of
// browser.test.mjs, tests/report/fixtures.mjs): the page loads from file:// with every other request aborted (and
// none made) and no console error; every figure of the page's data document is drawn with its number of traces
// (the traces plotly drew: its SVG trace groups, a WebGL scene for the 3D paths); the embedded bundle registers
// every trace type; sampled points of traces equal the rows of the CSV they name.
//
// Environment: UUVSMC_CLI (the uuvsmc executable), UUVSMC_REPORT_WORK (a scratch folder, emptied first),
// UUVSMC_NODE_MODULES (tools/report/node_modules).
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';

import { fixtures, testEnvironment } from './fixtures.mjs';

const { cli, work, require } = testEnvironment();
const firefoxPath = process.env.UUVSMC_FIREFOX || '/usr/bin/firefox-esr';
const puppeteer = require('puppeteer-core');

const fx = fixtures(cli, work);
let browser;

before(async () => {
  fx.clean();
  fx.simulate();
  fx.reproduceQuick();
  fx.campaign();
  browser = await puppeteer.launch({
    browser: 'firefox',
    executablePath: firefoxPath,
    headless: true,
    // Offline: no proxy lookup, no update, telemetry or captive-portal checks (requests are also intercepted).
    extraPrefsFirefox: { 'network.proxy.type': 0, 'network.captive-portal-service.enabled': false,
                         'app.update.enabled': false, 'toolkit.telemetry.enabled': false },
  });
});

after(async () => { if (browser) await browser.close(); });

/// The data document the page carries (read from the file by node, not by the browser).
function dataDocument(file) {
  const html = fs.readFileSync(path.join(work, file), 'utf8');
  const open = '<script id="uuvsmc-data" type="application/json">';
  const begin = html.indexOf(open);
  assert.ok(begin >= 0, `${file}: a data document`);
  return JSON.parse(html.slice(begin + open.length, html.indexOf('</script>', begin)));
}

/// Opens a report with the network blocked, draws every figure; returns { figures, expected } with each drawn
/// figure's traces and what plotly drew of them, and each figure of the data document with its trace count.
async function openReport(file) {
  const page = await browser.newPage();
  await page.setViewport({ width: 1280, height: 900 });
  const url = 'file://' + path.join(work, file);
  const requests = [];
  const errors = [];
  await page.setRequestInterception(true);
  page.on('request', (r) => {
    if (r.url() === url) return r.continue();
    requests.push(r.url());
    return r.abort();
  });
  page.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
  page.on('pageerror', (e) => errors.push(String(e)));
  await page.goto(url, { waitUntil: 'load' });
  await page.waitForSelector('body[data-interactive]', { timeout: 120000 });
  await page.evaluate(() => window.uuvsmcRenderAll());
  await page.waitForSelector('body[data-rendered]', { timeout: 120000 });
  const figures = await page.evaluate(() => {
    const registered = Object.keys(Plotly.PlotSchema.get().traces);
    const out = {};
    for (const gd of document.querySelectorAll('.plot')) {
      out[gd.id] = {
        traces: gd.data.map((t) => ({ name: t.name, type: t.type, x: t.x, y: t.y, meta: t.meta })),
        full: gd._fullData.length,
        // Plotly's drawn trace groups in the SVG (scatter, bar, histogram) and its WebGL scene (scatter3d).
        svgTraces: gd.querySelectorAll('.cartesianlayer g.trace').length,
        scenes: gd.querySelectorAll('.gl-container canvas').length,
        registered: gd.data.every((t) => registered.includes(t.type || 'scatter')),
      };
    }
    return out;
  });
  await page.close();
  assert.deepEqual(errors, [], `${file}: no console error`);
  assert.deepEqual(requests, [], `${file}: no request left the page`);
  const expected = {};
  for (const section of dataDocument(file).sections) {
    for (const item of section.items || []) {
      if (item.figure) expected[item.figure.id] = item.figure.traces;
    }
  }
  assert.deepEqual(Object.keys(figures).sort(), Object.keys(expected).sort(), `${file}: every figure drawn`);
  for (const [id, traces] of Object.entries(expected)) {
    const f = figures[id];
    assert.equal(f.traces.length, traces.length, `${id}: traces`);
    assert.equal(f.full, traces.length, `${id}: traces plotly laid out`);
    assert.ok(f.registered, `${id}: every trace type registered by the page's bundle`);
    const flat = traces.filter((t) => t.type !== 'scatter3d').length;
    assert.equal(f.svgTraces, flat, `${id}: trace groups drawn in the SVG`);
    if (flat < traces.length) assert.ok(f.scenes >= 1, `${id}: a WebGL scene drawn`);
  }
  return figures;
}

/// Sampled points of a trace drawn from `csvFile`: each (x, y) is the row of the CSV with that time.
function checkSamples(trace, csvFile, column) {
  const table = fx.readCsv(csvFile);
  const time = table.cols.get('t');
  const values = table.cols.get(column);
  assert.ok(values, `${column} is a column of ${csvFile}`);
  const n = trace.x.length;
  assert.ok(n > 10, `${trace.name}: points`);
  for (const j of [0, 1, Math.floor(n / 3), Math.floor(n / 2), n - 1]) {
    const r = time.indexOf(trace.x[j]);
    assert.ok(r >= 0, `${trace.name}: point ${j} (t = ${trace.x[j]}) is a row of ${csvFile}`);
    assert.equal(trace.y[j], values[r], `${trace.name}: value at t = ${trace.x[j]}`);
  }
}

test('simulate report in Firefox: every figure with its traces, the error as trajectory.csv', async () => {
  const figures = await openReport('sim/report.html');
  assert.equal(Object.keys(figures).length, 8);
  assert.deepEqual(figures['fig-error'].traces.map((t) => t.name),
    ['e_x', 'e_y', 'e_z', 'e_phi_deg', 'e_theta_deg', 'e_psi_deg']);
  assert.equal(figures['fig-trajectory-3d'].traces[1].type, 'scatter3d');
  for (const t of figures['fig-error'].traces) checkSamples(t, 'sim/trajectory.csv', t.name);
  // Every row shown (1001 rows): the points are the CSV's rows in order.
  assert.equal(figures['fig-error'].traces[0].x.length, fx.readCsv('sim/trajectory.csv').rows);
});

test('reproduce --quick report in Firefox: Figs. 3-16 counterparts, decimated traces as the CSVs', async () => {
  const figures = await openReport('repro/report.html');
  for (const id of ['fig-3', 'fig-4', 'fig-5', 'fig-6', 'fig-7', 'fig-8', 'fig-9', 'fig-10', 'fig-11', 'fig-13',
    'fig-15', 'fig-16']) {
    assert.ok(figures[id], `${id} present`);
  }
  assert.equal(figures['fig-3'].traces.length, 3);
  const [fst, sti] = figures['fig-4'].traces;
  assert.deepEqual([fst.name, sti.name], ['FSTSMC e_x', 'STISMC e_x']);
  assert.deepEqual([fst.meta.source, sti.meta.source], ['repro/s1-fstsmc/trajectory.csv', 'repro/s1-stismc/trajectory.csv']);
  checkSamples(fst, fst.meta.source, 'e_x');
  checkSamples(sti, sti.meta.source, 'e_x');
});

test('campaign report in Firefox: the envelope as envelope.csv, the histograms as results.csv', async () => {
  const figures = await openReport('camp/report.html');
  const env = figures['fig-envelope'].traces;
  assert.equal(env.length, 36);
  for (const i of [3, 9, 34]) checkSamples(env[i], 'camp/envelope.csv', env[i].meta.column);
  const lines = fs.readFileSync(path.join(work, 'camp/results.csv'), 'utf8').trim().split('\n');
  const header = lines[0].split(',');
  const rmse = lines.slice(1).map((l) => l.split(',')).filter((r) => r[header.indexOf('status')] === 'ok')
    .map((r) => Number(r[header.indexOf('rmse_x')]));
  assert.equal(rmse.length, 6);
  assert.deepEqual(figures['fig-hist-rmse_x'].traces[0].x, rmse);
});
