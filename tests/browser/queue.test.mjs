// Browser test of the Queue page (issue #24): `penscript serve --queue sqlite:PATH` and headless
// Chromium. A merge with a bad row is refused next to the form with nothing added; a merge of 3
// rows adds 3 waiting jobs; `penscript worker --vm` on the same queue writes them, and the page
// shows them done and the machine; pausing it from the page shows in `penscript queue list
// --json`. Saves a screenshot (docs/images/web-queue.png when UPDATE_SCREENSHOT=1).
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { spawn, execFileSync } from 'node:child_process';
import { copyFileSync, mkdtempSync } from 'node:fs';
import { tmpdir } from 'node:os';
import path from 'node:path';
import { canRun, startServer, launchBrowser, penscript } from './harness.mjs';

const repo = process.env.PENSCRIPT_SOURCE_DIR;

const rowsIn = (page, state) => page.locator(`#queue-jobs tbody tr[data-state="${state}"]`).count();

test('add a merge, watch a worker write it, pause its machine', { timeout: 420000 }, async (t) => {
  if (!canRun(t)) return;
  const dir = mkdtempSync(path.join(tmpdir(), 'penscript-queue-ui-'));
  const queue = 'sqlite:' + path.join(dir, 'queue.db');
  // The worker's journal and anything else of the user's data folder stay in the test's folder.
  const env = { ...process.env, XDG_DATA_HOME: path.join(dir, 'xdg') };
  const { child, startUrl } = await startServer({ dir, env, args: ['--queue', queue] });
  const browser = await launchBrowser();
  let worker = null;
  try {
    const page = await browser.newPage({ viewport: { width: 1360, height: 900 } });
    const errors = [];
    page.on('pageerror', (e) => errors.push(e.message));
    await page.goto(startUrl);
    await page.click('.tab[data-page="queue"]');
    await page.waitForFunction(() => document.querySelectorAll('#merge-format option').length > 5 &&
                                      document.querySelectorAll('#merge-engine option').length > 0);
    await page.fill('#merge-template', 'Dear {{first}},\nthank you.');
    await page.selectOption('#merge-format', 'card-a6');
    await page.selectOption('#merge-engine', 'font');

    // One bad row (line 3: an empty required field): the whole merge is refused, named.
    await page.fill('#merge-csv', 'first\nAda\n""\nGrace\n');
    await page.click('#btn-merge');
    await page.waitForFunction(() => document.querySelector('#merge-msg').classList.contains('error'));
    assert.match(await page.textContent('#merge-msg'), /1 problem; nothing was added/);
    assert.match(await page.textContent('#merge-problems'), /line 3, column 'first'/);
    await page.waitForTimeout(500);
    assert.equal(await page.locator('#queue-jobs tbody tr').count(), 0, 'nothing was added');

    await page.fill('#merge-csv', 'first\nAda\nAlan\nGrace\n');
    await page.click('#btn-merge');
    await page.waitForFunction(() => /Added 3 job/.test(document.querySelector('#merge-msg').textContent),
                               null, { timeout: 60000 });
    await page.waitForFunction(() => document.querySelectorAll('#queue-jobs tbody tr[data-state="waiting"]').length === 3);
    assert.equal(await rowsIn(page, 'waiting'), 3);
    assert.match(await page.textContent('#queue-jobs tbody'), /Dear Alan/);

    worker = spawn(penscript, ['worker', '--vm', '--vm-speed', '200', '--until-empty', '--poll', '0.5',
                               '--queue', queue, '--name', 'vm-a'], { stdio: ['ignore', 'ignore', 'pipe'], env });
    let workerLog = '';
    worker.stderr.on('data', (d) => { workerLog += d; });
    const workerExit = new Promise((resolve) => worker.on('exit', (code) => resolve(code)));
    // The page refreshes itself every 2 s: the jobs become done and the machine appears.
    await page.waitForFunction(() => document.querySelectorAll('#queue-jobs tbody tr[data-state="done"]').length === 3,
                               null, { timeout: 300000, polling: 500 })
      .catch((e) => { console.log('WORKER', workerLog); throw e; });
    await page.waitForSelector('#queue-machines tbody tr[data-name="vm-a"]');
    assert.match(await page.textContent('#queue-machines tbody tr[data-name="vm-a"]'), /s ago/);
    assert.equal(await workerExit, 0, 'the worker wrote every job: ' + workerLog);
    worker = null;

    await page.click('#queue-machines tbody tr[data-name="vm-a"] button[data-action="pause"]');
    await page.waitForSelector('#queue-machines tbody tr[data-name="vm-a"][data-state="paused"]');
    const listed = JSON.parse(execFileSync(penscript, ['queue', 'list', '--json', '--queue', queue], { env }));
    const vmA = listed.machines.find((m) => m.name === 'vm-a');
    assert.equal(vmA.state, 'paused');
    assert.equal(listed.jobs.filter((j) => j.state === 'done').length, 3);

    const shot = path.join(dir, 'web-queue.png');
    await page.screenshot({ path: shot });
    if (process.env.UPDATE_SCREENSHOT && repo) copyFileSync(shot, path.join(repo, 'docs/images/web-queue.png'));
    assert.deepEqual(errors, [], 'no script errors on the page');
  } finally {
    if (worker) worker.kill('SIGTERM');
    await browser.close();
    child.kill('SIGTERM');
  }
});
