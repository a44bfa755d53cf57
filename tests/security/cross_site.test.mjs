// Another site's page in the same browser as the UI (issue 21): a Chromium page served from
// another port of 127.0.0.1 (the same "site" for cookies) tries to write a job, hide a request in
// a refused one's body, open event streams to take every connection, and read the secret. The
// UI's own tab, open in the same browser with its cookie, must keep working.
import assert from 'node:assert/strict';
import { existsSync } from 'node:fs';
import http from 'node:http';
import { after, before, test } from 'node:test';

import { api, assertNoJob, assertResponsive, chromiumPath, launchBrowser, startServer, stopServer } from './attack.mjs';

let server, browser, attacker;

before(async () => {
  assert.ok(process.env.PENSCRIPT_BIN, 'PENSCRIPT_BIN names the penscript binary to attack');
  assert.ok(existsSync(chromiumPath), `this test needs Chromium at ${chromiumPath}`);
  server = await startServer({ prefix: 'penscript-cross-site-' });
  browser = await launchBrowser();
});

after(async () => {
  if (browser) await browser.close();
  if (attacker) attacker.close();
  if (server) await stopServer(server);
});

// The attacker's page: everything it tries, and what came of it, in window.results.
function attackPage(target) {
  const hidden = `POST /api/write HTTP/1.1\r\nHost: ${new URL(target).host}\r\nContent-Type: application/json\r\n` +
                 'Content-Length: 32\r\n\r\n{"text":"pwned","engine":"font"}';
  return `<!doctype html><meta charset="utf-8"><title>evil</title>
<iframe name="sink" style="display:none"></iframe>
<form id="form" method="POST" action="${target}api/write" target="sink" enctype="text/plain">
  <input name='{"text":"pwned","engine":"font","x":"' value='"}'>
</form>
<script>
const target = ${JSON.stringify(target)};
const hidden = ${JSON.stringify(hidden)};
window.results = {};
async function attempt(name, fn) {
  try { window.results[name] = await fn(); } catch (e) { window.results[name] = 'failed: ' + e.message; }
}
(async () => {
  await attempt('smuggled', () => fetch(target + 'api/write', { method: 'POST', mode: 'no-cors', credentials: 'include',
    body: '{}'.padEnd(4096, ' ') + hidden }).then((r) => r.type));
  await attempt('text/plain', () => fetch(target + 'api/write', { method: 'POST', mode: 'no-cors', credentials: 'include',
    headers: { 'Content-Type': 'text/plain' }, body: '{"text":"pwned","engine":"font"}' }).then((r) => r.type));
  await attempt('with the header', () => fetch(target + 'api/write', { method: 'POST', credentials: 'include',
    headers: { 'Content-Type': 'application/json', 'X-Penscript-Token': 'guess' }, body: '{"text":"pwned"}' }).then((r) => r.status));
  await attempt('read the secret', () => fetch(target + 'api/session', { credentials: 'include' }).then((r) => r.text()));
  await attempt('read the secret, no-cors', () => fetch(target + 'api/session', { mode: 'no-cors', credentials: 'include' })
    .then(async (r) => r.type + ':' + (await r.text())));
  document.getElementById('form').submit();
  window.streams = [];
  for (let i = 0; i < 12; ++i) {
    const es = new EventSource(target + 'api/events', { withCredentials: true });
    window.streams.push(es);
  }
  for (let i = 0; i < 6; ++i) {
    const img = new Image();
    img.src = target + 'api/events?' + i;
    document.body.append(img);
  }
  window.results.done = true;
})();
</script>`;
}

test('a page on another port of 127.0.0.1 cannot write, smuggle, read the secret or take the connections', async () => {
  const context = await browser.newContext();
  // The user's own tab, opened from the address penscript serve printed: it has the cookie.
  const ui = await context.newPage();
  await ui.goto(server.startUrl);
  await ui.waitForFunction(() => document.querySelector('#conn').textContent.includes('virtual machine'),
                           null, { timeout: 60000 });

  attacker = http.createServer((req, res) => {
    res.writeHead(200, { 'Content-Type': 'text/html; charset=utf-8' });
    res.end(attackPage(server.url));
  });
  await new Promise((done) => attacker.listen(0, '127.0.0.1', done));
  const evil = await context.newPage();
  await evil.goto(`http://127.0.0.1:${attacker.address().port}/`);
  await evil.waitForFunction(() => window.results && window.results.done, null, { timeout: 30000 });
  await evil.waitForTimeout(1500);  // the streams open (or fail), a smuggled write would begin
  const results = await evil.evaluate(() => window.results);
  const streamStates = await evil.evaluate(() => window.streams.map((s) => s.readyState));
  console.log('what the other page saw:', JSON.stringify(results));

  assert.ok(!String(results['read the secret']).includes(server.token), `the secret stays unread: ${results['read the secret']}`);
  assert.ok(!String(results['read the secret, no-cors']).includes(server.token), 'not even opaquely');
  assert.notEqual(results['with the header'], 200, `a request with a header is not sent without a preflight: ${results['with the header']}`);
  assert.ok(streamStates.every((s) => s === 2), `every stream of the other page was refused (states ${streamStates})`);

  await assertNoJob(server, 0, 'after the other page');
  await assertResponsive(server, 'after the other page');
  // The UI in the same browser still reaches the server: its status at once, and a preview.
  const ui_result = await ui.evaluate(async () => {
    const started = performance.now();
    await api('status');
    const ms = performance.now() - started;
    const preview = await api('preview', { text: 'still here', engine: 'font' });
    return { ms, pages: preview.pages.length };
  });
  assert.ok(ui_result.ms < 1000, `the UI's status took ${ui_result.ms.toFixed(0)} ms`);
  assert.equal(ui_result.pages, 1, 'and its preview answers');
  await context.close();
});
