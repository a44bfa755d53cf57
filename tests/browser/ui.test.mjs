// Browser test of the web UI: headless Debian Chromium driven by playwright-core. It starts
// `penscript serve` with the virtual machine, types text, sees the preview, homes, writes, watches
// progress reach 100 %, and saves a screenshot (docs/images/web-ui.png when UPDATE_SCREENSHOT=1).
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { spawn } from 'node:child_process';
import { mkdtempSync, existsSync, copyFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import path from 'node:path';
import { chromium } from 'playwright-core';

const penscript = process.env.PENSCRIPT_BIN;
const repo = process.env.PENSCRIPT_SOURCE_DIR;
const chromiumPath = process.env.CHROMIUM || '/usr/bin/chromium';

function startServer() {
  const dir = mkdtempSync(path.join(tmpdir(), 'penscript-ui-'));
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
      if (m) { clearTimeout(timer); resolve({ child, url: `http://127.0.0.1:${m[1]}/`, dir }); }
    });
    child.on('exit', (code) => reject(new Error(`serve exited ${code}: ${stderr}`)));
  });
}

test('write on the virtual machine from the browser', { timeout: 240000 }, async (t) => {
  if (!penscript || !existsSync(chromiumPath)) {
    t.skip('needs PENSCRIPT_BIN and Debian chromium');
    return;
  }
  const { child, url, dir } = await startServer();
  const browser = await chromium.launch({
    executablePath: chromiumPath,
    args: ['--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run', '--disable-background-networking',
           '--disable-component-update', '--disable-sync'],
  });
  try {
    const page = await browser.newPage({ viewport: { width: 1280, height: 860 } });
    const errors = [];
    page.on('pageerror', (e) => errors.push(e.message));
    await page.goto(url);
    await page.fill('#text', 'Hello, browser.\nSecond line.');
    await page.click('#btn-preview');
    // The page previews its start-up text by itself; wait for the preview of what we typed.
    await page.waitForFunction(() => /2 line\(s\)/.test(document.querySelector('#preview-info').textContent),
                               null, { timeout: 60000 });
    const paths = await page.locator('#preview svg path').count();
    assert.ok(paths > 10, `the preview draws the text (${paths} strokes)`);
    assert.match(await page.textContent('#preview-info'), /1 page\(s\), 2 line\(s\)/);

    await page.click('#btn-home');
    await page.waitForFunction(() => /HOMED|yes/.test(document.querySelector('#machine-info').textContent) ||
                                     /IDLE/.test(document.querySelector('#conn').textContent), null, { timeout: 60000 });
    await page.click('#btn-write');
    await page.waitForFunction(() => document.querySelector('#progress').value >= 100, null, { timeout: 180000 });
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
