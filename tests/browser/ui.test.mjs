// Browser test of the web UI: headless Debian Chromium driven by playwright-core. It starts
// `penscript serve` with the virtual machine, types text, sees the preview, homes, writes, watches
// progress reach 100 %, and saves a screenshot (docs/images/web-ui.png when UPDATE_SCREENSHOT=1).
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { copyFileSync } from 'node:fs';
import path from 'node:path';
import { canRun, startServer, launchBrowser } from './harness.mjs';

const repo = process.env.PENSCRIPT_SOURCE_DIR;

test('write on the virtual machine from the browser', { timeout: 240000 }, async (t) => {
  if (!canRun(t)) return;
  const { child, url, startUrl, dir } = await startServer({ prefix: 'penscript-ui-' });
  const browser = await launchBrowser();
  try {
    const page = await browser.newPage({ viewport: { width: 1280, height: 860 } });
    const errors = [];
    page.on('pageerror', (e) => errors.push(e.message));
    await page.goto(startUrl);
    await page.fill('#text', 'Hello, browser.\nSecond line.');
    await page.click('#btn-preview');
    // The page previews its start-up text by itself; wait for the preview of what we typed.
    await page.waitForFunction(() => /2 line\(s\)/.test(document.querySelector('#preview-info').textContent),
                               null, { timeout: 60000 });
    const paths = await page.locator('#preview svg path').count();
    assert.ok(paths > 10, `the preview draws the text (${paths} strokes)`);
    assert.match(await page.textContent('#preview-info'), /1 page\(s\), 2 line\(s\)/);

    await page.click('#btn-home');
    // Homed as the server says, not as the page last showed it: a status shown before the homing
    // began also reads IDLE, and a Write sent while the machine homes is refused as busy.
    await page.waitForFunction(async () => {
      const s = await (await fetch('/api/status')).json();
      return s.homed && !s.busy;
    }, null, { timeout: 60000, polling: 250 });
    await page.click('#btn-write');
    await page.waitForFunction(() => document.querySelector('#progress').value >= 100, null, { timeout: 180000 })
      .catch(async (e) => {
        console.log('WRITE', await page.textContent('#progress-text'), '|', await page.textContent('#write-msg'),
                    '|', await page.textContent('#conn'));
        throw e;
      });
    // 100 % comes with the last move's DONE; the job is 'done' once the worker has finished.
    await page.waitForFunction(() => /done/.test(document.querySelector('#progress-text').textContent),
                               null, { timeout: 30000 });
    assert.match(await page.textContent('#progress-text'), /done — 100 %/);
    assert.equal(await page.locator('#pen').count(), 1, 'the pen is drawn over the preview');
    const shot = path.join(dir, 'web-ui.png');
    await page.screenshot({ path: shot });
    if (process.env.UPDATE_SCREENSHOT && repo) copyFileSync(shot, path.join(repo, 'docs/images/web-ui.png'));
    assert.deepEqual(errors, [], 'no script errors on the page');
  } finally {
    await browser.close();
    child.kill('SIGTERM');
  }
});

// A preview asked for while a long one is still sampled supersedes it: the server answers the long
// one 409 (docs/web.md, Security: previews) and the page shows the newer picture, never that 409.
test('a superseded preview is ignored without an error', { timeout: 240000 }, async (t) => {
  if (!canRun(t)) return;
  const { child, startUrl } = await startServer({ prefix: 'penscript-ui-supersede-' });
  const browser = await launchBrowser();
  try {
    const page = await browser.newPage({ viewport: { width: 1280, height: 860 } });
    const errors = [];
    page.on('pageerror', (e) => errors.push(e.message));
    const statuses = [];
    page.on('response', (r) => { if (r.url().endsWith('/api/preview')) statuses.push(r.status()); });
    await page.goto(startUrl);
    await page.waitForFunction(() => /line\(s\)/.test(document.querySelector('#preview-info').textContent),
                               null, { timeout: 120000 });
    // Every message the page shows as an error from here on.
    await page.evaluate(() => {
      window.shownErrors = [];
      const msg = document.querySelector('#write-msg');
      new MutationObserver(() => {
        if (msg.classList.contains('error')) window.shownErrors.push(msg.textContent);
      }).observe(msg, { attributes: true, childList: true, characterData: true, subtree: true });
    });
    const long = Array.from({ length: 30 }, (_, i) => `Line ${i + 1} of a long letter to write.`).join('\n');
    await page.fill('#text', long);
    await page.click('#btn-preview');
    await page.fill('#text', 'Short.');
    await page.click('#btn-preview');
    await page.waitForFunction(() => /, 1 line\(s\)/.test(document.querySelector('#preview-info').textContent),
                               null, { timeout: 120000 });
    // The long preview's answer, whenever it comes, is the 409.
    const deadline = Date.now() + 60000;
    while (!statuses.includes(409) && Date.now() < deadline) await new Promise((r) => setTimeout(r, 200));
    assert.ok(statuses.includes(409), `the long preview was superseded (statuses ${statuses})`);
    assert.deepEqual(await page.evaluate(() => window.shownErrors), [], 'no error shown');
    assert.equal(await page.evaluate(() => document.querySelector('#write-msg').classList.contains('error')), false,
                 'the message is not an error');
    assert.deepEqual(errors, [], 'no script errors on the page');
  } finally {
    await browser.close();
    child.kill('SIGTERM');
  }
});
