// Starving the server (issue 21): event streams and slow clients by the dozen while a job runs.
// Stop, Pause and the status must still answer within a second, the oldest streams are ended
// past the limit, and SIGTERM ends the server with the job stopped and the pen lifted.
import assert from 'node:assert/strict';
import net from 'node:net';
import { after, before, test } from 'node:test';

import { api, assertMemoryBounded, assertResponsive, rssKiB, startServer, stopServer } from './attack.mjs';

let server;

before(async () => {
  assert.ok(process.env.PENSCRIPT_BIN, 'PENSCRIPT_BIN names the penscript binary to attack');
  server = await startServer({ prefix: 'penscript-starve-' });
  await assertResponsive(server, 'at start');
});

after(async () => {
  if (server) await stopServer(server);
});

const sleep = (ms) => new Promise((done) => setTimeout(done, ms));

// A connection that sends `bytes` and then nothing; `closed` turns true when the server ends it.
function hold(port, bytes) {
  const socket = net.connect(port, '127.0.0.1');
  const held = { socket, closed: false, data: '' };
  socket.on('connect', () => socket.write(bytes));
  socket.on('data', (d) => { held.data += d.toString('latin1'); });
  socket.on('close', () => { held.closed = true; });
  socket.on('error', () => { held.closed = true; });
  return held;
}

async function timed(what, promise) {
  const started = Date.now();
  const r = await promise;
  const ms = Date.now() - started;
  assert.ok(ms < 1000, `${what} took ${ms} ms`);
  return r;
}

test('event streams and slow clients by the dozen leave Pause, Resume, Stop and the status reachable', async () => {
  const p = server.port;
  const baseRss = rssKiB(server.child.pid);
  const text = 'The quick brown fox jumps over the lazy dog. '.repeat(6);
  const w = await api(server, 'write', { text, engine: 'font' });
  assert.equal(w.status, 200, w.text);
  await timed('pause', api(server, 'job/pause', {}));

  const streams = [];
  for (let i = 0; i < 16; ++i) {
    streams.push(hold(p, `GET /api/events HTTP/1.1\r\nHost: 127.0.0.1:${p}\r\nX-Penscript-Token: ${server.token}\r\n\r\n`));
    await sleep(20);  // in order, so "the oldest" is well defined
  }
  // Slow clients: half a request line, half the headers, a body announced and never sent.
  const slow = [];
  for (let i = 0; i < 12; ++i) slow.push(hold(p, 'GET /api/sta'));
  for (let i = 0; i < 12; ++i) slow.push(hold(p, `GET /api/status HTTP/1.1\r\nHost: 127.0.0.1:${p}\r\nX-Pen`));
  for (let i = 0; i < 12; ++i) {
    slow.push(hold(p, `POST /api/preview HTTP/1.1\r\nHost: 127.0.0.1:${p}\r\nX-Penscript-Token: ${server.token}\r\n` +
                      'Content-Type: application/json\r\nContent-Length: 100000\r\n\r\n{"te'));
  }
  await sleep(300);

  const s = await timed('the status', api(server, 'status'));
  assert.equal(s.status, 200);
  assert.equal(s.json.job.state, 'paused', JSON.stringify(s.json.job));
  assert.equal((await timed('resume', api(server, 'job/resume', {}))).status, 200);
  assert.equal((await timed('pause again', api(server, 'job/pause', {}))).status, 200);
  assert.equal((await timed('stop', api(server, 'job/stop', {}))).status, 200);

  const ended = streams.filter((h) => h.closed).length;
  assert.ok(ended >= 8, `the oldest streams past the limit of 8 were ended (${ended} of 16)`);
  assert.ok(streams.slice(0, 8).every((h) => h.closed), 'the oldest first');
  assert.ok(!streams[15].closed, 'the newest stream stays');
  assert.match(streams[15].data, /text\/event-stream/, 'and it is a stream');

  // Slow clients are dropped within the socket timeout (5 s) of getting a worker, and by the
  // request deadline (10 s from the accept) however long they waited for one; allow 12 s.
  for (let i = 0; i < 120 && !slow.every((h) => h.closed); ++i) await sleep(100);
  assert.ok(slow.every((h) => h.closed), `slow clients dropped: ${slow.filter((h) => h.closed).length} of ${slow.length}`);
  for (let i = 0; i < 100 && (await api(server, 'status')).json.busy; ++i) await sleep(100);
  const jobs = (await api(server, 'jobs')).json.jobs;
  assert.equal(jobs[0].state, 'stopped', JSON.stringify(jobs[0]));
  assertMemoryBounded(server, baseRss, 64, 'the streams and slow clients');
  for (const h of [...streams, ...slow]) h.socket.destroy();
});

test('SIGTERM during a job ends the server, the job stopped with the pen lifted', async () => {
  const w = await api(server, 'write', { text: 'The quick brown fox jumps over the lazy dog. '.repeat(6), engine: 'font' });
  assert.equal(w.status, 200, w.text);
  // Past the homing (slow on a loaded machine), so the pen is on the paper.
  let drawing = false;
  for (let i = 0; i < 600 && !drawing; ++i) {
    const j = (await api(server, 'status')).json.job;
    drawing = Boolean(j && j.state === 'running' && j.moves_done > 0);
    if (!drawing) await sleep(50);
  }
  assert.ok(drawing, 'the job is drawing');
  let out = '';
  server.child.stdout.on('data', (d) => { out += d; });
  const started = Date.now();
  const code = await stopServer(server);
  assert.equal(code, 0, `exit code (${out})`);
  assert.ok(Date.now() - started < 10000, `ended in ${Date.now() - started} ms`);
  // The same database, served again: the job stopped, not interrupted (the pen lifted).
  const again = await startServer({ dir: server.dir });
  server = again;
  const jobs = (await api(server, 'jobs')).json.jobs;
  assert.equal(jobs[0].state, 'stopped', JSON.stringify(jobs[0]));
  assert.match(jobs[0].message, /pen lifted/, JSON.stringify(jobs[0]));
});
