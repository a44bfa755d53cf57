// The Queue page (issue #24): the fleet's job queue that `penscript queue` and the workers share.
// A mail merge added as one batch (POST /api/queue/merge: the whole merge or nothing, with the
// problems named by row and column), the jobs with their state, machine and progress, and the
// machines with their last heartbeat; a person's decisions (cancel, requeue, confirm; pause,
// unpause). Refreshed every 2 s while the page is shown. docs/web.md describes it.
'use strict';

const queuePage = (() => {
  const REFRESH_MS = 2000;
  let loadedOptions = false;
  let refreshing = false;

  // Which decisions a job's state allows (src/fleet/queue.h: a job's life).
  const ACTIONS = {
    waiting: ['cancel'],
    claimed: ['cancel'],
    writing: ['cancel'],
    needs_attention: ['confirm', 'requeue', 'cancel'],
    failed: ['requeue'],
    cancelled: ['requeue'],
    done: [],
  };

  function ago(seconds) {
    const s = Math.max(0, Math.round(seconds));
    if (s < 120) return `${s} s ago`;
    if (s < 7200) return `${Math.floor(s / 60)} min ago`;
    if (s < 172800) return `${Math.floor(s / 3600)} h ago`;
    return `${Math.floor(s / 86400)} d ago`;
  }

  function cell(row, text, cls) {
    const td = document.createElement('td');
    td.textContent = text === null || text === undefined ? '' : String(text);
    if (cls) td.className = cls;
    row.appendChild(td);
    return td;
  }

  function actionButton(label, dataset) {
    const b = document.createElement('button');
    b.type = 'button';
    b.textContent = label;
    Object.assign(b.dataset, dataset);
    return b;
  }

  function showJobs(jobs) {
    const body = $('#queue-jobs tbody');
    body.replaceChildren();
    for (const j of jobs) {
      const tr = document.createElement('tr');
      tr.dataset.id = j.id;
      tr.dataset.state = j.state;
      cell(tr, j.id);
      cell(tr, j.title, 'title');
      cell(tr, j.state.replace('_', ' '), 'state state-' + j.state);
      cell(tr, j.machine || '');
      const td = cell(tr, '', 'progress');
      const bar = document.createElement('progress');
      bar.max = Math.max(1, j.moves_total);
      bar.value = j.state === 'done' ? bar.max : j.moves_done;
      const pct = j.state === 'done' ? 100 : j.moves_total ? Math.floor(100 * j.moves_done / j.moves_total) : 0;
      bar.title = `${j.moves_done} of ${j.moves_total} moves`;
      td.append(bar, ` ${pct} %`);
      cell(tr, j.seed);
      cell(tr, j.error || '', 'note');
      const acts = cell(tr, '', 'actions');
      for (const a of ACTIONS[j.state] || []) acts.appendChild(actionButton(a, {job: j.id, action: a}));
      body.appendChild(tr);
    }
  }

  function showMachines(machines) {
    const body = $('#queue-machines tbody');
    body.replaceChildren();
    for (const m of machines) {
      const tr = document.createElement('tr');
      tr.dataset.name = m.name;
      tr.dataset.state = m.state;
      cell(tr, m.name, 'title');
      cell(tr, m.state, 'state state-' + m.state);
      cell(tr, m.last_heartbeat_ms ? ago(m.heartbeat_age_s) : 'never');
      cell(tr, m.current_job === null ? '' : m.current_job);
      const acts = cell(tr, '', 'actions');
      const pause = m.state !== 'paused';
      acts.appendChild(actionButton(pause ? 'pause' : 'unpause',
                                    {machine: m.name, action: pause ? 'pause' : 'unpause'}));
      body.appendChild(tr);
    }
  }

  function fillOptions(list) {
    if (loadedOptions) return;
    const sel = $('#merge-format');
    for (const f of list.formats) {
      const o = document.createElement('option');
      o.value = f.name;
      o.textContent = f.description;  // "A6 card, 105 x 148 mm"
      sel.appendChild(o);
    }
    sel.value = list.default_format;
    loadedOptions = true;
    api('engines').then((r) => {
      const eng = $('#merge-engine');
      for (const n of r.engines) {
        const o = document.createElement('option');
        o.value = o.textContent = n;
        eng.appendChild(o);
      }
      eng.value = r.default;
    }).catch(() => {});
  }

  async function refresh() {
    if (refreshing) return;
    refreshing = true;
    try {
      const list = await api('queue');
      fillOptions(list);
      showJobs(list.jobs);
      showMachines(list.machines);
      $('#queue-msg').textContent = `${list.jobs.length} job(s), ${list.machines.length} machine(s)`;
      $('#queue-msg').classList.remove('error');
    } catch (e) {
      $('#queue-msg').textContent = e.message;
      $('#queue-msg').classList.add('error');
    } finally {
      refreshing = false;
    }
  }

  function visible() {
    return document.visibilityState === 'visible' && $('#page-queue').classList.contains('active');
  }

  async function decide(button) {
    const {job, machine, action} = button.dataset;
    const path = job ? `queue/jobs/${job}/${action}` : `queue/machines/${encodeURIComponent(machine)}/${action}`;
    button.disabled = true;
    try {
      await api(path, {});
    } catch (e) {
      $('#queue-msg').textContent = e.message;
      $('#queue-msg').classList.add('error');
    }
    await refresh();
  }

  function mergeRequest() {
    const file = $('#merge-csv-file').files[0];
    return {
      template: $('#merge-template').value,
      csv: $('#merge-csv').value,
      csv_name: file ? file.name : 'the data',
      return_address: $('#merge-return').value,
      // Left out until the menus are filled: the server's defaults then.
      format: $('#merge-format').value || undefined,
      engine: $('#merge-engine').value || undefined,
      size: parseFloat($('#merge-size').value),
      bias: parseFloat($('#merge-bias').value),
      seed: parseInt($('#merge-seed').value, 10) || 0,
    };
  }

  // The server's answer to a refused merge lists every problem (the first 20) as well as the
  // summary; the page shows them all next to the form.
  async function addMerge(ev) {
    ev.preventDefault();
    const msg = $('#merge-msg');
    const problems = $('#merge-problems');
    problems.replaceChildren();
    msg.classList.remove('error');
    msg.textContent = 'Checking every row and writing every letter…';
    $('#btn-merge').disabled = true;
    try {
      const token = await apiToken();
      const res = await fetch('/api/queue/merge', {
        method: 'POST',
        headers: {'X-Penscript-Token': token, 'Content-Type': 'application/json'},
        body: JSON.stringify(mergeRequest()),
      });
      const data = await res.json().catch(() => ({}));
      if (!res.ok) {
        msg.textContent = data.problems
          ? `${data.total} problem${data.total === 1 ? '' : 's'}; nothing was added:`
          : (data.error || `${res.status} ${res.statusText}`);
        for (const p of data.problems || []) {
          const li = document.createElement('li');
          li.textContent = p;
          problems.appendChild(li);
        }
        if (data.total > (data.problems || []).length) {
          const li = document.createElement('li');
          li.textContent = `and ${data.total - data.problems.length} more`;
          problems.appendChild(li);
        }
        msg.classList.add('error');
        return;
      }
      msg.textContent = `Added ${data.ids.length} job(s): ${data.ids.join(', ')}`;
      await refresh();
    } catch (e) {
      msg.textContent = e.message;
      msg.classList.add('error');
    } finally {
      $('#btn-merge').disabled = false;
    }
  }

  $('#merge-form').addEventListener('submit', addMerge);
  $('#merge-csv-file').addEventListener('change', async () => {
    const file = $('#merge-csv-file').files[0];
    if (file) $('#merge-csv').value = await file.text();
  });
  for (const t of ['#queue-jobs', '#queue-machines']) {
    $(t).addEventListener('click', (ev) => {
      const b = ev.target.closest('button[data-action]');
      if (b) decide(b);
    });
  }
  document.querySelector('.tab[data-page="queue"]').addEventListener('click', refresh);
  setInterval(() => { if (visible()) refresh(); }, REFRESH_MS);

  return {refresh};
})();
