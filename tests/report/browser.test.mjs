// Browser tests of `uuvsmc report` (docs/report.md), ctest label report: headless Chromium from Debian
// (/usr/bin/chromium, or UUVSMC_CHROMIUM) driven by playwright-core (pinned in tools/report/package-lock.json).
// For a simulate, a reproduce --quick, a verify --json (certify and audit) and a small campaign report: the page
// loads with every request other than the file itself aborted (and none is made) and no console error; every
// expected figure is present with its trace names; every point of every time-series trace is a row of the CSV it
// names (times and values equal), a trace of a short series has exactly the CSV's rows, a decimated one keeps the
// column's global min and max; Table 2/3 cells equal tables.json; verify's conditions are listed failing first with
// the JSON's margins; a campaign's histograms hold the ok samples of results.csv, its envelope figure the P5, P50,
// P95, min, max and nominal columns of envelope.csv. Each page embeds the expected plotly.js bundle (basic,
// cartesian or gl3d: its <script id="uuvsmc-plotly"> marker and banner, and the trace types it registers), and
// every trace type on the page is registered. A screenshot of each report is
// written to UUVSMC_REPORT_WORK/screenshots/.
//
// Environment: UUVSMC_CLI (the uuvsmc executable), UUVSMC_REPORT_WORK (a scratch folder, emptied first),
// UUVSMC_NODE_MODULES (tools/report/node_modules).
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

import { fixtures, testEnvironment } from './fixtures.mjs';

const { cli, work, require } = testEnvironment();
const chromiumPath = process.env.UUVSMC_CHROMIUM || '/usr/bin/chromium';
const { chromium } = require('playwright-core');

const repo = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..', '..');
const BUCKETS = 500;  // report::ReportOptions::buckets
let browser;

const fx = fixtures(cli, work);
const { run, readCsv } = fx;

/// The trace types each of plotly's partial bundles registers (Plotly.PlotSchema.get().traces, read once by hand
/// from plotly.js-basic-dist-min 4.1.2, -cartesian-dist-min 4.1.1, -gl3d-dist-min 4.1.1).
const BUNDLE_TRACES = {
  basic: ['bar', 'pie', 'scatter'],
  cartesian: ['bar', 'box', 'contour', 'heatmap', 'histogram', 'histogram2d', 'histogram2dcontour', 'image', 'pie',
              'scatter', 'scatterternary', 'violin'],
  gl3d: ['cone', 'isosurface', 'mesh3d', 'scatter', 'scatter3d', 'streamtube', 'surface', 'volume'],
};

/// Opens a report with the network blocked; returns { page, requests, errors, figures }. `bundle`: the plotly.js
/// bundle the page must embed.
async function openReport(file, shot, bundle) {
  const context = await browser.newContext({ viewport: { width: 1280, height: 900 } });
  const page = await context.newPage();
  const url = 'file://' + path.join(work, file);
  const requests = [];
  const errors = [];
  await context.route('**/*', (route) => {
    const u = route.request().url();
    if (u === url) return route.continue();
    requests.push(u);
    return route.abort();
  });
  page.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
  page.on('pageerror', (e) => errors.push(String(e)));
  await page.goto(url, { waitUntil: 'load' });
  // Lazy rendering: the first screen's figures first (data-interactive), the rest as they near the viewport; the
  // page's hook draws every figure, so every assertion below runs on all of them.
  await page.waitForSelector('body[data-interactive]', { timeout: 240000 });
  const atInteractive = await page.evaluate(() => document.querySelectorAll('.plot.js-plotly-plot').length);
  await page.evaluate(() => window.uuvsmcRenderAll());
  await page.waitForSelector('body[data-rendered]', { timeout: 240000 });
  const figures = await page.evaluate(() => {
    const out = {};
    for (const gd of document.querySelectorAll('.plot')) {
      out[gd.id] = gd.data.map((t) => ({ name: t.name, type: t.type, x: t.x, y: t.y, z: t.z, meta: t.meta,
        error_y: t.error_y, error_x: t.error_x, yaxis: t.yaxis, layoutYType: (gd.layout.yaxis || {}).type }));
    }
    return out;
  });
  fs.mkdirSync(path.join(work, 'screenshots'), { recursive: true });
  // The whole page up to 6000 px (the reproduce page is far longer; its figures are checked above).
  const height = await page.evaluate(() => document.documentElement.scrollHeight);
  await page.screenshot({ path: path.join(work, 'screenshots', shot + '.png'), fullPage: true,
    clip: { x: 0, y: 0, width: 1280, height: Math.min(height, 6000) } });
  const rendered = await page.evaluate(() => document.body.dataset.rendered);
  assert.equal(Number(rendered), Object.keys(figures).length, 'every figure rendered');
  assert.deepEqual(errors, [], 'no console error');
  assert.deepEqual(requests, [], 'no request left the page');
  // The embedded bundle: its marker, its banner, the trace types it registers; every trace type of the page among them.
  const embedded = await page.evaluate(() => {
    const script = document.getElementById('uuvsmc-plotly');
    return { bundle: script.dataset.bundle, banner: script.textContent.slice(0, 200),
             registered: Object.keys(Plotly.PlotSchema.get().traces).sort() };
  });
  assert.equal(embedded.bundle, bundle, `${file} embeds the ${bundle} bundle`);
  assert.ok(embedded.banner.includes(`plotly.js (${bundle} - minified) v`), embedded.banner);
  assert.deepEqual(embedded.registered, BUNDLE_TRACES[bundle]);
  const types = new Set(Object.values(figures).flatMap((traces) => traces.map((t) => t.type)));
  assert.ok(types.size > 0);
  for (const type of types) assert.ok(embedded.registered.includes(type), `${file}: trace type ${type} registered`);
  return { page, context, figures, atInteractive };
}

const csvCache = new Map();
function csv(file) {
  if (!csvCache.has(file)) csvCache.set(file, readCsv(file));
  return csvCache.get(file);
}

/// Every point of a time-series trace is a row of its CSV; returns the number of traces checked.
function checkSeries(figures) {
  let checked = 0;
  for (const [id, traces] of Object.entries(figures)) {
    for (const t of traces) {
      if (t.type !== 'scatter' || !t.meta || !t.meta.source || !t.meta.source.endsWith('trajectory.csv')) continue;
      const table = csv(t.meta.source);
      const time = table.cols.get('t');
      const [a, b] = t.meta.column.split(' - ');
      const ya = table.cols.get(a);
      const yb = b === undefined ? null : table.cols.get(b);
      assert.ok(ya && (b === undefined || yb), `${id}: ${t.meta.column} is a column of ${t.meta.source}`);
      const value = (r) => (yb ? ya[r] - yb[r] : ya[r]);
      assert.equal(t.meta.rows, table.rows, `${id} ${t.name}: rows`);
      assert.equal(t.x.length, t.meta.kept, `${id} ${t.name}: points`);
      if (table.rows <= 2 * BUCKETS + 2) assert.equal(t.x.length, table.rows, `${id} ${t.name}: every row`);
      else assert.ok(t.x.length <= 2 * BUCKETS + 2, `${id} ${t.name}: at most 2 buckets + 2 points`);
      let r = 0;
      for (let j = 0; j < t.x.length; ++j) {
        while (r < table.rows && time[r] !== t.x[j]) ++r;  // times ascend: each point is a later row
        assert.ok(r < table.rows, `${id} ${t.name}: point ${j} (t = ${t.x[j]}) is a row of the CSV`);
        const v = value(r);
        if (Number.isNaN(v)) assert.equal(t.y[j], null, `${id} ${t.name}: NaN at t = ${t.x[j]}`);
        else assert.equal(t.y[j], v, `${id} ${t.name}: value at t = ${t.x[j]}`);
        ++r;
      }
      let lo = Infinity;
      let hi = -Infinity;
      for (let i = 0; i < table.rows; ++i) {
        const v = value(i);
        if (Number.isFinite(v)) { lo = Math.min(lo, v); hi = Math.max(hi, v); }
      }
      const shown = t.y.filter((v) => v !== null);
      assert.equal(Math.min(...shown), lo, `${id} ${t.name}: global minimum kept`);
      assert.equal(Math.max(...shown), hi, `${id} ${t.name}: global maximum kept`);
      ++checked;
    }
  }
  return checked;
}

function names(figures, id) {
  assert.ok(figures[id], `figure ${id} present`);
  return figures[id].map((t) => t.name);
}

const DOF_ERRORS = ['e_x', 'e_y', 'e_z', 'e_phi_deg', 'e_theta_deg', 'e_psi_deg'];

before(async () => {
  fx.clean();
  fx.simulate();
  fx.reproduceQuick();
  fx.verify();
  fx.campaign();
  fx.tuneAndBenchmarks(repo);
  browser = await chromium.launch({
    executablePath: chromiumPath,
    args: ['--no-sandbox', '--use-angle=swiftshader', '--enable-unsafe-swiftshader'],
  });
});

after(async () => { if (browser) await browser.close(); });

test('simulate report: every figure, every trace a CSV column, every row shown', async () => {
  const { figures, context, atInteractive } = await openReport('sim/report.html', 'simulate', 'gl3d');
  // Lazy: the first screen's figures (the 3D path at the top) drawn first, the rest after.
  assert.ok(atInteractive >= 1 && atInteractive < Object.keys(figures).length, `at interactive: ${atInteractive}`);
  assert.deepEqual(names(figures, 'fig-trajectory-3d'), ['reference η_d', 'vehicle η']);
  assert.deepEqual(names(figures, 'fig-pose'),
    ['x', 'x_d', 'y', 'y_d', 'z', 'z_d', 'phi_deg', 'phi_deg_d', 'theta_deg', 'theta_deg_d', 'psi_deg', 'psi_deg_d']);
  assert.deepEqual(names(figures, 'fig-error'), DOF_ERRORS);
  assert.deepEqual(names(figures, 'fig-thrust'), ['u1', 'u2', 'u3', 'u4', 'u5', 'u6', 'u7', 'u8']);
  assert.equal(names(figures, 'fig-tau').length, 12);
  assert.equal(names(figures, 'fig-observer-current').length, 12);
  assert.equal(names(figures, 'fig-observer-disturbance').length, 12);
  assert.deepEqual(names(figures, 'fig-sliding'), ['s_1', 's_2', 's_3', 's_4_deg_s', 's_5_deg_s', 's_6_deg_s']);
  const table = csv('sim/trajectory.csv');
  assert.equal(table.rows, 1001);
  assert.equal(checkSeries(figures), 12 + 6 + 8 + 12 + 12 + 12 + 6);
  // The 3D path: every row (1001 ≤ 4000 points), x/y/z equal to the CSV.
  const path3d = figures['fig-trajectory-3d'][1];
  assert.equal(path3d.x.length, table.rows);
  for (const j of [0, 1, 500, 1000]) {
    assert.equal(path3d.x[j], table.cols.get('x')[j]);
    assert.equal(path3d.y[j], table.cols.get('y')[j]);
    assert.equal(path3d.z[j], table.cols.get('z')[j]);
  }
  await context.close();
});

test('reproduce report: Figs. 3-16 counterparts, and Tables 2 and 3 equal tables.json', async () => {
  const { page, figures, context, atInteractive } = await openReport('repro/report.html', 'reproduce', 'gl3d');
  // Lazy: interactive once the first screen is drawn (Tables 2 and 3 there), before the figures further down.
  assert.ok(atInteractive < Object.keys(figures).length,
    `figures drawn at data-interactive: ${atInteractive} of ${Object.keys(figures).length}`);
  for (const id of ['fig-3', 'fig-4', 'fig-5', 'fig-6', 'fig-7', 'fig-8', 'fig-9', 'fig-10', 'fig-11', 'fig-13',
    'fig-15', 'fig-16']) {
    assert.ok(figures[id], `${id} present`);
  }
  assert.deepEqual(names(figures, 'fig-3'), ['reference η_d', 'FSTSMC (s1-fstsmc)', 'STISMC (s1-stismc)']);
  assert.deepEqual(names(figures, 'fig-4').slice(0, 2), ['FSTSMC e_x', 'STISMC e_x']);
  assert.deepEqual(names(figures, 'fig-8').slice(0, 2), ['ESHSMO-FSTSMC x', 'FFTESO-FSTSMC x']);
  assert.deepEqual(names(figures, 'fig-13'), ['psi_deg', 'psi_deg_d', 'z', 'z_d']);
  // 20 s at every 10th sample of 1 ms: 2001 rows per run, decimated to at most 1002 points per trace.
  assert.equal(csv('repro/s1-fstsmc/trajectory.csv').rows, 2001);
  const checked = checkSeries(figures);
  assert.ok(checked >= 12 + 16 + 12 + 12 + 12 + 12 + 16 + 4 + 14, `series checked: ${checked}`);
  const tables = JSON.parse(fs.readFileSync(path.join(work, 'repro/tables.json'), 'utf8'));
  for (const table of ['2', '3']) {
    const cells = tables.cells.filter((c) => c.table === table);
    const shown = await page.evaluate((id) => Array.from(document.querySelectorAll(`#${id} td[data-paper]`))
      .map((td) => ({ ...td.dataset, cls: td.className })), `table-${table}`);
    assert.equal(shown.length, cells.length, `table ${table}: cells`);
    cells.forEach((c, i) => {
      const s = shown[i];
      assert.equal(Number(s.paper), c.paper, `table ${table} cell ${i} paper`);
      assert.equal(s.ours === 'null' ? null : Number(s.ours), c.ours, `table ${table} cell ${i} ours`);
      assert.equal(s.rel === 'null' ? null : Number(s.rel), c.relative_difference, `table ${table} cell ${i} rel`);
      assert.equal(s.dof, c.dof);
      const a = c.relative_difference === null ? null : Math.abs(c.relative_difference);
      const expected = a === null ? 'na' : a <= 0.1 ? 'dev-low' : a <= 0.5 ? 'dev-mid' : 'dev-high';
      assert.equal(s.cls, expected, `table ${table} cell ${i} colour`);
    });
  }
  const size = fs.statSync(path.join(work, 'repro/report.html')).size;
  assert.ok(size < 15e6, `reproduce report ${size} bytes`);
  await context.close();
});

for (const [file, shot] of [['verify.html', 'verify-certify'], ['audit.html', 'verify-audit']]) {
  test(`verify report (${shot}): every condition with its margin, failing first`, async () => {
    const { page, figures, context } = await openReport(file, shot, 'basic');
    const j = JSON.parse(fs.readFileSync(path.join(work, file.replace('.html', '.json')), 'utf8'));
    const groups = j.mode === 'certify'
      ? j.theorems.map((t) => ({ id: `table-${t.id}`, items: t.conditions, ok: (c) => c.verdict === 'proven' }))
      : [{ id: 'table-checks', items: j.checks, ok: (c) => c.holds }];
    let bars = 0;
    for (const g of groups) {
      const rows = await page.evaluate((id) => Array.from(document.querySelectorAll(`#${id} tr`)).slice(1)
        .map((tr) => ({ id: tr.cells[0].textContent, margin: tr.querySelector('td[data-margin]').dataset.margin })),
      g.id);
      assert.equal(rows.length, g.items.length, `${g.id}: every condition`);
      const failing = g.items.filter((c) => !g.ok(c));
      const ordered = [...failing, ...g.items.filter(g.ok)];
      rows.forEach((r, i) => {
        assert.equal(r.id, ordered[i].id, `${g.id} row ${i}`);
        assert.equal(r.margin === 'null' ? null : Number(r.margin), ordered[i].margin ?? null, `${g.id} row ${i}`);
      });
      bars += g.items.length;
    }
    assert.equal(figures['fig-margins'].reduce((n, t) => n + t.x.length, 0), bars);
    await context.close();
  });
}

test('campaign report: the envelope of envelope.csv, histograms of the ok samples, metrics against each varied parameter', async () => {
  const { page, figures, context } = await openReport('camp/report.html', 'campaign', 'cartesian');
  const lines = fs.readFileSync(path.join(work, 'camp/results.csv'), 'utf8').trim().split('\n');
  const header = lines[0].split(',');
  const rows = lines.slice(1).map((l) => l.split(','));  // no quoted fields: every sample is ok
  const col = (n) => rows.filter((r) => r[header.indexOf('status')] === 'ok').map((r) => Number(r[header.indexOf(n)]));
  assert.deepEqual(figures['fig-hist-rmse_x'][0].x, col('rmse_x'));
  assert.deepEqual(figures['fig-hist-saturation_fraction'][0].x, col('saturation_fraction'));
  for (const p of ['plant.mass', 'eta0[5]']) {
    const f = figures[`fig-vs-${p}`];
    assert.ok(f, `fig-vs-${p}`);
    assert.equal(f.length, 7);  // rmse x..psi, saturation_fraction
    assert.deepEqual(f[0].x, col(p));
    assert.deepEqual(f[0].y, col('rmse_x'));
  }
  const summary = JSON.parse(fs.readFileSync(path.join(work, 'camp/summary.json'), 'utf8'));
  // The envelope: per DOF min, P5, P95 (filled down to P5), P50, max and the nominal run, every point a row of
  // envelope.csv.
  const env = csv('camp/envelope.csv');
  assert.equal(env.rows, summary.envelope.buckets);
  const fig = figures['fig-envelope'];
  assert.ok(fig, 'fig-envelope');
  assert.equal(fig.length, 36);
  const dofs = ['x', 'y', 'z', 'phi', 'theta', 'psi'];
  fig.forEach((t, i) => {
    const column = `${dofs[Math.floor(i / 6)]}_${['min', 'p5', 'p95', 'p50', 'max', 'nominal'][i % 6]}`;
    assert.equal(t.meta.column, column, `trace ${i}`);
    assert.deepEqual(t.x, Array.from(env.cols.get('t')), `${column}: times`);
    assert.deepEqual(t.y, Array.from(env.cols.get(column)), `${column}: values`);
  });
  assert.deepEqual(fig.slice(0, 6).map((t) => t.name), ['min', 'P5', 'P95', 'P50 (median)', 'max', 'nominal run']);
  const fills = await page.evaluate(() => document.getElementById('fig-envelope').data.map((t) => t.fill || ''));
  assert.deepEqual(fills.map((f, i) => [f, i % 6]).filter(([f]) => f === 'tonexty'), Array(6).fill(['tonexty', 2]),
    'six P5–P95 bands, each the P95 trace');
  const caption = await page.evaluate(() => document.querySelector('#box-fig-envelope .caption').textContent);
  assert.ok(caption.includes(`over the ${summary.envelope.samples} ok samples`), caption);
  assert.ok(caption.includes('type 7') && caption.includes(`${summary.envelope.buckets} equal time buckets`), caption);
  const replay = await page.evaluate(() => Array.from(document.querySelectorAll('#table-worst td.command'))
    .map((td) => td.textContent));
  assert.deepEqual(replay, summary.worst.map((w) => w.command));
  await context.close();
});

test('--figures: each figure as SVG, PNG and PDF, with the page\'s content', () => {
  run(['report', 'verify.json', '--out', 'verify-figures.html', '--figures', 'figs']);
  const svg = fs.readFileSync(path.join(work, 'figs', 'fig-margins.svg'), 'utf8');
  const png = fs.readFileSync(path.join(work, 'figs', 'fig-margins.png'));
  assert.ok(svg.startsWith('<svg'), 'an SVG document');
  const j = JSON.parse(fs.readFileSync(path.join(work, 'verify.json'), 'utf8'));
  assert.ok(svg.includes(j.theorems[0].conditions[0].id), 'the SVG names the conditions');
  assert.deepEqual([...png.subarray(0, 8)], [0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a], 'a PNG file');
  // The PDF: one page of the SVG's size (CSS px = 0.75 pt), printed by Chromium.
  const pdf = fs.readFileSync(path.join(work, 'figs', 'fig-margins.pdf')).toString('latin1');
  assert.ok(pdf.startsWith('%PDF-'), 'a PDF file');
  assert.equal((pdf.match(/\/Type\s*\/Page[^s]/g) || []).length, 1, 'one page');
  const box = pdf.match(/\/MediaBox\s*\[\s*0\s+0\s+([\d.]+)\s+([\d.]+)\s*\]/);
  const [w, h] = [Number(svg.match(/width="(\d+)"/)[1]), Number(svg.match(/height="(\d+)"/)[1])];
  assert.ok(box && Math.abs(Number(box[1]) - 0.75 * w) < 0.5 && Math.abs(Number(box[2]) - 0.75 * h) < 0.5,
    `MediaBox ${box && box.slice(1)} of the ${w} x ${h} px figure`);
  assert.deepEqual(fs.readdirSync(path.join(work, 'figs')).sort(),
    ['fig-margins.pdf', 'fig-margins.png', 'fig-margins.svg']);
});

/// The history figures of one solve equal its records: one trace per phase, x the iterations, y the field.
function checkHistory(figures, prefix, solve) {
  const phases = [...new Set(solve.history.map((r) => r.phase))];
  for (const [fig, field] of [['objective', 'objective'], ['constraint', 'constraint_violation']]) {
    const traces = figures[prefix + fig];
    assert.ok(traces, `${prefix}${fig} present`);
    assert.deepEqual(traces.map((t) => t.name), phases, `${prefix}${fig}: one trace per phase`);
    for (const t of traces) {
      const records = solve.history.filter((r) => r.phase === t.name);
      assert.deepEqual(t.x, records.map((r) => r.iteration), `${prefix}${fig} ${t.name}: iterations`);
      assert.deepEqual(t.y, records.map((r) => r[field]), `${prefix}${fig} ${t.name}: ${field}`);
    }
  }
  const positive = solve.history.some((r) => r.constraint_violation > 0);
  assert.equal(figures[prefix + 'constraint'][0].layoutYType, positive ? 'log' : 'linear');
}

/// The checks table lists the JSON's checks, failing first, with their verdicts.
async function checkChecks(page, id, solve) {
  const rows = await page.evaluate((tid) => Array.from(document.querySelectorAll(`#${tid} tr`)).slice(1)
    .map((tr) => [tr.cells[0].textContent, tr.cells[1].textContent]), id);
  const ordered = [...solve.checks.filter((c) => !c.holds), ...solve.checks.filter((c) => c.holds)];
  assert.deepEqual(rows, ordered.map((c) => [c.holds ? 'holds' : 'FAILS', c.text]));
}

test('tune report (audit, through the gains file): history, gains beside the paper\'s, checks', async () => {
  const { page, figures, context } = await openReport('tune/audit.html', 'tune-audit', 'basic');
  const j = JSON.parse(fs.readFileSync(path.join(work, 'tune/audit.yaml.history.json'), 'utf8'));
  const c = j.controller;
  assert.ok(c.history.some((r) => r.phase === 'projection') && c.history.some((r) => r.phase === 'solve'));
  checkHistory(figures, 'fig-', c);
  assert.equal(figures['fig-constraint'][0].layoutYType, 'log', 'audit constraints are violated on the way');
  // Grouped bars: 5 gains x (start, returned, paper), each the JSON's six values.
  const bars = figures['fig-gains'];
  assert.equal(bars.length, 15);
  for (const t of bars) {
    assert.equal(t.name, t.meta.which);
    assert.deepEqual(t.x, ['x', 'y', 'z', 'φ', 'θ', 'ψ']);
    assert.deepEqual(t.y, c.gains[t.meta.which][t.meta.gain], `${t.meta.which} ${t.meta.gain}`);
  }
  const table = await page.evaluate(() => Array.from(document.querySelectorAll('#table-gains tr')).slice(1)
    .map((tr) => ({ gain: tr.cells[0].textContent, ...tr.cells[3].dataset, ...tr.cells[4].dataset })));
  assert.equal(table.length, 31);
  assert.equal(Number(table[0].returned), c.gains.returned.m);
  assert.equal(Number(table[1 + 6 * 2 + 3].returned), c.gains.returned.K2[3], 'K2 of phi');
  assert.equal(Number(table[1 + 6 * 4 + 5].paper), c.gains.paper.K4[5], 'paper K4 of psi');
  await checkChecks(page, 'table-checks', c);
  const history = await page.evaluate(() => document.querySelectorAll('#table-history tr').length - 1);
  assert.equal(history, c.history.length);
  await context.close();
});

test('tune report (observer, the history file): history, ESHSMO gains, checks', async () => {
  const { page, figures, context } = await openReport('tune/obs.html', 'tune-observer', 'basic');
  const j = JSON.parse(fs.readFileSync(path.join(work, 'tune/obs.yaml.history.json'), 'utf8'));
  assert.equal(j.controller, undefined);
  checkHistory(figures, 'fig-observer-', j.observer);
  const bars = figures['fig-observer-gains'];
  assert.deepEqual(bars.map((t) => t.name), ['start', 'returned', 'paper']);
  for (const t of bars) {
    assert.deepEqual(t.y, ['beta1', 'beta2', 'beta3', 'l1', 'l2'].map((g) => j.observer.gains[t.name][g]));
  }
  await checkChecks(page, 'table-observer-checks', j.observer);
  await context.close();
});

test('benchmark report: every value equals report.json (medians, CV error bars, per integrator)', async () => {
  const { page, figures, context } = await openReport('bench.html', 'benchmarks', 'basic');
  const j = JSON.parse(fs.readFileSync(path.join(repo, 'benchmarks', 'results', 'report.json'), 'utf8'));
  const check = (t) => {
    const values = t.error_x ? t.x : t.y;
    const errors = (t.error_x || t.error_y).array;
    t.meta.benchmarks.forEach((name, i) => {
      const m = j.medians[name];
      assert.ok(m, `${name} is in report.json`);
      assert.equal(values[i], m.cpu_time_s, `${name}: median CPU time`);
      assert.equal(errors[i], m.cpu_time_cv * m.cpu_time_s, `${name}: error bar CV x median`);
    });
    return t.meta.benchmarks;
  };
  assert.deepEqual(check(figures['fig-control-step'][0]), ['ControlFixture/BM_ControlStepNaive',
    'ControlFixture/BM_ControlStep', 'ControlFixture/BM_LibmCallsOfLibraryPeriod',
    'ControlFixture/BM_TranscendentalFloor']);
  const runs = figures['fig-runs'];
  assert.deepEqual(runs.map((t) => t.name), ['rk4', 'cvode', 'arkode']);
  const shown = [];
  for (const t of runs) {
    const names = check(t);
    names.forEach((n, i) => {
      assert.ok(n.startsWith('BM_Run/') && n.includes('_' + t.name), n);
      assert.equal(n.replace('_' + t.name, ''), `BM_Run/${t.x[i]}`, `${n}: its scenario`);
    });
    shown.push(...names);
  }
  assert.deepEqual(shown.sort(), Object.keys(j.medians).filter((n) => n.startsWith('BM_Run/')).sort());
  const pieces = check(figures['fig-pieces'][0]);
  assert.equal(pieces.length + 4 + shown.length, Object.keys(j.medians).length);
  const cells = await page.evaluate(() => Array.from(document.querySelectorAll('#table-medians tr')).slice(1)
    .map((tr) => [tr.cells[0].textContent, Number(tr.cells[1].dataset.cpu), Number(tr.cells[2].dataset.real)]));
  const byName = Object.entries(j.medians).sort(([a], [b]) => (a < b ? -1 : a > b ? 1 : 0));  // the page's order
  assert.deepEqual(cells, byName.map(([n, m]) => [n, m.cpu_time_s, m.real_time_s]));
  const targets = await page.evaluate(() => Array.from(document.querySelectorAll('#table-targets tr')).slice(1)
    .map((tr) => [tr.cells[0].textContent, tr.cells[3].textContent]));
  assert.deepEqual(targets, j.targets.map((t) => [t.target, t.met ? 'met' : 'NOT met']));
  const machine = await page.evaluate(() => document.querySelector('#table-machine').textContent);
  assert.ok(machine.includes(j.machine.cpu_model) && machine.includes(j.machine.date));
  await context.close();
});

test('lazy rendering: a figure below the first screen is drawn when it is scrolled to, without the hook', async () => {
  const context = await browser.newContext({ viewport: { width: 1280, height: 900 } });
  const page = await context.newPage();
  await page.goto('file://' + path.join(work, 'sim/report.html'), { waitUntil: 'load' });
  await page.waitForSelector('body[data-interactive]', { timeout: 240000 });
  const last = await page.evaluate(() => Array.from(document.querySelectorAll('.plot')).pop().id);
  assert.equal(await page.evaluate((id) => document.getElementById(id).classList.contains('js-plotly-plot'), last),
    false, `${last} not drawn at first`);
  await page.evaluate((id) => document.getElementById(id).scrollIntoView(), last);
  await page.waitForSelector(`#${last}.js-plotly-plot`, { timeout: 120000 });
  await context.close();
});
