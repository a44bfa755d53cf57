// Trickling requests (issue 21): more connections than the server has workers (48), each sending
// its headers a byte a second, so that no single read ever times out (5 s). Every request must
// arrive within 10 s of its accept: the tricklers are ended at that deadline, the ones queued for
// a worker as soon as they get one, and a normal request behind all of them is answered within
// about the deadline instead of waiting for as long as they trickle.
import assert from 'node:assert/strict';
import net from 'node:net';
import { after, before, test } from 'node:test';

import { api, assertMemoryBounded, assertResponsive, rssKiB, startServer, stopServer } from './attack.mjs';

const DEADLINE_MS = 10000;
// Start-up, the sanitizers and a loaded 2-core machine: what the server may take past the deadline.
const SLACK_MS = 5000;
// The tricklers keep on for longer than that, so a server without the deadline fails the bound.
const TRICKLE_FOR_MS = 3 * DEADLINE_MS;

let server;

before(async () => {
  assert.ok(process.env.PENSCRIPT_BIN, 'PENSCRIPT_BIN names the penscript binary to attack');
  server = await startServer({ prefix: 'penscript-trickle-' });
  await assertResponsive(server, 'at start');
});

after(async () => {
  if (server) await stopServer(server);
});

const sleep = (ms) => new Promise((done) => setTimeout(done, ms));

// A connection that sends the start of a request and then one byte of a header a second.
function trickle(port) {
  const socket = net.connect(port, '127.0.0.1');
  const t = { socket, connected: false, closed: false, closedAt: 0 };
  socket.on('connect', () => {
    t.connected = true;
    socket.write(`GET /api/status HTTP/1.1\r\nHost: 127.0.0.1:${port}\r\nX-Slow: `);
  });
  const end = () => {
    if (!t.closed) t.closedAt = Date.now();
    t.closed = true;
  };
  socket.on('close', end);
  socket.on('error', end);
  socket.on('data', () => {});
  return t;
}

test('100 connections trickling their headers delay a normal request by about the deadline at most', async (t) => {
  const baseRss = rssKiB(server.child.pid);
  const started = Date.now();
  const tricklers = [];
  for (let i = 0; i < 100; ++i) tricklers.push(trickle(server.port));
  for (let i = 0; i < 100 && !tricklers.every((c) => c.connected || c.closed); ++i) await sleep(50);
  assert.ok(tricklers.every((c) => c.connected), 'all 100 connected');
  const ticker = setInterval(() => {
    if (Date.now() - started > TRICKLE_FOR_MS) return;
    for (const c of tricklers) if (!c.closed) c.socket.write('x');
  }, 1000);
  try {
    await sleep(300);  // the tricklers are accepted, and hold every worker, before the request
    const asked = Date.now();
    const s = await api(server, 'status');
    const waited = Date.now() - asked;
    assert.equal(s.status, 200, s.text);
    assert.ok(waited < DEADLINE_MS + SLACK_MS,
              `the status waited ${waited} ms behind the tricklers (deadline ${DEADLINE_MS} ms)`);

    // Every trickler is ended by the server, within about the deadline of its connection.
    for (let i = 0; i < 300 && !tricklers.every((c) => c.closed); ++i) await sleep(100);
    const ended = tricklers.filter((c) => c.closed);
    assert.equal(ended.length, 100, `tricklers ended: ${ended.length} of 100`);
    const longest = Math.max(...ended.map((c) => c.closedAt - started));
    t.diagnostic(`the status waited ${waited} ms; the last trickler was ended after ${longest} ms`);
    assert.ok(longest < DEADLINE_MS + SLACK_MS, `the last trickler was ended after ${longest} ms`);
  } finally {
    clearInterval(ticker);
    for (const c of tricklers) c.socket.destroy();
  }
  await assertResponsive(server, 'after the tricklers');
  assertMemoryBounded(server, baseRss, 64, 'the tricklers');
});
