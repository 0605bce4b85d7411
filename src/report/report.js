// uuvsmc report: the renderer (inlined by WrapHtml after plotly.js). It reads the data document of
// <script id="uuvsmc-data" type="application/json"> (docs/report.md) and draws every section: figures with
// Plotly.newPlot, tables as HTML. Figures are drawn lazily (LazyFigures below): each as it approaches the viewport,
// one at a time, so the page is interactive once the first screen is drawn; body gets data-interactive when the
// figures of the first screen are drawn and data-rendered="N" once all N are (window.uuvsmcRenderAll() draws the
// rest at once: the tests' hook). With the page address ending in #export every figure is drawn at once and also
// rendered with Plotly.toImage (SVG and PNG) into <pre id="uuvsmc-export"> (uuvsmc report --figures reads it back).
(function () {
  'use strict';
  const doc = JSON.parse(document.getElementById('uuvsmc-data').textContent);
  const app = document.getElementById('app');
  const el = (tag, attrs, text) => {
    const e = document.createElement(tag);
    for (const [k, v] of Object.entries(attrs || {})) e.setAttribute(k, v);
    if (text !== undefined) e.textContent = text;
    return e;
  };
  const header = el('header');
  header.appendChild(el('h1', {}, doc.title));
  if (doc.subtitle) header.appendChild(el('p', { class: 'subtitle' }, doc.subtitle));
  if (doc.build) header.appendChild(el('p', { class: 'build' }, 'written by ' + doc.build));
  const nav = el('nav');
  header.appendChild(nav);
  app.appendChild(header);
  const figures = [];
  const lazy = LazyFigures(figures, location.hash === '#export');
  doc.sections.forEach((section, si) => {
    const sec = el('section', { id: 'section-' + si });
    sec.appendChild(el('h2', {}, section.title));
    nav.appendChild(el('a', { href: '#section-' + si }, section.title));
    if (section.text) sec.appendChild(el('p', {}, section.text));
    for (const item of section.items) {
      if (item.figure) {
        const f = item.figure;
        const box = el('div', { class: 'figure', id: 'box-' + f.id });
        box.appendChild(el('h3', {}, f.title));
        if (f.caption) box.appendChild(el('p', { class: 'caption' }, f.caption));
        if (f.note) box.appendChild(el('p', { class: 'note' }, f.note));
        // The figure's height is reserved before it is drawn, so the page does not move as figures appear.
        const plot = el('div', { id: f.id, class: 'plot', style: `min-height:${(f.layout && f.layout.height) || 450}px` });
        box.appendChild(plot);
        sec.appendChild(box);
        figures.push(f);
      } else if (item.table) {
        const t = item.table;
        sec.appendChild(el('h3', {}, t.title));
        if (t.legend) sec.appendChild(el('p', { class: 'legend' }, t.legend));
        const table = el('table', { id: t.id });
        const head = el('tr');
        for (const c of t.columns) head.appendChild(el('th', {}, c));
        table.appendChild(head);
        for (const row of t.rows) {
          const tr = el('tr');
          for (const cell of row) {
            const td = el('td', cell.cls ? { class: cell.cls } : {}, cell.v);
            for (const [k, v] of Object.entries(cell.data || {})) td.dataset[k] = v === null ? 'null' : String(v);
            tr.appendChild(td);
          }
          table.appendChild(tr);
        }
        sec.appendChild(table);
      } else if (item.pre !== undefined) {
        sec.appendChild(el('pre', {}, item.pre));
      } else if (item.missing) {
        sec.appendChild(el('h3', {}, item.missing.title));
        sec.appendChild(el('p', { class: 'missing' }, item.missing.text));
      }
    }
    app.appendChild(sec);
  });
  lazy.start();
  lazy.all.then(async () => {
    document.body.dataset.rendered = String(figures.length);
    if (location.hash !== '#export') return;
    const out = {};
    for (const f of figures) {
      const gd = document.getElementById(f.id);
      const size = { width: 1100, height: (f.layout && f.layout.height) || 500 };
      out[f.id] = {
        width: size.width,
        height: size.height,
        svg: await Plotly.toImage(gd, Object.assign({ format: 'svg' }, size)),
        png: await Plotly.toImage(gd, Object.assign({ format: 'png', scale: 2 }, size)),
      };
    }
    const pre = el('pre', { id: 'uuvsmc-export' }, JSON.stringify(out));
    document.body.appendChild(pre);
    document.body.dataset.exported = String(figures.length);
  }).catch((e) => {
    document.body.dataset.error = String(e);
    console.error('uuvsmc report: ' + e);
  });

  /// Draws the figures lazily: an IntersectionObserver queues each plot as it comes within one screen of the
  /// viewport, and a queue draws one figure per task so the page answers input between them. `eager` (export) draws
  /// every figure at once. Returns { start(), all: a promise resolved when every figure is drawn }.
  function LazyFigures(list, eager) {
    const drawn = new Map();  // id -> promise of its newPlot
    const queue = [];
    let pumping = false;
    let resolveAll;
    const all = new Promise((resolve) => { resolveAll = resolve; });
    let failed = false;
    const done = () => {
      if (drawn.size === list.length && !failed) Promise.all(drawn.values()).then(resolveAll, fail);
    };
    const fail = (e) => {
      failed = true;
      document.body.dataset.error = String(e);
      console.error('uuvsmc report: ' + e);
    };
    const draw = (f) => {
      if (drawn.has(f.id)) return drawn.get(f.id);
      const layout = Object.assign({ autosize: true }, f.layout);
      const p = Plotly.newPlot(document.getElementById(f.id), f.traces, layout,
        { responsive: true, displaylogo: false });
      drawn.set(f.id, p);
      // When the first figure was drawn, in ms since navigation (benchmarks/report_load.mjs reads it).
      p.then(() => { document.body.dataset.firstFigureMs ||= performance.now().toFixed(0); }, fail);
      done();
      return p;
    };
    const pump = () => {
      if (queue.length === 0) { pumping = false; return; }
      pumping = true;
      draw(queue.shift()).then(() => setTimeout(pump, 0), () => setTimeout(pump, 0));
    };
    const enqueue = (f) => {
      if (drawn.has(f.id) || queue.includes(f)) return;
      queue.push(f);
      if (!pumping) pump();
    };
    return {
      all,
      start() {
        const byId = new Map(list.map((f) => [f.id, f]));
        window.uuvsmcRenderAll = () => all;
        if (list.length === 0) {
          document.body.dataset.interactive = '0';
          resolveAll();
          return;
        }
        if (eager || typeof IntersectionObserver === 'undefined') {
          Promise.all(list.map(draw)).then(() => { document.body.dataset.interactive = String(list.length); });
          return;
        }
        // The figures of the first screen: drawn first; data-interactive once they are.
        const first = list.filter((f) => document.getElementById(f.id).getBoundingClientRect().top < innerHeight);
        const observer = new IntersectionObserver((entries) => {
          for (const e of entries) {
            if (!e.isIntersecting) continue;
            observer.unobserve(e.target);
            enqueue(byId.get(e.target.id));
          }
        }, { rootMargin: `${innerHeight}px 0px` });
        for (const f of list) observer.observe(document.getElementById(f.id));
        Promise.all(first.map(draw)).then(() => {
          document.body.dataset.interactiveMs = performance.now().toFixed(0);
          document.body.dataset.interactive = String(first.length);
        });
        // The tests' hook (and a reader's): every figure now.
        window.uuvsmcRenderAll = () => {
          list.forEach((f) => { observer.unobserve(document.getElementById(f.id)); draw(f); });
          return all;
        };
      },
    };
  }
})();
