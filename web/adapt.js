// The Styles page's post-training (issue #7): for each style an Adapt button that post-trains the
// network on the style's stored lines, on the server (POST /api/styles/NAME/adapt), one style at
// a time; its progress comes as "adapt" events on /api/events (step, held-out loss, elapsed time)
// and it can be cancelled. When it is saved, the Write page's style menu offers the adapted style
// (capture.js). docs/web.md describes it.
'use strict';

const adapt = (() => {
  let styles = [];
  const last = new Map();  // style -> its last status or event, shown again when the list redraws
  let running = null;      // the style being post-trained, from the server
  let unavailable = '';    // why this server cannot post-train, if it cannot
  let seen = 0;            // "adapt" events received, so a late POST answer does not undo one

  const fmt = (v) => (typeof v === 'number' && isFinite(v) ? v.toFixed(3) : '—');
  function clock(seconds) {
    const s = Math.max(0, Math.round(seconds || 0));
    return `${Math.floor(s / 60)}:${String(s % 60).padStart(2, '0')}`;
  }

  // What the user reads about a run: its progress, or how it ended.
  function describe(s) {
    switch (s.state) {
      case 'running': {
        if (!s.step) return `Starting on ${s.lines} line(s)…`;
        let t = `Step ${s.step} of ${s.total} · training loss ${fmt(s.train_loss)}`;
        if (s.best_step !== undefined) {
          t += ` · held-out loss ${fmt(s.heldout_loss)}, best ${fmt(s.best_heldout)}` +
               (s.best_step ? ` (step ${s.best_step})` : ' (the pretrained network)');
        }
        return t + ` · ${clock(s.seconds)} elapsed`;
      }
      case 'done':
      case 'cancelled': {
        if (!s.saved) {
          const earlier = styles.some((x) => x.style === s.style && x.adapted);
          return 'Cancelled, nothing better than the pretrained network: nothing was saved' +
                 (earlier ? ' (the style\'s earlier adaptation is kept).' : '.');
        }
        const how = s.state === 'cancelled' ? `Cancelled at step ${s.steps}; the best so far is saved` : 'Saved';
        const loss = `held-out loss ${fmt(s.heldout_before)} → ${fmt(s.heldout_after)} nats/point, ` +
                     `best at step ${s.best_step} of ${s.steps}, ${clock(s.seconds)}`;
        const note = s.best_step === 0 ? ' The pretrained network stayed the best on your held-out ' +
                     'line, so the style keeps it and primes with one of your lines.' : '';
        return `${how} — use it on the Write page (engine rnn, style "${s.style}: post-trained"). ` +
               `${loss}.${note}`;
      }
      case 'failed': return 'Post-training failed: ' + s.message;
      default: return styles.some((x) => x.style === s.style && x.adapted) ? 'Adapted: offered on the Write page.' : '';
    }
  }

  function rowOf(style) {
    return document.querySelector(`#adapt-list li[data-style="${CSS.escape(style)}"]`);
  }

  function show(style) {
    const li = rowOf(style);
    if (!li) return;
    const s = last.get(style) || { state: 'idle' };
    const isRunning = running === style;
    li.querySelector('.adapt-start').disabled = !!running || !!unavailable;
    li.querySelector('.adapt-cancel').hidden = !isRunning;
    const bar = li.querySelector('progress');
    bar.hidden = !(isRunning || s.state === 'done' || s.state === 'cancelled');
    bar.max = s.total || 1;
    bar.value = s.state === 'done' ? bar.max : Math.min(s.step || 0, bar.max);
    const out = li.querySelector('.adapt-out');
    out.textContent = s.error || describe(s);
    out.classList.toggle('error', s.state === 'failed' || !!s.error);
  }

  function render(list) {
    if (list) styles = list;
    const ul = $('#adapt-list');
    if (!ul) return;  // before init() has built the panel
    ul.innerHTML = '';
    $('#adapt-unavailable').textContent = unavailable ? `This server cannot post-train: ${unavailable}.` : '';
    if (!styles.length) ul.innerHTML = '<li class="hint">Write or import a few lines of a style first.</li>';
    for (const st of styles) {
      const known = last.get(st.style);
      if (known && known.error && known.state === 'idle') last.delete(st.style);  // lines changed
      const li = document.createElement('li');
      li.dataset.style = st.style;
      li.innerHTML = `
        <span class="adapt-name"></span>
        <button type="button" class="adapt-start primary">Adapt</button>
        <button type="button" class="adapt-cancel danger" hidden>Cancel</button>
        <progress max="1" value="0" hidden></progress>
        <p class="adapt-out msg" role="status"></p>`;
      li.querySelector('.adapt-name').textContent =
          `${st.style} (${st.samples} line${st.samples === 1 ? '' : 's'}${st.adapted ? ', adapted' : ''})`;
      li.querySelector('.adapt-start').addEventListener('click', () => start(st.style));
      li.querySelector('.adapt-cancel').addEventListener('click', () => cancel(st.style));
      ul.appendChild(li);
      show(st.style);
    }
  }

  async function start(style) {
    const before = seen;
    try {
      const s = await api(`styles/${encodeURIComponent(style)}/adapt`, {});
      // A quick run's events can come before this answer: they are newer than it.
      if (seen === before) {
        running = style;
        last.set(style, s);
      }
    } catch (e) {
      last.set(style, { state: 'idle', error: e.message });
    }
    styles.forEach((st) => show(st.style));
  }

  async function cancel(style) {
    try {
      await api(`styles/${encodeURIComponent(style)}/adapt/cancel`, {});
      const li = rowOf(style);
      if (li) li.querySelector('.adapt-out').textContent = 'Cancelling at the end of this step…';
    } catch (e) {
      last.set(style, { ...(last.get(style) || {}), error: e.message });
      show(style);
    }
  }

  function onEvent(ev) {
    const s = JSON.parse(ev.data);
    ++seen;
    last.set(s.style, s);
    if (s.state === 'running') {
      running = s.style;
    } else if (running === s.style) {
      running = null;
    }
    styles.forEach((st) => show(st.style));
    // A saved style is now offered on the Write page, and marked adapted here.
    if (s.state !== 'running' && typeof capture !== 'undefined') capture.refresh();
  }

  async function init() {
    const panel = document.createElement('div');
    panel.className = 'panel adapt-panel';
    panel.innerHTML = `
      <h2>Post-train the network on a style</h2>
      <p class="info">Adapt fine-tunes the handwriting network on the style's stored lines, on this
        computer, in a few minutes (10 to 20 lines adapt best; one is held out to check that it
        helps). Your lines are not changed. The adapted style is then offered on the Write page.</p>
      <p id="adapt-unavailable" class="msg error"></p>
      <ul id="adapt-list" class="adapt-list"></ul>`;
    $('#page-styles').appendChild(panel);
    let list = [];
    try { list = (await api('styles')).styles; } catch (e) { list = []; }
    // Any style's status says which one is running and whether this server can post-train.
    const probe = await api(`styles/${encodeURIComponent(list.length ? list[0].style : 'x')}/adapt`)
        .catch((e) => ({ available: false, reason: e.message }));
    unavailable = probe.available ? '' : probe.reason || 'unknown reason';
    running = probe.running || null;
    if (running) last.set(running, await api(`styles/${encodeURIComponent(running)}/adapt`));
    render(list);
    new EventSource('/api/events').addEventListener('adapt', onEvent);
  }

  init();
  return { render };
})();
