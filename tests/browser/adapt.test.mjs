// Browser test of post-training on the Styles page (headless Debian Chromium, playwright-core):
// a style with one line is refused with the reason; with two lines, Adapt shows the steps, the
// loss and the elapsed time, then "Saved — use it on the Write page", and the Write page offers
// the adapted style. The server runs on a data folder of its own whose network is a tiny one,
// trained for one step here by `penscript train` on synthetic lines of the prompts' text, so the
// test takes seconds and the shipped model is never trained.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { spawnSync } from 'node:child_process';
import { mkdtempSync, mkdirSync, existsSync, readFileSync, writeFileSync, symlinkSync } from 'node:fs';
import { tmpdir } from 'node:os';
import path from 'node:path';
import { penscript, canRun, startServer, launchBrowser, writeOnCanvas } from './harness.mjs';

const repo = process.env.PENSCRIPT_SOURCE_DIR;

// A corpus line of `text` (docs/corpus.md): a small zig-zag per letter, a pen lift per word.
function record(text) {
  const points = [];
  let x = 0;
  for (const word of text.split(' ')) {
    for (const c of word) {
      const code = c.charCodeAt(0);
      for (let j = 0; j < 4; ++j) points.push([x + j * 0.4, -((code * 7 + j * 3) % 5) * 0.6, 0]);
      x += 2;
    }
    if (points.length) points[points.length - 1][2] = 1;
    x += 1.5;
  }
  return JSON.stringify({ text, writer: 0, font: 'test', points });
}

// A data folder (PENSCRIPT_DATA) with the shipped profiles, fonts and UI, and a tiny network that
// knows the prompts' characters. CTest runs this test only with a penscript that has the network,
// so any training error is a failure.
function tinyDataDir() {
  const dir = mkdtempSync(path.join(tmpdir(), 'penscript-adapt-ui-'));
  for (const shipped of ['profiles', 'data', 'web']) symlinkSync(path.join(repo, shipped), path.join(dir, shipped));
  const corpus = path.join(dir, 'corpus');
  mkdirSync(corpus);
  mkdirSync(path.join(dir, 'models'));
  const prompts = JSON.parse(readFileSync(path.join(repo, 'web', 'prompts.json'), 'utf8')).prompts;
  writeFileSync(path.join(corpus, 'train.jsonl'), prompts.map(record).join('\n') + '\n');
  writeFileSync(path.join(corpus, 'valid.jsonl'), prompts.slice(0, 2).map(record).join('\n') + '\n');
  const r = spawnSync(penscript, ['train', '--corpus', corpus, '-o', path.join(dir, 'models', 'handwriting.psrnn'),
                                  '--steps', '1', '--batch', '2', '--hidden', '12', '--layers', '2', '--window', '2',
                                  '--mixtures', '3', '--valid-lines', '2', '--validate-every', '1', '--threads', '1'],
                      { encoding: 'utf8', env: { ...process.env, ASAN_OPTIONS: 'detect_leaks=0' } });
  if (r.status !== 0) throw new Error('penscript train failed: ' + r.stdout + r.stderr);
  return dir;
}

async function saveLine(page) {
  await writeOnCanvas(page, 9);
  await page.click('#cap-save');
  await page.waitForFunction(() => /^Saved/.test(document.querySelector('#cap-msg').textContent), null,
                             { timeout: 30000 });
}

test('post-train a style from the Styles page', { timeout: 560000 }, async (t) => {
  if (!canRun(t, ['PENSCRIPT_SOURCE_DIR'])) return;
  const data = tinyDataDir();
  const { child, url, startUrl } = await startServer({ dir: data, env: { PENSCRIPT_DATA: data, ASAN_OPTIONS: 'detect_leaks=0' } });
  const browser = await launchBrowser();
  try {
    const page = await (await browser.newContext({ viewport: { width: 1280, height: 860 } })).newPage();
    const errors = [];
    page.on('pageerror', (e) => errors.push(e.message));
    await page.goto(startUrl);
    await page.click('button[data-page="styles"]');
    await page.selectOption('#cap-style', { label: 'New style…' });
    await page.fill('#cap-new-name', 'test-hand');
    await page.press('#cap-new-name', 'Enter');
    await page.waitForFunction(() => document.querySelector('#cap-style').value === 'test-hand');
    await saveLine(page);

    const row = '#adapt-list li[data-style="test-hand"]';
    await page.waitForSelector(row);
    // One line is too few: one is held out to check the training.
    await page.click(`${row} .adapt-start`);
    await page.waitForFunction((r) => /needs at least 2 lines/.test(document.querySelector(r + ' .adapt-out').textContent),
                               row, { timeout: 30000 });

    await saveLine(page);
    // Everything the row shows while it runs, kept as it changes.
    await page.evaluate((r) => {
      window.adaptTexts = [];
      new MutationObserver(() => window.adaptTexts.push(document.querySelector(r + ' .adapt-out').textContent))
          .observe(document.querySelector('#adapt-list'), { childList: true, subtree: true, characterData: true });
    }, row);
    await page.click(`${row} .adapt-start`);
    await page.waitForFunction((r) => /^Saved — use it on the Write page/.test(document.querySelector(r + ' .adapt-out').textContent),
                               row, { timeout: 420000 });
    const texts = await page.evaluate(() => window.adaptTexts);
    assert.ok(texts.some((s) => /^Step \d+ of 40 · training loss \d+\.\d{3} .* elapsed$/.test(s)),
              'progress was shown: ' + texts.slice(0, 5).join(' | '));
    assert.ok(texts.some((s) => /held-out loss \d+\.\d{3}, best \d+\.\d{3}/.test(s)), 'the held-out loss was shown');
    const bar = await page.$eval(`${row} progress`, (p) => ({ value: p.value, max: p.max, hidden: p.hidden }));
    assert.deepEqual(bar, { value: 40, max: 40, hidden: false });
    assert.match(await page.textContent(`${row} .adapt-out`), /held-out loss \d+\.\d{3} → \d+\.\d{3} nats\/point/);
    assert.equal(await page.isHidden(`${row} .adapt-cancel`), true, 'no Cancel once it is over');
    await page.waitForFunction((r) => /adapted\)/.test(document.querySelector(r + ' .adapt-name').textContent), row);

    // The Write page offers the adapted style next to the priming choices.
    await page.click('button[data-page="write"]');
    await page.selectOption('#engine', 'rnn');
    assert.deepEqual(await page.locator('#style optgroup.adapted option').allTextContents(), ['test-hand: post-trained']);
    assert.equal(await page.locator('#style optgroup.primed option').count(), 2);
    assert.ok(existsSync(path.join(data, 'models', 'styles', 'test-hand.psstyle')));
    assert.deepEqual(errors, [], 'no script errors on the page');
  } finally {
    await browser.close();
    child.kill('SIGTERM');
  }
});
