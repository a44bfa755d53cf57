// The shared protocol cases (tests/protocol/cases.json; format in tests/protocol/README.md, the
// reference runner is firmware/core/tests/protocol_cases_test.cpp) against the test image in the
// emulator, with the same simulated mechanism: a switch closes while its axis is at or behind 0.
import assert from 'node:assert/strict';
import { existsSync, readFileSync } from 'node:fs';
import { describe, test } from 'node:test';
import { bootWithUsbCdc, imagePath } from './emulator.mjs';
import { Machine } from './machine.mjs';

const MS = 1e6;
const AXIS = { x: 0, y: 1, z: 2 };
const casesFile = process.env.PENSCRIPT_PROTOCOL_CASES;

function axisIndex(name) {
  if (!(name in AXIS)) throw new Error(`unknown axis ${name}`);
  return AXIS[name];
}

// Runs one case; returns '' on success or what went wrong (so the runner itself can be tested).
export function runCase(c, defaults, uf2 = imagePath('PENSCRIPT_UF2_TEST')) {
  const start = { x: 30, y: 30, z: 30, ...(defaults.start ?? {}), ...(c.start ?? {}) };
  let machine;
  const { pico, serial } = bootWithUsbCdc(uf2, {
    beforeBoot: (p) => (machine = new Machine(p, [start.x, start.y, start.z])),
  });
  // Next line within `timeoutNs`, or null.
  const nextLine = (timeoutNs) => {
    try {
      pico.runUntil(() => serial.lines.length > 0, timeoutNs, 'a line', 50_000);
    } catch {
      return null;
    }
    return serial.lines.shift();
  };
  let donesPending = 0;
  for (const [i, step] of c.steps.entries()) {
    const where = `step ${i} ${JSON.stringify(step)}: `;
    const timeout = (step.timeout_ms ?? 2000) * MS;
    if ('send' in step) {
      serial.send(step.send);
    } else if ('send_raw' in step) {
      const bytes = [...step.send_raw].map((ch) => ch.codePointAt(0));
      if (bytes.some((b) => b > 0xff)) throw new Error('send_raw holds a character above U+00FF');
      bytes.forEach((b) => serial.sendByte(b));
    } else if ('expect' in step) {
      const re = new RegExp(step.expect);
      for (;;) {
        const line = nextLine(timeout);
        if (line === null) return `${where}no line came`;
        if (re.test(line)) break;
        if (line.startsWith('DONE ')) {
          donesPending++;
          continue;
        }
        return `${where}got "${line}"`;
      }
    } else if ('wait_done' in step) {
      while (donesPending < step.wait_done) {
        const line = nextLine((step.timeout_ms ?? 10000) * MS);
        if (line === null) return `${where}only ${donesPending} DONE lines`;
        if (!line.startsWith('DONE ')) return `${where}got "${line}" before the DONEs`;
        donesPending++;
      }
      donesPending -= step.wait_done;
    } else if ('wait_ms' in step) {
      pico.run(step.wait_ms * MS);
    } else if ('quiet_ms' in step) {
      pico.run(step.quiet_ms * MS);
      if (serial.lines.length > 0) return `${where}got "${serial.lines[0]}"`;
    } else if ('switch' in step) {
      machine.force(axisIndex(step.switch.axis), step.switch.closed);
    } else if ('coils' in step) {
      const on = machine.axes[axisIndex(step.coils.axis)].bits !== 0;
      if (on !== step.coils.on) return `${where}coils are ${on ? 'on' : 'off'}`;
    } else if ('place' in step) {
      for (const [name, p] of Object.entries(step.place)) machine.axes[axisIndex(name)].position = p;
      machine.updateSwitches();
    } else if ('physical' in step) {
      for (const [name, p] of Object.entries(step.physical)) {
        const at = machine.axes[axisIndex(name)].position;
        if (at !== p) return `${where}${name} is at ${at}`;
      }
    } else {
      return `${where}unknown step`;
    }
  }
  if (machine.illegal.length) return `coil fault: ${JSON.stringify(machine.illegal[0])}`;
  return '';
}

// The cases are in the repository and CTest names them: without them this is a failed test (one
// the runner counts, unlike an error in a describe), not a skip.
const missingCases = !casesFile ? 'PENSCRIPT_PROTOCOL_CASES is not set: run the emulator tests through CTest'
  : !existsSync(casesFile) ? `${casesFile} does not exist` : '';
test('the shared protocol cases are there', () => assert.equal(missingCases, ''));

describe('shared protocol cases', () => {
  if (missingCases) return;
  const doc = JSON.parse(readFileSync(casesFile, 'utf8'));

  test('the runner catches a wrong expectation', () => {
    const wrong = { name: 'wrong', steps: [{ expect: '^READY ' }, { send: 'STATUS' }, { expect: '^STATUS MOVING' }] };
    assert.notEqual(runCase(wrong, {}), '');
  });

  for (const c of doc.cases) {
    test(c.name, () => assert.equal(runCase(c, doc.defaults ?? {}), ''));
  }
});
