// uuvsmc report: the renderer (inlined by WrapHtml after plotly.js). It reads the data document of
// <script id="uuvsmc-data" type="application/json"> (docs/report.md) and draws every section: figures with
// Plotly.newPlot, tables as HTML. With the page address ending in #export it also renders every figure with
// Plotly.toImage (SVG and PNG) into <pre id="uuvsmc-export"> (uuvsmc report --figures reads it back).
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
  const renders = [];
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
        const plot = el('div', { id: f.id, class: 'plot' });
        box.appendChild(plot);
        sec.appendChild(box);
        figures.push(f);
        const layout = Object.assign({ autosize: true }, f.layout);
        renders.push(Plotly.newPlot(plot, f.traces, layout, { responsive: true, displaylogo: false }));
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
  Promise.all(renders).then(async () => {
    document.body.dataset.rendered = String(figures.length);
    if (location.hash !== '#export') return;
    const out = {};
    for (const f of figures) {
      const gd = document.getElementById(f.id);
      const size = { width: 1100, height: (f.layout && f.layout.height) || 500 };
      out[f.id] = {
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
})();
