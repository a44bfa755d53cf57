// What every browser test shares: the penscript binary and Chromium they need, `penscript serve`
// started on a free port with its own database, the headless browser, and handwriting drawn on
// the Styles page's canvas with the mouse (pointer events).
import { spawn } from 'node:child_process';
import { mkdtempSync, existsSync } from 'node:fs';
import { tmpdir } from 'node:os';
import path from 'node:path';
import { chromium } from 'playwright-core';

export const penscript = process.env.PENSCRIPT_BIN;
export const chromiumPath = process.env.CHROMIUM || '/usr/bin/chromium';

// Whether the browser test `t` can run here. penscript is built by CTest, which sets PENSCRIPT_BIN:
// without it the test fails. Chromium is a tool from outside the build (scripts/setup.sh installs
// it): without it the test is skipped (CTest reports it as skipped), or fails where every test
// tool is required (PENSCRIPT_REQUIRE_TEST_TOOLS=1: the test command, CI). `also` names other
// environment variables the test needs, set by CTest like PENSCRIPT_BIN.
export function canRun(t, also = []) {
  for (const name of ['PENSCRIPT_BIN', ...also]) {
    if (!process.env[name]) throw new Error(`${name} is not set: run the browser tests through CTest`);
  }
  if (!existsSync(penscript)) throw new Error(`PENSCRIPT_BIN ${penscript} does not exist: build it first`);
  if (existsSync(chromiumPath)) return true;
  const missing = `${chromiumPath} does not exist (Debian's chromium; scripts/setup.sh installs it, CHROMIUM= names another)`;
  if (process.env.PENSCRIPT_REQUIRE_TEST_TOOLS === '1') throw new Error(missing);
  t.skip(missing);
  return false;
}

// Starts `penscript serve` with its database in `dir` (default: a new temporary folder named
// after `prefix`) and `env` added to the environment; resolves { child, url, startUrl, token,
// port, dir }: `startUrl` is the address it printed, with the per-launch secret (?token=), which
// a page must open first; `url` is the plain address it then shows.
// `args` go on the command line after the others; `out` collects what the server prints.
export function startServer({ prefix = 'penscript-ui-', dir, env, args = [] } = {}) {
  const where = dir || mkdtempSync(path.join(tmpdir(), prefix));
  const child = spawn(penscript, ['serve', '--http-port', '0', '--vm-speed', '400', '--db', path.join(where, 'ui.db'), ...args],
                      { stdio: ['ignore', 'pipe', 'pipe'], env: env ? { ...process.env, ...env } : process.env });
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
      const m = out.match(/http:\/\/[^\s]+:(\d+)\/\?token=([0-9a-f]+)/);
      if (m) {
        clearTimeout(timer);
        const url = `http://127.0.0.1:${m[1]}/`;
        resolve({ child, url, startUrl: `${url}?token=${m[2]}`, token: m[2], port: Number(m[1]), dir: where, out: () => out });
      }
    });
    child.on('exit', (code) => reject(new Error(`serve exited ${code}: ${stderr}`)));
  });
}

export function launchBrowser() {
  return chromium.launch({
    executablePath: chromiumPath,
    args: ['--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run', '--disable-background-networking',
           '--disable-component-update', '--disable-sync'],
  });
}

// Writes `words` wavy strokes across the Styles page's canvas with the mouse, a pen lift between
// words; each stroke is 60 pointer moves.
export async function writeOnCanvas(page, words) {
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
