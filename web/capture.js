// The Styles page: the user writes prompted lines of their handwriting into a named style, and
// manages the style's lines (import, export, delete). The line being written is kept in
// localStorage after every stroke, so closing the page loses nothing: it is offered back on the
// next visit. The Write page's style menu gets "the network primed from one of these lines".
'use strict';

const capture = (() => {
  const DRAFT_KEY = 'penscript.capture.draft';
  const STYLE_KEY = 'penscript.capture.style';
  const promptKey = (style) => 'penscript.capture.prompt.' + style;
  const NEW = '\u0000new';

  let prompts = [];
  let styles = [];          // GET /api/styles
  let style = '';           // the style being written
  let promptIndex = 0;
  let recovering = null;    // the draft offered back, until restored or discarded
  let ink = null;

  // The server's checks (src/server/samples.h, docs/web.md), mirrored so the user hears at once.
  function problem(text, strokes) {
    const pts = strokes.flat();
    if (!pts.length) return 'the canvas is empty: write the line, then save it';
    const letters = [...text].filter((c) => c !== ' ' && c !== '\t').length;
    const need = Math.max(10, Math.ceil(2 * letters));
    if (pts.length < need) {
      return `too few points: ${pts.length} for "${text}" (${letters} characters need at least ${need}): write the whole line`;
    }
    const xs = pts.map((p) => p[0]), ys = pts.map((p) => p[1]);
    const w = Math.max(...xs) - Math.min(...xs), h = Math.max(...ys) - Math.min(...ys);
    if (w <= 0 && h <= 0) return 'the ink is a single dot: write the line, then save it';
    const chars = [...text].length;
    const perChar = h > 0 ? w / (h * chars) : Infinity;
    if (perChar < 0.08) return `the writing is too narrow for its text: ${chars} characters in ${(w / h).toFixed(1)} line heights; write all of "${text}"`;
    if (perChar > 3) return `the writing is too wide and flat for its text; write "${text}" at a natural size`;
    return '';
  }

  function validName(name) {
    return /^[A-Za-z0-9][A-Za-z0-9_-]{0,39}$/.test(name);
  }

  const say = (text, isError) => { const el = $('#cap-msg'); el.textContent = text || ''; el.classList.toggle('error', !!isError); };
  const sayList = (text, isError) => { const el = $('#cap-list-msg'); el.textContent = text || ''; el.classList.toggle('error', !!isError); };

  function currentText() { return prompts[promptIndex] || ''; }

  function savedTexts(name) {
    const s = styles.find((x) => x.style === name);
    return new Set(s ? s.lines.map((l) => l.text) : []);
  }

  // The first prompt at or after `from` that the style has no line of yet.
  function choosePrompt(from) {
    const done = savedTexts(style);
    for (let k = 0; k < prompts.length; ++k) {
      const i = (from + k) % prompts.length;
      if (!done.has(prompts[i])) return i;
    }
    return from % Math.max(prompts.length, 1);
  }

  function showPrompt() {
    $('#cap-prompt').textContent = currentText();
    const done = savedTexts(style).size;
    $('#cap-prompt-no').textContent = `(line ${promptIndex + 1} of ${prompts.length}; ${done} saved in this style)`;
    localStorage.setItem(promptKey(style), String(promptIndex));
  }

  function saveDraft(strokes) {
    if (recovering) return;
    if (!strokes.length) { localStorage.removeItem(DRAFT_KEY); return; }
    localStorage.setItem(DRAFT_KEY, JSON.stringify({
      style, text: currentText(), promptIndex, strokes, height: ink.canvas.clientHeight,
      when: new Date().toISOString()}));
  }

  function offerDraft() {
    let draft = null;
    try { draft = JSON.parse(localStorage.getItem(DRAFT_KEY) || 'null'); } catch (e) { draft = null; }
    if (!draft || !Array.isArray(draft.strokes) || !draft.strokes.length) return;
    recovering = draft;
    const when = new Date(draft.when).toLocaleString();
    $('#cap-recover-text').textContent =
        `An unsaved line of the style "${draft.style}" ("${draft.text}", written ${when}) was kept.`;
    $('#cap-recover').hidden = false;
    ink.canvas.classList.add('blocked');
  }

  function endRecovery() {
    recovering = null;
    $('#cap-recover').hidden = true;
    ink.canvas.classList.remove('blocked');
  }

  function fillStyleMenu() {
    const sel = $('#cap-style');
    sel.innerHTML = '';
    const names = styles.map((s) => s.style);
    if (style && !names.includes(style)) names.push(style);
    names.sort().forEach((n) => {
      const s = styles.find((x) => x.style === n);
      const o = document.createElement('option');
      o.value = n;
      o.textContent = `${n} (${s ? s.samples : 0} line${s && s.samples === 1 ? '' : 's'})`;
      sel.appendChild(o);
    });
    const o = document.createElement('option');
    o.value = NEW;
    o.textContent = 'New style…';
    sel.appendChild(o);
    sel.value = style || NEW;
    $('#cap-new-wrap').hidden = sel.value !== NEW;
    const s = styles.find((x) => x.style === style);
    $('#cap-count').textContent = style ? `${s ? s.samples : 0} line(s) saved` : 'name the new style';
    $('#cap-export').href = '/api/samples/export?style=' + encodeURIComponent(style);
  }

  function selectStyle(name) {
    style = name;
    if (name) localStorage.setItem(STYLE_KEY, name);
    promptIndex = choosePrompt(parseInt(localStorage.getItem(promptKey(name)) || '0', 10) || 0);
    fillStyleMenu();
    showPrompt();
    return listSamples();
  }

  function thumbnail(inkJson) {
    const pts = (inkJson.strokes || []).flat();
    const svgNS = 'http://www.w3.org/2000/svg';
    const svg = document.createElementNS(svgNS, 'svg');
    if (!pts.length) return svg;
    const xs = pts.map((p) => p[0]), ys = pts.map((p) => p[1]);
    const x0 = Math.min(...xs) - 1, y0 = Math.min(...ys) - 1;
    const w = Math.max(...xs) - x0 + 1, h = Math.max(...ys) - y0 + 1;
    svg.setAttribute('viewBox', `${x0} ${y0} ${w} ${h}`);
    svg.setAttribute('class', 'thumb');
    const path = document.createElementNS(svgNS, 'path');
    path.setAttribute('d', inkJson.strokes.filter((s) => s.length)
        .map((s) => 'M' + s.map((p) => `${p[0]} ${p[1]}`).join('L')).join(''));
    path.setAttribute('stroke-width', String(Math.max(h, w / 8) / 40));
    svg.appendChild(path);
    return svg;
  }

  // Two refreshes can overlap (a save's own and the server's `styles` event): only the newest
  // request's answer is shown, and the list is emptied when it arrives, not before the request,
  // or both answers would be appended.
  let listSeq = 0;
  async function listSamples() {
    const ul = $('#cap-samples');
    const seq = ++listSeq;
    if (!style) { ul.innerHTML = ''; return; }
    try {
      const r = await api('samples?style=' + encodeURIComponent(style));
      if (seq !== listSeq) return;
      ul.innerHTML = '';
      if (!r.samples.length) ul.innerHTML = '<li class="hint">No lines in this style yet.</li>';
      for (const s of r.samples) {
        const li = document.createElement('li');
        li.dataset.id = s.id;
        li.appendChild(thumbnail(s.ink));
        const span = document.createElement('span');
        span.className = 'sample-text';
        span.textContent = s.text;
        const dl = document.createElement('a');
        dl.href = `/api/samples/${s.id}/ink`;
        dl.textContent = 'ink JSON';
        dl.setAttribute('download', `${style}-${s.id}.json`);
        const del = document.createElement('button');
        del.type = 'button';
        del.textContent = 'delete';
        del.addEventListener('click', async () => {
          if (!confirm(`Delete the line "${s.text}"?`)) return;
          try { await apiDelete('samples/' + s.id); await refresh(); } catch (e) { sayList(e.message, true); }
        });
        li.append(span, dl, del);
        ul.appendChild(li);
      }
    } catch (e) { sayList(e.message, true); }
  }

  function apiDelete(path) {
    return api(path, undefined, 'DELETE');  // app.js: with the server's secret
  }

  // The Write page's style menu: the network post-trained on a style (adapt.js), and the network
  // primed from one stored line of a style. The choice stays when the menu is refilled.
  function fillWriteStyles() {
    const sel = $('#style');
    const chosen = sel.value;
    sel.querySelectorAll('optgroup.primed, optgroup.adapted').forEach((g) => g.remove());
    if ($('#engine').value !== 'rnn') {
      if (sel.selectedIndex < 0) sel.value = '';
      return;
    }
    const adapted = styles.filter((s) => s.adapted);
    if (adapted.length) {
      const g = document.createElement('optgroup');
      g.className = 'adapted';
      g.label = 'post-trained on your lines';
      for (const s of adapted) {
        const o = document.createElement('option');
        o.value = s.style;  // the engine finds models/styles/NAME.psstyle
        o.textContent = `${s.style}: post-trained`;
        g.appendChild(o);
      }
      sel.appendChild(g);
    }
    for (const s of styles) {
      const g = document.createElement('optgroup');
      g.className = 'primed';
      g.label = `${s.style}: primed from one line`;
      for (const l of s.lines) {
        const o = document.createElement('option');
        o.value = 'sample:' + l.id;
        o.textContent = `${s.style} — "${l.text.length > 40 ? l.text.slice(0, 39) + '…' : l.text}"`;
        g.appendChild(o);
      }
      sel.appendChild(g);
    }
    if ([...sel.options].some((o) => o.value === chosen)) sel.value = chosen;
  }

  async function refresh() {
    try {
      styles = (await api('styles')).styles;
    } catch (e) { sayList(e.message, true); return; }
    if (typeof refreshStyles === 'function') refreshStyles();
    fillStyleMenu();
    showPrompt();
    fillWriteStyles();
    if (typeof adapt !== 'undefined') adapt.render(styles);
    await listSamples();
  }

  async function save() {
    if (recovering) return say('restore or discard the kept line first', true);
    if (!style) return say('name the style first', true);
    const text = currentText();
    const trouble = problem(text, ink.strokes);
    if (trouble) return say(trouble, true);
    say('Saving…');
    try {
      await api('samples', { style, text, strokes: ink.toMillimetres() });
    } catch (e) { return say(e.message, true); }  // the drawing stays, and in localStorage too
    ink.clear();  // and with it the kept draft
    await refresh();
    promptIndex = choosePrompt(promptIndex + 1);
    showPrompt();
    say(`Saved "${text}".`);
  }

  async function importFiles(files) {
    if (!style) return sayList('choose or name a style first', true);
    const done = [];
    for (const f of files) {
      const content = await f.text();
      let body = { style, name: f.name, content };
      for (;;) {
        try {
          const r = await api('samples/import', body);
          done.push(`${f.name}: ${r.imported} line(s)`);
        } catch (e) {
          // IAM-OnDB stroke files and some ink files do not say what they say: ask the user.
          if (!body.text && /does not hold its text|has no "text"/.test(e.message)) {
            const text = prompt(`What does the line in ${f.name} say?`);
            if (text) { body = { ...body, text }; continue; }
          }
          done.push(e.message);
        }
        break;
      }
    }
    sayList(done.join(' · '), done.some((d) => !/ line\(s\)$/.test(d)));
    await refresh();
  }

  async function exportToFolder() {
    try {
      const r = await api('samples?style=' + encodeURIComponent(style));
      if (!r.samples.length) return sayList('this style has no lines to export yet', true);
      const dir = await window.showDirectoryPicker({ mode: 'readwrite' });
      for (const s of r.samples) {
        const file = await dir.getFileHandle(`${style}-${s.id}.json`, { create: true });
        const out = await file.createWritable();
        await out.write(JSON.stringify({ ...s.ink, text: s.text }) + '\n');
        await out.close();
      }
      sayList(`Wrote ${r.samples.length} file(s) into the folder "${dir.name}".`);
    } catch (e) {
      if (e.name !== 'AbortError') sayList(e.message, true);
    }
  }

  async function init() {
    ink = new InkCanvas($('#cap-canvas'), saveDraft);
    try {
      prompts = (await (await fetch('prompts.json')).json()).prompts;
    } catch (e) {
      prompts = ['The quick brown fox jumps over the lazy dog.'];
    }
    try { styles = (await api('styles')).styles; } catch (e) { styles = []; }
    const remembered = localStorage.getItem(STYLE_KEY);
    style = remembered && validName(remembered) ? remembered : (styles[0] ? styles[0].style : '');
    $('#cap-new-name').value = style ? '' : 'my-hand';
    if (!style) style = 'my-hand';
    selectStyle(style);
    fillWriteStyles();
    offerDraft();

    $('#cap-style').addEventListener('change', () => {
      const v = $('#cap-style').value;
      if (v === NEW) { $('#cap-new-wrap').hidden = false; $('#cap-new-name').focus(); return; }
      selectStyle(v);
    });
    $('#cap-new-name').addEventListener('change', () => {
      const name = $('#cap-new-name').value.trim();
      if (!validName(name)) {
        return say('a style name has 1-40 letters, digits, "-" or "_" (no spaces), starting with a letter or digit', true);
      }
      say('');
      selectStyle(name);
    });
    $('#cap-redo').addEventListener('click', () => { ink.clear(); say(''); });
    $('#cap-skip').addEventListener('click', () => {
      if (ink.pointCount() && !confirm('Skip this line and throw away what you wrote?')) return;
      ink.clear();
      promptIndex = choosePrompt(promptIndex + 1);
      showPrompt();
      say('');
    });
    $('#cap-save').addEventListener('click', save);
    $('#cap-restore').addEventListener('click', () => {
      const d = recovering;
      endRecovery();
      if (d.style && validName(d.style)) selectStyle(d.style);
      const i = prompts.indexOf(d.text);
      if (i >= 0) promptIndex = i;
      else { prompts.push(d.text); promptIndex = prompts.length - 1; }  // a prompt since changed
      showPrompt();
      // The guides scale with the canvas's height: keep the line on them if the page changed size.
      const k = d.height ? ink.canvas.clientHeight / d.height : 1;
      ink.setStrokes(d.strokes.map((st) => st.map(([x, y, t]) => [x * k, y * k, t])));
      say('Your unsaved line is back: save it, or redo it.');
    });
    $('#cap-discard').addEventListener('click', () => {
      endRecovery();
      localStorage.removeItem(DRAFT_KEY);
      ink.clear();
    });
    $('#cap-import').addEventListener('change', async (ev) => {
      await importFiles(Array.from(ev.target.files));
      ev.target.value = '';
    });
    $('#cap-export').addEventListener('click', (ev) => {
      if (!savedTexts(style).size) { ev.preventDefault(); sayList('this style has no lines to export yet', true); }
    });
    // One ink JSON file per line into a folder the user picks (what `penscript adapt --samples DIR`
    // reads), where the browser lets a page write files (Chromium's File System Access API).
    if (window.showDirectoryPicker) {
      $('#cap-export-dir').hidden = false;
      $('#cap-export-dir').addEventListener('click', exportToFolder);
    }
    $('#engine').addEventListener('change', fillWriteStyles);
    // The page can be closed mid-stroke: keep the stroke drawn so far too.
    window.addEventListener('pagehide', () => saveDraft(ink.strokes));
  }

  init();
  return { refresh, problem };
})();
