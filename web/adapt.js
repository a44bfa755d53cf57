// The Styles page's Adapt button: post-trains the network on the chosen style's lines on the
// server (POST /api/adapt), shows its progress from the "adapt" events of /api/events, and can
// cancel it. Shown only when the server can adapt (GET /api/adapt answers).
'use strict';

const adapt = (() => {
  let events = null;

  function show(s) {
    const running = s.state === 'running';
    $('#cap-adapt-start').disabled = running;
    $('#cap-adapt-cancel').disabled = !running;
    const bar = $('#cap-adapt-progress');
    bar.max = s.total || 1;
    bar.value = s.state === 'done' ? bar.max : (s.step || 0);
    let text = '';
    if (running) {
      text = `adapting "${s.style}" on ${s.lines} line(s): step ${s.step || 0} of ${s.total}`;
      if (s.best_heldout) text += `, best held-out loss ${s.best_heldout.toFixed(3)} (step ${s.best_step})`;
      if (s.seconds) text += `, ${Math.round(s.seconds)} s`;
    } else if (s.state === 'done' || s.state === 'cancelled') {
      text = s.saved
          ? `${s.state === 'cancelled' ? 'cancelled; ' : ''}"${s.style}" adapted: held-out loss ` +
            `${s.heldout_before.toFixed(3)} → ${s.heldout_after.toFixed(3)} nats/point (best of ${s.steps} steps, ` +
            `${Math.round(s.seconds)} s). Choose "${s.style}: adapted network" on the Write page.`
          : (s.message || s.state);
    } else if (s.state === 'failed') {
      text = 'adapting failed: ' + s.message;
    }
    const out = $('#cap-adapt-text');
    out.textContent = text;
    out.classList.toggle('error', s.state === 'failed');
  }

  function listen() {
    if (events) return;
    events = new EventSource('/api/events');
    events.addEventListener('adapt', (ev) => {
      const s = JSON.parse(ev.data);
      show(s);
      if (s.state !== 'running') capture.refresh();
    });
  }

  async function init() {
    let status;
    try { status = await api('adapt'); } catch (e) { return; }  // this server cannot adapt
    const box = $('#cap-adapt');
    box.innerHTML = `
      <div class="buttons">
        <button type="button" id="cap-adapt-start" class="primary">Adapt the network to this style</button>
        <button type="button" id="cap-adapt-cancel" class="danger" disabled>Cancel</button>
      </div>
      <progress id="cap-adapt-progress" max="1" value="0"></progress>
      <p id="cap-adapt-text" class="msg" role="status"></p>`;
    $('#cap-adapt-start').addEventListener('click', async () => {
      listen();
      try { show(await api('adapt', { style: capture.currentStyle() })); } catch (e) { show({ state: 'failed', message: e.message }); }
    });
    $('#cap-adapt-cancel').addEventListener('click', () => api('adapt/cancel', {}).catch((e) => show({ state: 'failed', message: e.message })));
    show(status);
    if (status.state === 'running') listen();
  }

  init();
  return { show };
})();
