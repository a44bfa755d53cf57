// Browser test of drawings on the Write page: headless Debian Chromium (playwright-core) against
// `penscript serve` on the virtual machine. A letter, then a signature uploaded from a file: it is
// placed under the text, shown on the preview with a handle, moved by typing and by dragging, a
// malformed file's error is shown next to the upload, and Write plots text and signature together.
// UPDATE_SCREENSHOT=1 saves docs/images/web-ui-drawing.png.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { copyFileSync } from 'node:fs';
import path from 'node:path';
import { canRun, startServer, launchBrowser } from './harness.mjs';

const repo = process.env.PENSCRIPT_SOURCE_DIR;

// The first handle's box on the page, in page mm (its rect is the drawing's box padded 1.5 mm).
async function handleBox(page) {
  return page.evaluate(() => {
    const r = document.querySelector('.drawing-handle rect');
    return r && { x: parseFloat(r.getAttribute('x')) + 1.5, y: parseFloat(r.getAttribute('y')) + 1.5 };
  });
}

async function waitForHandleAt(page, x, y) {
  await page.waitForFunction(([x, y]) => {
    const r = document.querySelector('.drawing-handle rect');
    return r && Math.abs(parseFloat(r.getAttribute('x')) + 1.5 - x) < 0.11 &&
           Math.abs(parseFloat(r.getAttribute('y')) + 1.5 - y) < 0.11;
  }, [x, y], { timeout: 60000 });
}

test('place a signature under a letter and write both', { timeout: 280000 }, async (t) => {
  if (!canRun(t, ['PENSCRIPT_SOURCE_DIR'])) return;
  const { child, url, startUrl, dir } = await startServer({ prefix: 'penscript-ui-drawing-' });
  const browser = await launchBrowser();
  try {
    const page = await browser.newPage({ viewport: { width: 1280, height: 1000 } });
    const errors = [];
    page.on('pageerror', (e) => errors.push(e.message));
    await page.goto(startUrl);
    await page.fill('#text', 'Thank you,\nAda');
    await page.click('#btn-preview');
    await page.waitForFunction(() => /2 line\(s\)/.test(document.querySelector('#preview-info').textContent),
                               null, { timeout: 60000 });

    // Upload: it is read, listed, placed under the text at the left margin, and previewed.
    await page.setInputFiles('#drawing-file', path.join(repo, 'tests/data/plot/signature.svg'));
    await page.waitForFunction(() => /1 drawing\(s\)/.test(document.querySelector('#preview-info').textContent),
                               null, { timeout: 60000 });
    assert.match(await page.textContent('#drawing-msg'), /signature\.svg: 2 stroke\(s\), 52\.0 × \d+\.\d mm/);
    assert.match(await page.textContent('#placed-drawings'), /Left out: .*fill/);
    assert.equal(await page.locator('#drawing-library option').count(), 1);
    const first = await handleBox(page);
    const x0 = parseFloat(await page.inputValue('#placed-drawings .x input'));
    const y0 = parseFloat(await page.inputValue('#placed-drawings .y input'));
    assert.equal(x0, 12, 'at the left margin');
    // 8 mm under the handwriting's lowest point, as the server reports it for the text alone.
    const textBottom = await page.evaluate(async () => {
      const res = await api('preview', { ...writeRequest(), drawings: [] });
      return res.pages[0].text_box[3];
    });
    assert.ok(Math.abs(y0 - (textBottom + 8)) < 0.11, `under the text (${y0} mm, the text ends at ${textBottom} mm)`);
    assert.ok(Math.abs(first.x - x0) < 0.11 && Math.abs(first.y - y0) < 0.11,
              `the handle is where the drawing is (${JSON.stringify(first)} vs ${x0}, ${y0})`);

    // Typed: the preview follows.
    await page.fill('#placed-drawings .x input', '40');
    await waitForHandleAt(page, 40, y0);

    // Dragged: 100 px right and 40 px down on the screen is that many mm at the preview's scale.
    const rect = page.locator('.drawing-handle rect');
    const box = await rect.boundingBox();
    // The SVG's own scale (it may be letterboxed in its box, so not width over viewBox width).
    const mmPerPx = await page.evaluate(() => 1 / document.querySelector('.page-svg svg').getScreenCTM().a);
    await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
    await page.mouse.down();
    await page.mouse.move(box.x + box.width / 2 + 50, box.y + box.height / 2 + 20, { steps: 5 });
    await page.mouse.move(box.x + box.width / 2 + 100, box.y + box.height / 2 + 40, { steps: 5 });
    await page.mouse.up();
    const x1 = 40 + 100 * mmPerPx, y1 = y0 + 40 * mmPerPx;
    await page.waitForFunction(([x, y]) => {
      const xs = parseFloat(document.querySelector('#placed-drawings .x input').value);
      const ys = parseFloat(document.querySelector('#placed-drawings .y input').value);
      return Math.abs(xs - x) < 0.6 && Math.abs(ys - y) < 0.6;
    }, [x1, y1], { timeout: 10000 });
    const typedX = parseFloat(await page.inputValue('#placed-drawings .x input'));
    const typedY = parseFloat(await page.inputValue('#placed-drawings .y input'));
    await waitForHandleAt(page, typedX, typedY);

    // A malformed file: the reader's message with its line, next to the upload; nothing added.
    await page.setInputFiles('#drawing-file', {
      name: 'broken.svg', mimeType: 'image/svg+xml',
      buffer: Buffer.from('<svg xmlns="http://www.w3.org/2000/svg">\n<g>\n</svg>\n'),
    });
    await page.waitForFunction(() => document.querySelector('#drawing-msg').classList.contains('error'),
                               null, { timeout: 30000 });
    assert.match(await page.textContent('#drawing-msg'), /broken\.svg: .*line 3/);
    assert.equal(await page.locator('#placed-drawings li').count(), 1);
    assert.equal(await page.locator('#drawing-library option').count(), 1);

    // Write (it homes first): the letter and the signature in one job, to 100 %.
    await page.click('#btn-write');
    await page.waitForFunction(() => /done|failed/.test(document.querySelector('#progress-text').textContent) ||
                                     document.querySelector('#write-msg').classList.contains('error'),
                               null, { timeout: 60000 }).catch(async (e) => {
      console.log('WRITE', await page.textContent('#progress-text'), '|', await page.textContent('#write-msg'), '|',
                  await page.textContent('#conn'), '|', JSON.stringify(errors), await page.evaluate(() => document.activeElement.outerHTML.slice(0, 200)));
      throw e;
    });
    // Counted, not read: reading waits (30 s) for an error message that should never come.
    assert.equal(await page.locator('#write-msg.error').count(), 0,
                 `Write was accepted: ${await page.textContent('#write-msg')}`);
    assert.match(await page.textContent('#progress-text'), /done — 100 %/);
    assert.equal(await page.locator('#pen').count(), 1, 'the pen is drawn over the preview');
    const shot = path.join(dir, 'web-ui-drawing.png');
    await page.screenshot({ path: shot });
    if (process.env.UPDATE_SCREENSHOT && repo) copyFileSync(shot, path.join(repo, 'docs/images/web-ui-drawing.png'));

    // Removing it takes it off the page (it stays stored, to place again).
    await page.click('#placed-drawings .remove');
    await page.waitForFunction(() => !/drawing\(s\)/.test(document.querySelector('#preview-info').textContent),
                               null, { timeout: 60000 });
    assert.equal(await page.locator('.drawing-handle').count(), 0);
    assert.deepEqual(errors, [], 'no script errors on the page');
  } finally {
    await browser.close();
    child.kill('SIGTERM');
  }
});
