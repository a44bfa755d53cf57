// How long a short preview waits while a long one is being sampled (issue 21: "one long network
// preview blocks every other for seconds"). Starts `penscript serve` (the binary in argv[2] or
// PENSCRIPT_BIN), times a short preview alone, a long one (30 lines, the network) alone, and then,
// REPEATS times, a short preview asked for 1 s after a long one of the same page began: the Write
// page typing one more character while the previous text is sampled. Prints the medians and the
// long ones' statuses (409: superseded). A penscript from before supersession ignores the
// preview_page and preview_seq fields, so the same script measures both.
//   node bench/preview_wait.mjs build/test/penscript [REPEATS]
import { spawn } from 'node:child_process';
import { mkdtempSync } from 'node:fs';
import { tmpdir } from 'node:os';
import path from 'node:path';

const bin = process.argv[2] || process.env.PENSCRIPT_BIN;
const repeats = Number(process.argv[3] || 5);
if (!bin) throw new Error('usage: node bench/preview_wait.mjs PENSCRIPT [REPEATS]');

function startServer() {
  const dir = mkdtempSync(path.join(tmpdir(), 'penscript-preview-bench-'));
  const child = spawn(bin, ['serve', '--http-port', '0', '--db', path.join(dir, 'bench.db')],
                      { stdio: ['ignore', 'pipe', 'inherit'] });
  return new Promise((resolve, reject) => {
    let out = '';
    child.stdout.on('data', (d) => {
      out += d;
      const m = out.match(/http:\/\/[^\s]+:(\d+)\/\?token=([0-9a-f]+)/);
      if (m) resolve({ child, base: `http://127.0.0.1:${m[1]}`, token: m[2] });
    });
    child.on('exit', (code) => reject(new Error(`serve exited ${code}`)));
  });
}

const longText = Array.from({ length: 30 }, (_, i) => `Line ${i + 1} of a long letter.`).join('\n');
const sleep = (ms) => new Promise((r) => setTimeout(r, ms));
const median = (xs) => [...xs].sort((a, b) => a - b)[Math.floor(xs.length / 2)];

const server = await startServer();
let seq = 0;
async function preview(text, seed) {
  const t0 = performance.now();
  const res = await fetch(`${server.base}/api/preview`, {
    method: 'POST',
    headers: { 'Content-Type': 'application/json', 'X-Penscript-Token': server.token },
    // A new seed each time: the server's cache would otherwise answer a repeat at once.
    body: JSON.stringify({ text, engine: 'rnn', seed, preview_page: 'bench', preview_seq: ++seq }),
  });
  await res.arrayBuffer();
  return { status: res.status, ms: performance.now() - t0 };
}

try {
  await preview('Warm.', 1);  // loads the network
  const shortAlone = [], longAlone = [], shortBehind = [], longStatus = [];
  for (let i = 0; i < repeats; ++i) shortAlone.push((await preview('Short.', 100 + i)).ms);
  longAlone.push((await preview(longText, 200)).ms);
  for (let i = 0; i < repeats; ++i) {
    const long = preview(longText, 300 + i);
    await sleep(1000);
    shortBehind.push((await preview('Short.', 400 + i)).ms);
    longStatus.push((await long).status);
  }
  const f = (x) => `${(x / 1000).toFixed(2)} s`;
  console.log(`short preview alone:            median ${f(median(shortAlone))} of ${repeats}`);
  console.log(`long preview (30 lines) alone:  ${f(longAlone[0])}`);
  console.log(`short preview 1 s into a long:  median ${f(median(shortBehind))} of ${repeats}` +
              ` (${shortBehind.map(f).join(', ')})`);
  console.log(`the long previews answered:     ${longStatus.join(', ')}`);
} finally {
  server.child.kill('SIGTERM');
}
