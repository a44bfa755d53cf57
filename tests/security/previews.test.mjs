// Previews that would hold the network (issue 21, "one long network preview blocks every other for
// seconds"): a page that asks for ten 30-line previews in a row, each minutes of sampling in this
// build, and then a short one. Each newer preview supersedes the older (docs/web.md, Security):
// the ten answer 409, the short one 200, and the short one is answered in about its own time, not
// after the long ones' sampling; the server answers its status meanwhile.
import assert from 'node:assert/strict';
import { after, before, test } from 'node:test';

import { api, startServer, stopServer } from './attack.mjs';

// The short preview alone takes 5-8 s in the sanitizer build on a loaded 2-core machine; one
// 30-line preview alone over two minutes (docs/benchmarks.md). Generous, and far below the latter.
const SHORT_BOUND_MS = 60000;

let server;

before(async () => {
  assert.ok(process.env.PENSCRIPT_BIN, 'PENSCRIPT_BIN names the penscript binary to attack');
  server = await startServer({ prefix: 'penscript-previews-' });
  // The network loaded before anything is timed.
  assert.equal((await api(server, 'preview', { text: 'Warm.', engine: 'rnn' })).status, 200);
});

after(async () => {
  if (server) await stopServer(server);
});

const longText = Array.from({ length: 30 }, (_, i) => `Line ${i + 1} of a long letter.`).join('\n');

test('ten long previews in a row are superseded and a short one after them is answered', async () => {
  const long = [];
  for (let seq = 1; seq <= 10; ++seq) {
    long.push(api(server, 'preview',
                  { text: longText, engine: 'rnn', seed: seq, preview_page: 'flood', preview_seq: seq }));
  }
  const status = await api(server, 'status');
  assert.equal(status.status, 200, 'the status answers while previews are sampled');
  const started = Date.now();
  const short = await api(server, 'preview',
                          { text: 'Short.', engine: 'rnn', preview_page: 'flood', preview_seq: 11 });
  const shortMs = Date.now() - started;
  assert.equal(short.status, 200, short.text);
  assert.equal(short.json.lines, 1);
  assert.ok(shortMs < SHORT_BOUND_MS, `the short preview took ${shortMs} ms`);
  const answers = await Promise.all(long);
  assert.deepEqual(answers.map((a) => a.status), Array(10).fill(409));
  for (const a of answers) assert.equal(a.json.error, 'superseded by a newer preview');
});
