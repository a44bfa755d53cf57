// Browser test of handwriting capture on the Styles page (headless Debian Chromium, playwright-core):
// write a line on the canvas with pointer events, save it, reload and see it stored; write part of
// a line, close the page, and get it offered back; an empty canvas is refused with its reason; the
// stored line appears on the Write page as a style to prime the network from.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { canRun, startServer, launchBrowser, writeOnCanvas } from './harness.mjs';


const sampleCount = (page) => page.locator('#cap-samples li[data-id]').count();

test('capture a line of handwriting in the browser', { timeout: 240000 }, async (t) => {
  if (!canRun(t)) return;
  const { child, url, startUrl } = await startServer({ prefix: 'penscript-capture-' });
  const browser = await launchBrowser();
  try {
    const context = await browser.newContext({ viewport: { width: 1280, height: 860 } });
    const page = await context.newPage();
    const errors = [];
    page.on('pageerror', (e) => errors.push(e.message));
    page.on('dialog', (d) => d.accept());
    await page.goto(startUrl);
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
    await again.goto(startUrl);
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
