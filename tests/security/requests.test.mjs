// Attacks on raw sockets against a real `penscript serve` (issue 21): smuggled requests behind a
// refusal, bodies with no bound, deeply nested JSON, file paths for styles, drawings that expand,
// numbers and ids out of range. Each asserts the refusal, that the server still answers within a
// second, that no job started, and that its resident memory stayed bounded.
import assert from 'node:assert/strict';
import { statSync } from 'node:fs';
import { networkInterfaces } from 'node:os';
import path from 'node:path';
import { after, before, beforeEach, test } from 'node:test';

import { api, assertMemoryBounded, assertNoJob, assertResponsive, raw, request, rssKiB, startServer,
         statuses, stopServer } from './attack.mjs';

let server;
let baseRss;  // at the start of each test

before(async () => {
  assert.ok(process.env.PENSCRIPT_BIN, 'PENSCRIPT_BIN names the penscript binary to attack');
  server = await startServer({ prefix: 'penscript-security-' });
  await assertResponsive(server, 'at start');
});

beforeEach(() => {
  baseRss = rssKiB(server.child.pid);
});

after(async () => {
  if (server) await stopServer(server);
});

const jobCount = async () => (await api(server, 'jobs')).json.jobs.length;

// After every attack: answering, idle, no new job, memory bounded.
async function survived(what, jobsBefore, maxGrowthMiB = 64) {
  await assertResponsive(server, what);
  await assertNoJob(server, jobsBefore, what);
  assertMemoryBounded(server, baseRss, maxGrowthMiB, what);
}

test('a refused request closes its connection: what its body hides is never parsed', async () => {
  const jobs = await jobCount();
  const p = server.port;
  // A request that would write a job, hidden at byte 4096 of the refused one's body; it carries
  // the secret, so only the connection's end stops it.
  const hidden = request(p, { path: '/api/write', token: server.token, body: { text: 'smuggled', engine: 'font' } });
  const bodyWith = (prefix) => prefix.padEnd(4096, ' ') + hidden;
  const refused = [
    ['another site\'s origin', 403, request(p, { path: '/api/write', token: server.token,
                                                headers: { Origin: 'http://evil.example' }, body: bodyWith('{}') })],
    ['another port of localhost', 403, request(p, { path: '/api/write', token: server.token,
                                                   headers: { 'Sec-Fetch-Site': 'same-site' }, body: bodyWith('{}') })],
    ['no secret', 401, request(p, { path: '/api/write', body: bodyWith('{}') })],
    ['a form, not JSON', 415, request(p, { path: '/api/write', token: server.token, body: bodyWith('{}') })
      .replace('Content-Type: application/json', 'Content-Type: text/plain')],
    ['a GET with a body', 400, request(p, { method: 'GET', path: '/api/status', token: server.token, body: bodyWith('') })],
    ['a preflight', 405, request(p, { method: 'OPTIONS', path: '/api/write', body: bodyWith('') })],
    ['a wrong Host', 403, request(p, { path: '/api/write', token: server.token, body: bodyWith('{}') })
      .replace(`Host: 127.0.0.1:${p}`, 'Host: evil.example')],
  ];
  for (const [what, status, bytes] of refused) {
    const r = await raw(p, bytes);
    assert.deepEqual(statuses(r.text), [status], `${what}: one answer, ${status} (${r.text.slice(0, 200)})`);
    assert.ok(r.closed, `${what}: the server closed the connection`);
    assert.match(r.text, /Connection: close/i, `${what}: and said so`);
  }
  // A request that is served also ends its connection: a second request after it is not read.
  const two = request(p, { method: 'GET', path: '/api/status', token: server.token }) + hidden;
  const r = await raw(p, two);
  assert.deepEqual(statuses(r.text), [200], 'one request per connection');
  await new Promise((done) => setTimeout(done, 300));  // a smuggled write would have begun by now
  await survived('after the smuggling attempts', jobs);
});

test('bodies are bounded where they arrive: chunked, without a length, too long, on every route', async () => {
  const jobs = await jobCount();
  const p = server.port;
  const head = (extra) => `POST /api/preview HTTP/1.1\r\nHost: 127.0.0.1:${p}\r\nX-Penscript-Token: ${server.token}\r\n` +
                          `Content-Type: application/json\r\n${extra}\r\n`;
  const mib = 'x'.repeat(1 << 20);
  const chunk = `${(1 << 20).toString(16)}\r\n${mib}\r\n`;
  // 64 MiB of chunks offered: refused at the headers, nothing buffered.
  let r = await raw(p, head('Transfer-Encoding: chunked\r\n'), { then: Array(64).fill(chunk) });
  assert.deepEqual(statuses(r.text), [411], `chunked: ${r.text.slice(0, 200)}`);
  assert.ok(r.ms < 1000, `chunked: refused in ${r.ms} ms`);
  r = await raw(p, head(''), { then: Array(16).fill(mib) });
  assert.deepEqual(statuses(r.text), [411], `no Content-Length: ${r.text.slice(0, 200)}`);
  r = await raw(p, [head('Content-Encoding: gzip\r\nContent-Length: 10\r\n'), '0123456789']);
  assert.deepEqual(statuses(r.text), [415], 'a compressed body');
  // 400 MiB announced, 8 MiB sent: refused at once, the rest never waited for.
  r = await raw(p, head(`Content-Length: ${400 << 20}\r\n`), { then: Array(8).fill(mib) });
  assert.deepEqual(statuses(r.text), [413], `too long: ${r.text.slice(0, 200)}`);
  assert.ok(r.ms < 1000, `too long: refused in ${r.ms} ms`);
  // The routes that skipped the check, with 2 MiB each.
  for (const route of ['/api/samples', '/api/samples/import', '/api/styles/hand/adapt', '/api/job/stop']) {
    const body = JSON.stringify({ style: 'hand', text: 'x', content: 'y'.repeat(2 << 20) });
    const bytes = request(p, { path: route, token: server.token, body });
    const split = bytes.indexOf('\r\n\r\n') + 4;
    r = await raw(p, bytes.slice(0, split), { then: [bytes.slice(split)] });
    assert.deepEqual(statuses(r.text), [413], `${route}: ${r.text.slice(0, 200)}`);
  }
  await survived('after the long bodies', jobs);
});

test('JSON nested 200,000 deep is refused before a value is built', async () => {
  const jobs = await jobCount();
  const deep = '['.repeat(200000) + ']'.repeat(200000);
  const cases = [
    ['preview', `{"text":"a","engine":"font","drawings":${deep}}`, 400],
    ['write', `{"text":"a","engine":"font","seed":${deep}}`, 400],
    ['samples', `{"style":"hand","text":"a","strokes":${deep}}`, 400],
    ['samples/import', JSON.stringify({ style: 'hand', name: 'deep.json', content: `{"samples":${deep}}` }), 422],
  ];
  for (const [route, body, status] of cases) {
    const r = await raw(server.port, request(server.port, { path: `/api/${route}`, token: server.token, body }), { timeoutMs: 20000 });
    assert.deepEqual(statuses(r.text), [status], `${route}: ${r.text.slice(0, 300)}`);
    assert.match(r.text, /deeper than/, `${route}: says why`);
  }
  await survived('after the deep JSON', jobs);
});

test('a style is a name over the API, never a file to open', async () => {
  const jobs = await jobCount();
  const answers = new Set();
  for (const style of ['/etc/passwd', '/nonexistent/file.json', '/dev/zero', '../../../etc/passwd',
                       'models/styles/x.json', 'x.psstyle']) {
    const started = Date.now();
    const r = await api(server, 'preview', { text: 'hello', engine: 'rnn', style });
    assert.equal(r.status, 400, `${style}: ${r.text}`);
    assert.ok(Date.now() - started < 2000, `${style}: answered at once`);
    assert.doesNotMatch(r.json.error, /passwd|zero|nonexistent|root/, `${style}: tells nothing of the file`);
    answers.add(r.json.error);
  }
  assert.equal(answers.size, 1, `one answer whether a path exists or not: ${[...answers].join(' | ')}`);
  const unknown = await api(server, 'preview', { text: 'hello', engine: 'rnn', style: 'no-such-style' });
  assert.equal(unknown.status, 400);
  assert.match(unknown.json.error, /unknown style/);
  await survived('after the style paths', jobs);
});

test('drawings have work budgets: <use> fan-out and entity expansion are refused', async () => {
  const jobs = await jobCount();
  // 15 levels of 10 <use> each: 10^15 elements to draw from a 3 kB file.
  let defs = '<path id="l0" d="M0 0 L1 1" stroke="black"/>';
  for (let level = 1; level <= 15; ++level) {
    defs += `<g id="l${level}">` + Array.from({ length: 10 }, () => `<use href="#l${level - 1}"/>`).join('') + '</g>';
  }
  const bomb = `<svg xmlns="http://www.w3.org/2000/svg" width="10mm" height="10mm"><defs>${defs}</defs><use href="#l15"/></svg>`;
  let started = Date.now();
  let r = await api(server, 'drawings', { name: 'bomb.svg', content: bomb });
  assert.equal(r.status, 400, `fan-out: ${r.text}`);
  assert.match(r.json.error, /more than \d+ elements to draw/);
  assert.ok(Date.now() - started < 30000, `fan-out refused in ${Date.now() - started} ms`);

  // Entities expanded into attributes: 3.9 MB of references to a 1 kB entity, which Expat's
  // default allowance (100 times the input) lets become 390 MB before it stops.
  const entity = 'M0 0 L1 1 '.repeat(100);
  const paths = Array.from({ length: 1300 }, () => `<path stroke="black" d="${'&e;'.repeat(1000)}"/>`).join('');
  const expanding = `<?xml version="1.0"?><!DOCTYPE svg [<!ENTITY e "${entity}">]>` +
                    `<svg xmlns="http://www.w3.org/2000/svg" width="10mm" height="10mm">${paths}</svg>`;
  assert.ok(expanding.length > 3.8e6 && expanding.length < 4 << 20, `${expanding.length} bytes`);
  const rssBefore = rssKiB(server.child.pid);
  started = Date.now();
  const parallel = await Promise.all(Array.from({ length: 6 }, () =>
    api(server, 'drawings', { name: 'entities.svg', content: expanding })));
  for (const p of parallel) {
    assert.ok(p.status === 400 || p.status === 503, `entities: ${p.text.slice(0, 200)}`);
    if (p.status === 400) assert.match(p.json.error, /amplification|not a readable SVG/);
  }
  assert.ok(Date.now() - started < 30000, `six expanding files answered in ${Date.now() - started} ms`);
  assertMemoryBounded(server, rssBefore, 200, 'six expanding drawings at once');
  const list = await api(server, 'drawings');
  assert.equal(list.json.drawings.length, 0, 'nothing stored');
  await survived('after the drawings', jobs, 256);
});

test('numbers and ids out of range are refused, not stored or a 500', async () => {
  const jobs = await jobCount();
  const stroke = Array.from({ length: 40 }, (_, i) => [i * 0.5, Math.sin(i) * 2, i * 0.01]);
  stroke[7] = [1e306, -1e306, 0.07];
  let r = await api(server, 'samples', { style: 'hand', text: 'wave', strokes: [stroke] });
  assert.equal(r.status, 422, `a point at 1e306: ${r.text}`);
  assert.match(r.json.error, /off any page/);
  r = await api(server, 'styles');
  assert.equal(r.status, 200, 'the styles still read');
  assert.equal(r.json.styles.length, 0, 'nothing stored');
  r = await api(server, 'samples/99999999999999999999999', undefined, 'DELETE');
  assert.equal(r.status, 404, `a huge id: ${r.text}`);
  r = await api(server, 'drawings/99999999999999999999999', undefined, 'DELETE');
  assert.equal(r.status, 404, `a huge drawing id: ${r.text}`);
  r = await api(server, 'preview', { text: 'a', engine: 'font', margin: 1e306 });
  assert.equal(r.status, 400, `a margin of 1e306: ${r.text}`);
  await survived('after the numbers', jobs);
});

test('the secret: required for the API, taken from the start-up address into a strict cookie', async () => {
  const jobs = await jobCount();
  let res = await fetch(`${server.url}api/status`);
  assert.equal(res.status, 401, 'no secret');
  res = await fetch(`${server.url}api/status`, { headers: { 'X-Penscript-Token': 'f'.repeat(64) } });
  assert.equal(res.status, 401, 'a wrong secret');
  res = await fetch(`${server.url}?token=${'0'.repeat(64)}`, { redirect: 'manual' });
  assert.equal(res.status, 403, 'a wrong token in the address');
  res = await fetch(server.startUrl, { redirect: 'manual' });
  assert.equal(res.status, 303, 'the start-up address sets the cookie and cleans the address');
  assert.equal(res.headers.get('location'), '/');
  const elsewhere = await raw(server.port, `GET //evil.example/?token=${server.token} HTTP/1.1\r\nHost: 127.0.0.1:${server.port}\r\n\r\n`);
  assert.match(elsewhere.text, /\r\nLocation: \/\r\n/, `back to our own page only: ${elsewhere.text.slice(0, 300)}`);
  const cookie = res.headers.get('set-cookie');
  assert.match(cookie, new RegExp(`^penscript_token_${server.port}=${server.token};`));
  assert.match(cookie, /HttpOnly/);
  assert.match(cookie, /SameSite=Strict/);
  const jar = cookie.split(';')[0];
  res = await fetch(`${server.url}api/status`, { headers: { Cookie: jar } });
  assert.equal(res.status, 200, 'the cookie reads');
  res = await fetch(`${server.url}api/home`, { method: 'POST', headers: { Cookie: jar, 'Content-Type': 'application/json' }, body: '{}' });
  assert.equal(res.status, 401, 'the cookie alone does not move the machine: the header must come too');
  res = await fetch(server.url);
  assert.equal(res.status, 200, 'the page itself is served to anyone on this computer');
  assert.equal(res.headers.get('content-security-policy'), "default-src 'self'; frame-ancestors 'none'");
  assert.equal(res.headers.get('x-content-type-options'), 'nosniff');
  assert.equal(res.headers.get('referrer-policy'), 'no-referrer');
  await survived('after the secret checks', jobs);
});

test('a write keeps only the fields it used', async () => {
  const db = path.join(server.dir, 'ui.db');
  const size = () => ['', '-wal'].reduce((n, s) => { try { return n + statSync(db + s).size; } catch { return n; } }, 0);
  const before = size();
  const r = await api(server, 'write', { text: 'ok', engine: 'font', junk: 'j'.repeat(900000) });
  assert.equal(r.status, 200, r.text);
  for (let i = 0; i < 300 && (await api(server, 'status')).json.busy; ++i) await new Promise((d) => setTimeout(d, 100));
  const jobs = (await api(server, 'jobs')).json.jobs;
  assert.equal(jobs[0].state, 'done', JSON.stringify(jobs[0]));
  assert.ok(size() - before < 200000, `the database grew ${size() - before} bytes for a 900 kB request`);
});

test('listening beyond loopback still needs the secret, and says so at start', async () => {
  const wide = await startServer({ prefix: 'penscript-wide-', args: ['--host', '0.0.0.0'] });
  try {
    await new Promise((done) => setTimeout(done, 200));
    assert.match(wide.out(), /listening on 0\.0\.0\.0, beyond this computer: anyone who can see the token/);
    // A client elsewhere on the network, as the machine's own non-loopback address reaches it
    // (127.0.0.1 when there is none), naming localhost in Host as the old check asked.
    const addresses = Object.values(networkInterfaces()).flat().filter((a) => a.family === 'IPv4' && !a.internal);
    const address = addresses.length ? addresses[0].address : '127.0.0.1';
    const bytes = `POST /api/home HTTP/1.1\r\nHost: localhost:${wide.port}\r\nContent-Type: application/json\r\n` +
                  'Content-Length: 2\r\n\r\n{}';
    const r = await new Promise((resolve) => {
      import('node:net').then(({ default: net }) => {
        const socket = net.connect(wide.port, address);
        let text = '';
        socket.on('connect', () => socket.write(bytes));
        socket.on('data', (d) => { text += d; });
        socket.on('close', () => resolve(text));
        socket.on('error', () => resolve(text));
      });
    });
    assert.deepEqual(statuses(r), [401], `from ${address} without the secret: ${r.slice(0, 200)}`);
  } finally {
    await stopServer(wide);
  }
});
