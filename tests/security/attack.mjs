// What the security tests share (issue 21): a real `penscript serve` on 127.0.0.1, bytes sent to it
// on raw sockets, and the checks every attack ends with: the server still answers its own page
// within a second, no job was started, and its resident memory stayed bounded.
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import net from 'node:net';

import { startServer as startUi } from '../browser/harness.mjs';

export { launchBrowser, chromiumPath, penscript } from '../browser/harness.mjs';

// `penscript serve` as the browser tests start it. Under AddressSanitizer, freed memory is held
// back (256 MB by default) and so counts as resident: a small quarantine makes the resident
// memory the server's own.
export function startServer(options = {}) {
  const asan = [process.env.ASAN_OPTIONS, 'quarantine_size_mb=4'].filter(Boolean).join(':');
  return startUi({ ...options, env: { ...(options.env || {}), ASAN_OPTIONS: asan } });
}

// Sends `data` on a fresh connection and collects everything the server answers until it closes
// the connection or `timeoutMs` passes; `then` is sent once the first answer arrives (the rest of
// a body the server should not wait for: sent at once, the server's reset on close could discard
// its answer before it is read). Resolves { text, closed, ms }: `closed` says the server ended the
// connection (rather than the timeout).
export function raw(port, data, { timeoutMs = 5000, then = [] } = {}) {
  return new Promise((resolve) => {
    const started = Date.now();
    const socket = net.connect(port, '127.0.0.1');
    const chunks = [];
    let done = false;
    const finish = (closed) => {
      if (done) return;
      done = true;
      clearTimeout(timer);
      socket.destroy();
      resolve({ text: Buffer.concat(chunks).toString('latin1'), closed, ms: Date.now() - started });
    };
    const timer = setTimeout(() => finish(false), timeoutMs);
    let answered = false;
    socket.on('data', (d) => {
      chunks.push(d);
      if (answered) return;
      answered = true;
      for (const part of then) socket.write(part);
    });
    socket.on('end', () => finish(true));
    socket.on('close', () => finish(true));
    socket.on('error', () => finish(true));  // a reset after the answer: the server closed it
    socket.on('connect', () => {
      for (const part of Array.isArray(data) ? data : [data]) socket.write(part);
    });
  });
}

// The status lines of every HTTP response in `text` ("HTTP/1.1 403 Forbidden" -> 403).
export function statuses(text) {
  return [...text.matchAll(/HTTP\/1\.[01] (\d{3})/g)].map((m) => Number(m[1]));
}

// One request as a script sends it: with the secret in its header unless `token` is null.
export function request(port, { method = 'POST', path, body, token, headers = {} }) {
  const lines = [`${method} ${path} HTTP/1.1`, `Host: 127.0.0.1:${port}`];
  if (token) lines.push(`X-Penscript-Token: ${token}`);
  const payload = body === undefined ? '' : (typeof body === 'string' ? body : JSON.stringify(body));
  if (body !== undefined || method === 'POST') {
    lines.push('Content-Type: application/json', `Content-Length: ${Buffer.byteLength(payload)}`);
  }
  for (const [k, v] of Object.entries(headers)) lines.push(`${k}: ${v}`);
  return lines.join('\r\n') + '\r\n\r\n' + payload;
}

// The JSON API through fetch, with the secret.
export async function api(server, path, body, method) {
  const init = { method: method || (body === undefined ? 'GET' : 'POST'),
                 headers: { 'X-Penscript-Token': server.token } };
  if (body !== undefined) {
    init.headers['Content-Type'] = 'application/json';
    init.body = JSON.stringify(body);
  }
  const res = await fetch(`${server.url}api/${path}`, init);
  const text = await res.text();
  let json = null;
  try { json = JSON.parse(text); } catch { /* not JSON */ }
  return { status: res.status, json, text, headers: res.headers };
}

// The server's resident memory, KiB.
export function rssKiB(pid) {
  const m = readFileSync(`/proc/${pid}/status`, 'utf8').match(/VmRSS:\s+(\d+) kB/);
  return m ? Number(m[1]) : NaN;
}

// The server answers its status, for its own page, within a second.
export async function assertResponsive(server, what) {
  const started = Date.now();
  const r = await api(server, 'status');
  const ms = Date.now() - started;
  assert.equal(r.status, 200, `${what}: the status answers (${r.text})`);
  assert.ok(ms < 1000, `${what}: the status took ${ms} ms`);
  return r.json;
}

// No job was started: the store has no more jobs than before and the machine is idle.
export async function assertNoJob(server, jobsBefore, what) {
  const r = await api(server, 'jobs');
  assert.equal(r.status, 200);
  assert.equal(r.json.jobs.length, jobsBefore, `${what}: no job was started (${r.text})`);
  const s = await api(server, 'status');
  assert.equal(s.json.busy, false, `${what}: the machine is idle`);
}

// The resident memory grew by at most `maxGrowthMiB` since `baseKiB`.
export function assertMemoryBounded(server, baseKiB, maxGrowthMiB, what) {
  const now = rssKiB(server.child.pid);
  assert.ok(now - baseKiB < maxGrowthMiB * 1024,
            `${what}: resident memory grew ${((now - baseKiB) / 1024).toFixed(0)} MiB (at most ${maxGrowthMiB})`);
}

// Ends the server and waits for it.
export function stopServer(server) {
  return new Promise((resolve) => {
    if (server.child.exitCode !== null) return resolve(server.child.exitCode);
    server.child.once('exit', (code) => resolve(code));
    server.child.kill('SIGTERM');
  });
}
