// Drawings on the Write page: upload an SVG or G-code file, place it on the page (drag it on the
// preview, or type its position, scale and rotation), remove it. The server reads, places, orders
// and checks everything (/api/drawings, and the "drawings" of /api/preview and /api/write); this
// file only keeps the placements and draws handles over the server's preview.
'use strict';

window.Drawings = (() => {
  const SVG_NS = 'http://www.w3.org/2000/svg';
  let hooks = null;        // {api, preview, schedulePreview} from app.js
  let placed = [];         // [{id, name, at: [x, y], scale, rotate, page, notes, width_mm, height_mm}]
  let library = [];        // what the server keeps (GET /api/drawings)
  let lastPreview = null;  // the last /api/preview answer
  const el = (id) => document.getElementById(id);

  function render() {
    const box = el('drawings');
    box.innerHTML = `
      <h3>Drawings</h3>
      <label>Add a drawing (SVG or G-code)
        <input id="drawing-file" type="file" accept=".svg,.gcode,.nc,.ngc,.gc,.g,.tap,image/svg+xml"></label>
      <div class="checks">
        <label><input id="drawing-flip" type="checkbox"> G-code: Y grows up (most plotters)</label>
        <label><input id="drawing-lenient" type="checkbox"> skip unknown G-code</label>
      </div>
      <p id="drawing-msg" class="msg" role="status"></p>
      <div class="drawing-library">
        <select id="drawing-library" aria-label="stored drawings"></select>
        <button type="button" id="btn-drawing-place">Place</button>
        <button type="button" id="btn-drawing-delete">Delete</button>
      </div>
      <ol id="placed-drawings"></ol>`;
    el('drawing-file').addEventListener('change', (ev) => upload(ev.target));
    el('btn-drawing-place').addEventListener('click', () => {
      const d = library.find((x) => String(x.id) === el('drawing-library').value);
      if (d) add(d);
    });
    el('btn-drawing-delete').addEventListener('click', removeStored);
  }

  function say(text, isError) {
    const m = el('drawing-msg');
    m.textContent = text || '';
    m.classList.toggle('error', !!isError);
  }

  async function refreshLibrary() {
    try {
      library = (await hooks.api('drawings')).drawings;
    } catch (e) { say(e.message, true); return; }
    const sel = el('drawing-library');
    sel.innerHTML = '';
    library.forEach((d) => {
      const o = document.createElement('option');
      o.value = d.id;
      o.textContent = `${d.name} (${d.width_mm.toFixed(0)} × ${d.height_mm.toFixed(0)} mm)`;
      sel.appendChild(o);
    });
    el('btn-drawing-place').disabled = el('btn-drawing-delete').disabled = !library.length;
    sel.parentElement.hidden = !library.length;  // nothing stored yet: no empty menu
  }

  async function upload(input) {
    const file = input.files && input.files[0];
    if (!file) return;
    say(`Reading ${file.name}…`);
    try {
      const gcode = {flip_y: el('drawing-flip').checked, lenient: el('drawing-lenient').checked};
      const d = await hooks.api('drawings', {name: file.name, content: await file.text(), gcode});
      say(`${d.name}: ${d.strokes} stroke(s), ${d.width_mm.toFixed(1)} × ${d.height_mm.toFixed(1)} mm`);
      await refreshLibrary();
      add(d);
    } catch (e) {
      say(e.message, true);  // the reader's message, with the line it is about
    } finally {
      input.value = '';
    }
  }

  async function removeStored() {
    const id = el('drawing-library').value;
    if (!id) return;
    try {
      await hooks.api('drawings/' + id, undefined, 'DELETE');
      const before = placed.length;
      placed = placed.filter((p) => String(p.id) !== id);
      say('Deleted.');
      await refreshLibrary();
      if (placed.length !== before) { drawList(); hooks.preview(); }
    } catch (e) { say(e.message, true); }
  }

  // A new drawing goes under the handwriting on its last page (a signature under a letter), at the
  // left margin, made smaller if it would not fit across the page.
  function add(d) {
    const r = lastPreview;
    const width = r ? r.width_mm : 148, height = r ? r.height_mm : 210;
    const margin = parseFloat(document.getElementById('margin').value) || 0;
    const pages = r ? r.pages.length : 1;
    const textBox = r && r.pages[pages - 1] ? r.pages[pages - 1].text_box : null;
    let scale = 1;
    const room = width - 2 * margin;
    if (d.width_mm > room && d.width_mm > 0) scale = Math.floor(100 * room / d.width_mm) / 100;
    let y = textBox ? textBox[3] + 8 : margin;
    if (y + d.height_mm * scale > height - margin) y = margin;
    placed.push({id: d.id, name: d.name, at: [round(margin), round(y)], scale, rotate: 0,
                 page: pages, notes: d.notes || [], width_mm: d.width_mm, height_mm: d.height_mm});
    drawList();
    hooks.preview();
  }

  const round = (v) => Math.round(v * 10) / 10;

  // These inputs sit in the Write form, so the browser validates them before it submits: a step
  // (e.g. 0.5) would make a dragged 57.3 mm or a fitted scale of 0.93 invalid and silently block
  // Write. Any value is allowed ("any"); only the bounds that matter are set (min).
  function field(label, value, min, onChange, cls) {
    const l = document.createElement('label');
    l.className = cls || '';
    l.textContent = label + ' ';
    const i = document.createElement('input');
    i.type = 'number';
    i.step = 'any';
    if (min !== null) i.min = min;
    i.value = value;
    i.addEventListener('input', () => {
      const v = parseFloat(i.value);
      if (Number.isFinite(v)) { onChange(v); hooks.schedulePreview(); }
    });
    l.appendChild(i);
    return l;
  }

  function drawList() {
    const ol = el('placed-drawings');
    ol.innerHTML = '';
    placed.forEach((p, i) => {
      const li = document.createElement('li');
      li.className = 'placed';
      li.dataset.index = i;
      const head = document.createElement('div');
      head.className = 'placed-head';
      const name = document.createElement('span');
      name.textContent = p.name;
      const rm = document.createElement('button');
      rm.type = 'button';
      rm.className = 'remove';
      rm.textContent = 'Remove';
      rm.addEventListener('click', () => { placed.splice(i, 1); drawList(); hooks.preview(); });
      head.append(name, rm);
      const grid = document.createElement('div');
      grid.className = 'grid5';
      grid.append(
          field('X mm', p.at[0], null, (v) => { p.at[0] = v; }, 'x'),
          field('Y mm', p.at[1], null, (v) => { p.at[1] = v; }, 'y'),
          field('Scale', p.scale, 0.01, (v) => { if (v > 0) p.scale = v; }, 'scale'),
          field('Turn °', p.rotate, null, (v) => { p.rotate = v; }, 'rotate'),
          field('Page', p.page, 1, (v) => { if (v >= 1) p.page = Math.round(v); }, 'pageno'));
      const err = document.createElement('p');
      err.className = 'msg error placed-error';
      li.append(head, grid, err);
      if (p.notes.length) {
        const n = document.createElement('p');
        n.className = 'info';
        n.textContent = 'Left out: ' + p.notes.join('; ');
        li.appendChild(n);
      }
      ol.appendChild(li);
    });
  }

  function showErrors(byIndex) {
    document.querySelectorAll('#placed-drawings li').forEach((li) => {
      li.querySelector('.placed-error').textContent = byIndex[li.dataset.index] || '';
    });
  }

  // Handles over the server's preview: each placed drawing's outline and box, to drag.
  function onPreview(r) {
    lastPreview = r;
    const errors = {};
    (r.drawings || []).forEach((d) => {
      if (d.off_page) errors[d.index] = 'Reaches outside the page: it will not be written.';
      const svg = document.querySelector(`.page-svg[data-page="${d.page - 1}"] svg`);
      if (svg) svg.appendChild(handle(svg, d));
    });
    showErrors(errors);
  }

  function onPreviewError(message) {
    const m = /^drawings\[(\d+)\]/.exec(message || '');
    showErrors(m ? {[m[1]]: message} : {});
  }

  function handle(svg, d) {
    const g = document.createElementNS(SVG_NS, 'g');
    g.setAttribute('class', 'drawing-handle' + (d.off_page ? ' off-page' : ''));
    g.dataset.index = d.index;
    const pad = 1.5;
    const [x0, y0, x1, y1] = d.box;
    const rect = document.createElementNS(SVG_NS, 'rect');
    rect.setAttribute('x', x0 - pad);
    rect.setAttribute('y', y0 - pad);
    rect.setAttribute('width', x1 - x0 + 2 * pad);
    rect.setAttribute('height', y1 - y0 + 2 * pad);
    const ghost = document.createElementNS(SVG_NS, 'path');
    ghost.setAttribute('d', d.outline);
    ghost.setAttribute('class', 'ghost');
    const title = document.createElementNS(SVG_NS, 'title');
    title.textContent = `${d.index + 1}. ${d.name}: drag to move`;
    g.append(title, rect, ghost);
    dragging(svg, g, d.index);
    return g;
  }

  // Screen pixels to page millimetres through the SVG's own transform.
  function toPage(svg, ev) {
    const pt = svg.createSVGPoint();
    pt.x = ev.clientX;
    pt.y = ev.clientY;
    return pt.matrixTransform(svg.getScreenCTM().inverse());
  }

  function dragging(svg, g, index) {
    let start = null;
    g.addEventListener('pointerdown', (ev) => {
      start = toPage(svg, ev);
      g.setPointerCapture(ev.pointerId);
      g.classList.add('dragging');
      ev.preventDefault();
    });
    g.addEventListener('pointermove', (ev) => {
      if (!start) return;
      const p = toPage(svg, ev);
      g.setAttribute('transform', `translate(${p.x - start.x} ${p.y - start.y})`);
    });
    const end = (ev) => {
      if (!start) return;
      const p = toPage(svg, ev);
      const dx = p.x - start.x, dy = p.y - start.y;
      start = null;
      g.classList.remove('dragging');
      const d = placed[index];
      if (!d || (Math.abs(dx) < 0.05 && Math.abs(dy) < 0.05)) return;
      d.at = [round(d.at[0] + dx), round(d.at[1] + dy)];
      const li = document.querySelector(`#placed-drawings li[data-index="${index}"]`);
      if (li) {
        li.querySelector('.x input').value = d.at[0];
        li.querySelector('.y input').value = d.at[1];
      }
      hooks.preview();
    };
    g.addEventListener('pointerup', end);
    g.addEventListener('pointercancel', end);
  }

  function placements() {
    return placed.map((p) => ({id: p.id, at: p.at, scale: p.scale, rotate: p.rotate, page: p.page}));
  }

  function init(h) {
    hooks = h;
    render();
    refreshLibrary();
  }

  return {init, placements, onPreview, onPreviewError};
})();
