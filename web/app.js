// penscript's browser UI: plain JavaScript against the JSON API (/api/...) and the event stream.
'use strict';

const $ = (sel) => document.querySelector(sel);
const $$ = (sel) => Array.from(document.querySelectorAll(sel));

// The server's per-launch secret (docs/web.md, "Security"). Opening the address `penscript serve`
// printed (with ?token=) left it in a cookie no script can read; the page asks for it once and
// sends it as a header, which a page of another site cannot add to a request.
let tokenPromise = null;
function apiToken() {
  if (!tokenPromise) {
    tokenPromise = fetch('/api/session').then(async (res) => {
      if (!res.ok) {
        tokenPromise = null;
        const data = await res.json().catch(() => ({}));
        throw new Error(data.error || 'open the address penscript serve printed (with ?token=)');
      }
      return (await res.json()).token;
    });
  }
  return tokenPromise;
}

async function api(path, body, method) {
  const headers = {'X-Penscript-Token': await apiToken()};
  const opts = body === undefined ? {method: method || 'GET', headers} : {
    method: method || 'POST', headers: {...headers, 'Content-Type': 'application/json'}, body: JSON.stringify(body)};
  const res = await fetch('/api/' + path, opts);
  let data = {};
  try { data = await res.json(); } catch (e) { /* empty body */ }
  if (!res.ok) throw new Error(data.error || (res.status + ' ' + res.statusText));
  return data;
}

function message(text, isError) {
  const el = $('#write-msg');
  el.textContent = text || '';
  el.classList.toggle('error', !!isError);
}

function logError(text) {
  const li = document.createElement('li');
  li.textContent = new Date().toLocaleTimeString() + '  ' + text;
  $('#errors').prepend(li);
  while ($('#errors').children.length > 50) $('#errors').lastChild.remove();
}

// ---- tabs
$$('.tab').forEach((b) => b.addEventListener('click', () => {
  $$('.tab').forEach((t) => t.classList.toggle('active', t === b));
  $$('.page').forEach((p) => p.classList.toggle('active', p.id === 'page-' + b.dataset.page));
}));

// ---- write page
function writeRequest() {
  return {
    text: $('#text').value,
    engine: $('#engine').value,
    style: $('#style').value,
    bias: parseFloat($('#bias').value),
    size: parseFloat($('#size').value),
    page: $('#page').value,
    margin: parseFloat($('#margin').value),
    line_spacing: parseFloat($('#spacing').value),
    seed: parseInt($('#seed').value, 10) || 0,
    drawings: Drawings.placements(),  // web/drawings.js
  };
}

let previewPages = [];
let previewSeq = 0;  // answers can arrive out of order; only the newest request's is shown
// This page's previews are numbered (preview_page, preview_seq): the server stops writing an
// older one when a newer one starts, and answers it 409 (docs/web.md, Security: previews).
const previewPage = Math.random().toString(36).slice(2) + Date.now().toString(36);
async function preview() {
  message('Generating the preview…');
  const seq = ++previewSeq;
  try {
    const r = await api('preview', {...writeRequest(), preview_page: previewPage, preview_seq: seq});
    if (seq !== previewSeq) return true;
    previewPages = r.pages;
    const box = $('#preview');
    box.innerHTML = '';
    r.pages.forEach((p, i) => {
      const holder = document.createElement('div');
      holder.className = 'page-svg';
      holder.dataset.page = i;
      holder.innerHTML = p.svg;
      box.appendChild(holder);
    });
    Drawings.onPreview(r);
    const mins = Math.round(r.estimate_s / 60);
    const drawn = r.drawings.length ? `${r.drawings.length} drawing(s), ` : '';
    $('#preview-info').textContent = `${r.pages.length} page(s), ${r.lines} line(s), ${drawn}` +
        `${r.moves} moves, ${r.pen_down_mm.toFixed(0)} mm of ink, about ${mins} min to write` +
        (r.warnings && r.warnings.length ? ' — ' + r.warnings.join('; ') : '');
    message('');
    return true;
  } catch (e) {
    // A newer preview is on its way (a superseded one answers 409): its answer speaks, not this.
    if (seq !== previewSeq) return true;
    message(e.message, true);
    Drawings.onPreviewError(e.message);
    return false;
  }
}

let previewTimer = null;
function schedulePreview() {
  clearTimeout(previewTimer);
  previewTimer = setTimeout(preview, 600);
}
['#text', '#engine', '#style', '#size', '#page', '#margin', '#spacing', '#seed'].forEach(
    (s) => $(s).addEventListener('input', schedulePreview));
$('#bias').addEventListener('input', () => { $('#bias-out').textContent = $('#bias').value; schedulePreview(); });

$('#btn-preview').addEventListener('click', preview);
async function home() {
  try { await api('home', {}); message('Homing…'); } catch (e) { message(e.message, true); logError(e.message); }
}
$('#btn-home').addEventListener('click', home);
$('#btn-home2').addEventListener('click', home);
// A field the browser finds invalid blocks the submit; say which one next to Write (a headless or
// embedded browser shows no bubble, and the bubble is gone once the pointer moves).
$('#write-form').addEventListener('invalid', (ev) => {
  const label = ev.target.closest('label');
  const name = label ? label.firstChild.textContent.trim() : ev.target.id;
  message(`${name}: ${ev.target.validationMessage}`, true);
}, true);
$('#write-form').addEventListener('submit', async (ev) => {
  ev.preventDefault();
  if (!(await preview())) return;
  try {
    const r = await api('write', writeRequest());
    message(`Writing job ${r.job_id}…`);
  } catch (e) { message(e.message, true); logError(e.message); }
});
$('#btn-pause').addEventListener('click', () => api('job/pause', {}).catch((e) => message(e.message, true)));
$('#btn-resume').addEventListener('click', () => api('job/resume', {}).catch((e) => message(e.message, true)));
$('#btn-stop').addEventListener('click', () => api('job/stop', {}).catch((e) => message(e.message, true)));

// A job from the journal that stopped before its end (a reset, a pulled cable, the server ended).
let interruptedId = null;
function showInterrupted(job, busy) {
  const box = $('#interrupted');
  interruptedId = job ? job.id : null;
  box.hidden = !job;
  if (!job) return;
  const text = job.text ? `“${job.text.length > 60 ? job.text.slice(0, 60) + '…' : job.text}”, ` : '';
  let line = `Job ${job.id} was ${job.state}: ${text}page ${job.page} of ${job.pages}, ` +
    `${job.moves_done} of ${job.moves_total} moves done.`;
  if (job.message) line += ` ${job.message}.`;
  if (job.refusal) line += ` It cannot be resumed: ${job.refusal}.`;
  $('#interrupted-text').textContent = line;
  $('#btn-resume-job').disabled = busy || !!job.refusal;
  $('#btn-discard-job').disabled = busy;
}
$('#btn-resume-job').addEventListener('click', async () => {
  if (interruptedId === null) return;
  if (!confirm('The machine will home first (pen up, then to its switches), then go back to where ' +
               'the job stopped and continue. Leave the paper where it is. Go on?')) return;
  try {
    await api('interrupted/resume', {id: interruptedId});
    message(`Resuming job ${interruptedId}: homing first…`);
  } catch (e) { message(e.message, true); logError(e.message); }
});
$('#btn-discard-job').addEventListener('click', async () => {
  if (interruptedId === null) return;
  try { await api('interrupted/discard', {id: interruptedId}); refreshStatus(); } catch (e) { message(e.message, true); }
});

// The pen's live position, drawn over the preview page it is on.
function drawPen(pos) {
  if (!pos || pos.page === undefined) return;
  const holder = document.querySelector(`.page-svg[data-page="${pos.page}"] svg`);
  if (!holder) return;
  let dot = holder.querySelector('#pen');
  if (!dot) {
    dot = document.createElementNS('http://www.w3.org/2000/svg', 'circle');
    dot.id = 'pen';
    dot.setAttribute('r', '1.2');
    dot.setAttribute('fill', pos.down ? '#d22' : 'none');
    dot.setAttribute('stroke', '#d22');
    dot.setAttribute('stroke-width', '0.4');
    holder.appendChild(dot);
  }
  dot.setAttribute('cx', pos.x_mm);
  dot.setAttribute('cy', pos.y_mm);
  dot.setAttribute('fill', pos.down ? '#d22' : 'none');
}

function showJob(job) {
  const running = job && (job.state === 'running' || job.state === 'paused');
  $('#btn-pause').disabled = !(job && job.state === 'running');
  $('#btn-resume').disabled = !(job && job.state === 'paused');
  $('#btn-stop').disabled = !running;
  $('#btn-write').disabled = running;
  if (!job) return;
  const pct = job.moves_total ? (100 * job.moves_done / job.moves_total) : 0;
  $('#progress').value = pct;
  let text = `${job.state} — ${pct.toFixed(0)} %`;
  if (job.state === 'running' && job.eta_s !== undefined) text += `, ${Math.ceil(job.eta_s)} s left`;
  if (job.message) text += ` — ${job.message}`;
  $('#progress-text').textContent = text;
  if (job.state === 'done') message('Done.');
  if (job.state === 'failed') { message(job.message, true); logError(job.message); }
}

function showStatus(s) {
  const pill = $('#conn');
  pill.textContent = s.connected ? `${s.link} · ${s.state}` : 'not connected';
  pill.className = 'pill ' + (s.state === 'ALARM' ? 'alarm' : s.connected ? 'ok' : '');
  const info = $('#machine-info');
  info.innerHTML = '';
  const rows = [['link', s.link], ['firmware', s.banner], ['state', s.state], ['homed', s.homed ? 'yes' : 'no'],
    ['pen (mm)', s.position ? `${s.position.x.toFixed(2)}, ${s.position.y.toFixed(2)}, ${s.position.z.toFixed(2)}` : '—'],
    ['page origin (mm)', s.page_origin ? s.page_origin.map((v) => v.toFixed(1)).join(', ') : '—']];
  for (const [k, v] of rows) {
    const dt = document.createElement('dt'); dt.textContent = k;
    const dd = document.createElement('dd'); dd.textContent = v === undefined ? '—' : v;
    info.append(dt, dd);
  }
  if (s.errors) { $('#errors').innerHTML = ''; s.errors.slice().reverse().forEach(logError); }
  showJob(s.job);
  showInterrupted(s.interrupted, s.busy);
}

async function refreshStatus() {
  try { showStatus(await api('status')); } catch (e) { $('#conn').textContent = 'server unreachable'; message(e.message, true); }
}

// ---- machine page
async function refreshPorts() {
  try {
    const r = await api('ports');
    const sel = $('#ports');
    sel.innerHTML = '<option value="">virtual machine</option>';
    r.ports.forEach((p) => { const o = document.createElement('option'); o.value = o.textContent = p; sel.appendChild(o); });
  } catch (e) { logError(e.message); }
}
$('#btn-refresh-ports').addEventListener('click', refreshPorts);
$('#btn-connect').addEventListener('click', async () => {
  const port = $('#ports').value;
  try { await api('connect', port ? {port} : {vm: true}); refreshStatus(); } catch (e) { logError(e.message); }
});
$$('[data-jog]').forEach((b) => b.addEventListener('click', async () => {
  const step = parseFloat($('#jog-step').value);
  const [x, y, z] = b.dataset.jog.split(',').map((v) => parseFloat(v) * step);
  try { await api('jog', {x, y, z}); } catch (e) { logError(e.message); }
}));
$('#btn-origin').addEventListener('click', () => api('origin', {}).then(refreshStatus).catch((e) => logError(e.message)));
$('#btn-motors-off').addEventListener('click', () => api('motors-off', {}).catch((e) => logError(e.message)));

// ---- calibrate page
const calPoints = [];
let lastFit = null;
function drawCalPoints() {
  const tb = $('#cal-points tbody');
  tb.innerHTML = '';
  calPoints.forEach((p, i) => {
    const tr = document.createElement('tr');
    tr.innerHTML = `<td>${p.x.toFixed(1)}</td><td>${p.y.toFixed(1)}</td><td>${p.z.toFixed(2)}</td><td><button data-i="${i}">remove</button></td>`;
    tr.querySelector('button').addEventListener('click', () => { calPoints.splice(i, 1); drawCalPoints(); });
    tb.appendChild(tr);
  });
}
$('#btn-record').addEventListener('click', async () => {
  const s = await api('status');
  if (!s.position) return logError('no position: connect and home first');
  calPoints.push({x: s.position.x, y: s.position.y, z: s.position.z});
  drawCalPoints();
});
$('#btn-fit').addEventListener('click', async () => {
  try {
    lastFit = await api('calibrate/fit', {points: calPoints});
    $('#fit-out').textContent = JSON.stringify(lastFit, null, 2);
    $('#btn-save-fit').disabled = false;
  } catch (e) { $('#fit-out').textContent = e.message; }
});
$('#btn-save-fit').addEventListener('click', async () => {
  try { await api('calibrate/save', lastFit); $('#fit-out').textContent += '\nsaved.'; } catch (e) { logError(e.message); }
});

// ---- styles page
async function refreshStyles() {
  try {
    const r = await api('styles');
    const ul = $('#style-list');
    ul.innerHTML = '';
    if (!r.styles.length) ul.innerHTML = '<li>No samples stored yet.</li>';
    r.styles.forEach((s) => { const li = document.createElement('li'); li.textContent = `${s.style}: ${s.samples} sample(s)`; ul.appendChild(li); });
  } catch (e) { logError(e.message); }
}

// ---- start-up
async function init() {
  Drawings.init({api, preview, schedulePreview});
  try {
    const r = await api('engines');
    const sel = $('#engine');
    r.engines.forEach((n) => { const o = document.createElement('option'); o.value = o.textContent = n; sel.appendChild(o); });
    sel.value = r.default;
    // The stored styles' lines are offered by capture.js, as the network primed from one of them.
  } catch (e) { message(e.message, true); }
  refreshStatus();
  refreshPorts();
  refreshStyles();
  preview();
  const events = new EventSource('/api/events');
  events.addEventListener('position', (ev) => drawPen(JSON.parse(ev.data)));
  events.addEventListener('job', (ev) => showJob(JSON.parse(ev.data)));
  events.addEventListener('status', (ev) => showStatus(JSON.parse(ev.data)));
  events.addEventListener('error-message', (ev) => logError(JSON.parse(ev.data).message));
}
init();
