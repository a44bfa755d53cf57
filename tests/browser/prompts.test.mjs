// The Styles page's prompt lines (web/prompts.json): the first `covering` lines, a handful, hold
// every lowercase and uppercase letter, every digit and the common punctuation, so a user who
// writes only those has given the network every character once.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

const here = path.dirname(fileURLToPath(import.meta.url));
const file = path.join(here, '..', '..', 'web', 'prompts.json');
const doc = JSON.parse(readFileSync(file, 'utf8'));

test('the covering prompts hold every letter, digit and common punctuation mark', () => {
  assert.ok(doc.covering >= 1 && doc.covering <= 8, `a handful of lines, not ${doc.covering}`);
  const written = doc.prompts.slice(0, doc.covering).join('');
  const wanted = 'abcdefghijklmnopqrstuvwxyz' + 'ABCDEFGHIJKLMNOPQRSTUVWXYZ' + '0123456789' + doc.punctuation;
  const missing = [...wanted].filter((c) => !written.includes(c));
  assert.deepEqual(missing, [], 'characters no covering prompt holds');
  for (const c of '.,;:!?\'"-()') assert.ok(doc.punctuation.includes(c), `common punctuation ${c}`);
});

test('every prompt is one line the server accepts and the network can read', () => {
  assert.ok(doc.prompts.length >= 20, 'enough lines for 20 samples');
  assert.equal(new Set(doc.prompts).size, doc.prompts.length, 'no prompt twice');
  for (const p of doc.prompts) {
    assert.match(p, /^[ -~]+$/, `printable ASCII only: ${p}`);
    assert.ok(p.length <= 60, `short enough to write on one line: ${p}`);
    assert.equal(p, p.trim(), `no leading or trailing space: ${p}`);
  }
});
