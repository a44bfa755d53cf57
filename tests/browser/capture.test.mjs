// Browser test of handwriting capture on the Styles page (headless Debian Chromium, playwright-core):
// write a line on the canvas with pointer events, save it, reload and see it stored; write part of
// a line, close the page, and get it offered back; an empty canvas is refused with its reason; the
// stored line appears on the Write page as a style to prime the network from.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { spawn } from 'node:child_process';
import { mkdtempSync, existsSync } from 'node:fs';
import { tmpdir } from 'node:os';
import path from 'node:path';
import { chromium } from 'playwright-core';

const penscript = process.env.PENSCRIPT_BIN;
const chromiumPath = process.env.CHROMIUM || '/usr/bin/chromium';

function startServer() {
  const dir = mkdtempSync(path.join(tmpdir(), 'penscript-capture-'));
  const child = spawn(penscript, ['serve', '--http-port', '0', '--vm-speed', '400', '--db', path.join(dir, 'ui.db')],
                      { stdio: ['ignore', 'pipe', 'pipe'] });
  let stderr = '';
  child.stderr.on('data', (d) => { stderr += d; });
  return new Promise((resolve, reject) => {
    let out = '';
    // Under `nice -n 15` on a loaded machine the sanitizer build can take a minute to start; on
    // giving up, end the server too, or node waits for it until ctest's timeout.
    const timer = setTimeout(() => {
      child.kill('SIGTERM');
      reject(new Error('serve did not start in 150 s: ' + stderr));
    }, 150000);
    child.stdout.on('data', (d) => {
      out += d;
      const m = out.match(/http:\/\/[^\s]+:(\d+)\//);
      if (m) { clearTimeout(timer); resolve({ child, url: `http://127.0.0.1:${m[1]}/` }); }
    });
    child.on('exit', (code) => reject(new Error(`serve exited ${code}: ${stderr}`)));
  });
}

// Writes `words` wavy strokes across the canvas with the mouse (pointer events), a pen lift
// between words; each stroke is 60 pointer moves.
async function writeOnCanvas(page, words) {
  const box = await page.locator('#cap-canvas').boundingBox();
  const y0 = box.y + box.height * 0.55;
  const wordWidth = (box.width - 40) / words;
  for (let w = 0; w < words; ++w) {
    const x0 = box.x + 20 + w * wordWidth;
    await page.mouse.move(x0, y0);
    await page.mouse.down();
    for (let i = 1; i <= 60; ++i) {
      const a = i / 60;
      await page.mouse.move(x0 + a * (wordWidth - 12), y0 - 30 * Math.abs(Math.sin(a * Math.PI * 4)));
    }
    await page.mouse.up();
  }
}

const sampleCount = (page) => page.locator('#cap-samples li[data-id]').count();

test('capture a line of handwriting in the browser', { timeout: 240000 }, async (t) => {
  if (!penscript || !existsSync(chromiumPath)) {
    t.skip('needs PENSCRIPT_BIN and Debian chromium');
    return;
  }
  const { child, url } = await startServer();
  const browser = await chromium.launch({
    executablePath: chromiumPath,
    args: ['--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run', '--disable-background-networking',
           '--disable-component-update', '--disable-sync'],
  });
  try {
    const context = await browser.newContext({ viewport: { width: 1280, height: 860 } });
    const page = await context.newPage();
    const errors = [];
    page.on('pageerror', (e) => errors.push(e.message));
    page.on('dialog', (d) => d.accept());
    await page.goto(url);
    await page.click('button[data-page="styles"]');
    await page.selectOption('#cap-style', { label: 'New style…' });
    await page.fill('#cap-new-name', 'test-hand');
    await page.press('#cap-new-name', 'Enter');
    await page.waitForFunction(() => document.querySelector('#cap-style').value === 'test-hand');
    const prompt = await page.textContent('#cap-prompt');
    assert.equal(prompt, 'The quick brown fox jumps over the lazy dog.');

    // The UI mirrors the server's checks: an empty canvas is refused before anything is sent.
    await page.click('#cap-save');
    assert.equal(await page.textContent('#cap-msg'), 'the canvas is empty: write the line, then save it');

    await writeOnCanvas(page, 9);
    await page.click('#cap-save');
    await page.waitForFunction(() => /^Saved/.test(document.querySelector('#cap-msg').textContent), null,
                               { timeout: 30000 });
    assert.equal(await sampleCount(page), 1);
    assert.notEqual(await page.textContent('#cap-prompt'), prompt, 'the next line is asked for');

    // Reloaded, the line is still there: it is in SQLite, not in the page.
    await page.reload();
    await page.click('button[data-page="styles"]');
    await page.waitForFunction(() => document.querySelectorAll('#cap-samples li[data-id]').length === 1);
    assert.equal(await page.textContent('#cap-samples .sample-text'), prompt);
    assert.equal(await page.inputValue('#cap-style'), 'test-hand');
    const exported = await (await page.request.get(url + 'api/samples/export?style=test-hand')).json();
    assert.equal(exported.samples[0].text, prompt);
    assert.ok(exported.samples[0].strokes.length >= 9, 'each pen lift kept');
    assert.ok(exported.samples[0].strokes[0].length >= 30, 'the coalesced pointer moves kept');
    const times = exported.samples[0].strokes.flat().map((p) => p[2]);
    assert.ok(times[times.length - 1] > times[0], 'timestamps kept');

    // Write part of the next line and close the page without saving: it is offered back.
    const second = await page.textContent('#cap-prompt');
    await writeOnCanvas(page, 9);
    await page.close();
    const again = await context.newPage();
    again.on('pageerror', (e) => errors.push(e.message));
    again.on('dialog', (d) => d.accept());
    await again.goto(url);
    await again.click('button[data-page="styles"]');
    await again.waitForSelector('#cap-recover:not([hidden])');
    assert.match(await again.textContent('#cap-recover-text'), /unsaved line of the style "test-hand"/);
    await again.click('#cap-restore');
    assert.equal(await again.textContent('#cap-prompt'), second);
    await again.click('#cap-save');
    await again.waitForFunction(() => /^Saved/.test(document.querySelector('#cap-msg').textContent), null,
                                { timeout: 30000 });
    assert.equal(await sampleCount(again), 2);
    assert.equal(await again.evaluate(() => localStorage.getItem('penscript.capture.draft')), null,
                 'a saved line is no longer kept as a draft');

    // The Write page offers the network primed from each stored line.
    await again.click('button[data-page="write"]');
    const engines = await again.locator('#engine option').allTextContents();
    if (engines.includes('rnn')) {
      await again.selectOption('#engine', 'rnn');
      const primed = await again.locator('#style optgroup.primed option').count();
      assert.equal(primed, 2, 'one priming choice per stored line');
    }
    assert.deepEqual(errors, [], 'no script errors on the page');
  } finally {
    await browser.close();
    child.kill('SIGTERM');
  }
});
