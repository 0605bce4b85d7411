// The report pages the browser tests open (tests/report/browser.test.mjs in Chromium, firefox.test.mjs in
// Firefox), made by the uuvsmc executable in a scratch folder, and the CSV reader both use to check them.
import assert from 'node:assert/strict';
import { spawnSync } from 'node:child_process';
import fs from 'node:fs';
import { createRequire } from 'node:module';
import path from 'node:path';

/// The tests' environment (set by ctest): UUVSMC_CLI (the uuvsmc executable), UUVSMC_REPORT_WORK (a scratch
/// folder) and UUVSMC_NODE_MODULES (tools/report/node_modules), with a `require` that loads from the latter.
export function testEnvironment() {
  const cli = process.env.UUVSMC_CLI;
  const work = process.env.UUVSMC_REPORT_WORK;
  const modules = process.env.UUVSMC_NODE_MODULES;
  assert.ok(cli && work && modules, 'UUVSMC_CLI, UUVSMC_REPORT_WORK and UUVSMC_NODE_MODULES must be set');
  return { cli, work, require: createRequire(path.join(modules, 'noop.js')) };
}

/// The fixtures of `cli` (the uuvsmc executable) in `work` (a scratch folder, emptied by clean()).
export function fixtures(cli, work) {
  /// Runs uuvsmc in `work`; asserts its exit code.
  function run(args, expectCode = 0) {
    const r = spawnSync(cli, args, { cwd: work, encoding: 'utf8', maxBuffer: 1 << 28 });
    assert.equal(r.status, expectCode, `uuvsmc ${args.join(' ')}: exit ${r.status}\n${r.stderr}`);
    return r;
  }

  /// A numeric CSV of `work` (header row) as { names, cols: Map(name -> Float64Array), rows }.
  function readCsv(file) {
    const lines = fs.readFileSync(path.join(work, file), 'utf8').split('\n');
    assert.equal(lines.pop(), '', `${file} ends with a newline`);
    const names = lines[0].split(',');
    const rows = lines.length - 1;
    const cols = new Map(names.map((n) => [n, new Float64Array(rows)]));
    for (let r = 0; r < rows; ++r) {
      const f = lines[r + 1].split(',');
      assert.equal(f.length, names.length, `${file} line ${r + 2}`);
      names.forEach((n, c) => { cols.get(n)[r] = f[c] === '' ? NaN : Number(f[c]); });
    }
    return { names, cols, rows };
  }

  return {
    run,
    readCsv,
    clean() {
      fs.rmSync(work, { recursive: true, force: true });
      fs.mkdirSync(work, { recursive: true });
    },
    /// sim/report.html: 5 s of paper-s2 (ESHSMO), 1001 rows, the sliding variable logged.
    simulate() {
      run(['simulate', 'paper-s2', '--t-end', '5', '--csv-every', '5', '--log-sliding', '--out', 'sim']);
      run(['report', 'sim']);
    },
    /// repro/report.html: reproduce --quick (20 s runs).
    reproduceQuick() { run(['reproduce', '--quick', '--out', 'repro']); },
    /// verify.html and audit.html: verify --json in certify and in audit mode.
    verify() {
      const certify = run(['verify', '--json']);
      fs.writeFileSync(path.join(work, 'verify.json'), certify.stdout);
      run(['report', 'verify.json']);
      const audit = spawnSync(cli, ['verify', '--mode', 'audit', '--json'], { cwd: work, encoding: 'utf8' });
      assert.ok(audit.status === 0 || audit.status === 1, audit.stderr);
      fs.writeFileSync(path.join(work, 'audit.json'), audit.stdout);
      run(['report', 'audit.json']);
    },
    /// camp/report.html: a 6-sample campaign of 2 s paper-s1 runs (mass and initial heading varied, envelope).
    campaign() {
      fs.writeFileSync(path.join(work, 'tiny.yaml'), [
        'campaign:',
        '  name: tiny',
        '  base: { scenario: paper-s1, controller: fstsmc, observer: none, gains: paper, integrator: rk4, t_end: 2 }',
        '  samples: 6',
        '  seed: 3',
        '  vary:',
        '    plant.mass: { relative_uniform: 0.1 }',
        '    eta0[5]: { uniform: [-30, 30] }',
        '  record: [rmse, saturation_fraction, status, envelope]',
        '',
      ].join('\n'));
      run(['campaign', 'tiny.yaml', '--out', 'camp']);
      run(['report', 'camp']);
    },
    /// tune/audit.html and tune/obs.html: tune --history, an audit run (projection and solve phases, constraint
    /// rows) reported through its gains file, an observer run through its history file; bench.html: the committed
    /// benchmark results of `repo`.
    tuneAndBenchmarks(repo) {
      fs.mkdirSync(path.join(work, 'tune'));
      run(['tune', '--objective', 'bound', '--constraints', 'audit', '--history', '--quiet', '--out', 'tune/audit.yaml']);
      run(['report', 'tune/audit.yaml']);
      run(['tune', '--tune', 'observer', '--history', '--quiet', '--out', 'tune/obs.yaml']);
      run(['report', 'tune/obs.yaml.history.json', '--out', 'tune/obs.html']);
      run(['report', path.join(repo, 'benchmarks', 'results'), '--out', 'bench.html']);
    },
  };
}
