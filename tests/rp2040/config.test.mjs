// CONFIG on the Pico image in the emulator: settings a host pushes change what the coil pins do
// (the step timing of a new max_rate, the extra steps of backlash take-up on a reversal), and the
// shipped image's built-in settings are profiles/default.json's.
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { describe, test } from 'node:test';
import { bootWithUsbCdc, imagePath } from './emulator.mjs';
import { Machine } from './machine.mjs';

const MS = 1e6;

function boot(image = 'PENSCRIPT_UF2_TEST') {
  let machine;
  const { pico, serial } = bootWithUsbCdc(imagePath(image), {
    beforeBoot: (p) => (machine = new Machine(p, [80, 60, 40])),
  });
  serial.expect(/^READY /);
  return { pico, serial, machine };
}

function settings(serial) {
  const { reply, lines } = serial.command('CONFIG');
  assert.match(reply, /^OK FREE:\d+$/);
  return Object.fromEntries(lines.filter((l) => l.includes('=')).map((l) => l.split('=')));
}

// Runs a queued command to its DONE; returns each axis's coil steps it made.
function run(ctx, line) {
  const before = ctx.machine.stepCount();
  const { reply } = ctx.serial.command(line);
  assert.match(reply, /^OK ID:\d+/, line);
  const id = reply.match(/^OK ID:(\d+)/)[1];
  ctx.serial.expect(new RegExp(`^DONE ID:${id}\\b`), 5000 * MS);
  return ctx.machine.axes.map((axis, a) => axis.steps.slice(before[a]));
}

const intervalsUs = (steps) => steps.slice(1).map((s, i) => (s.t - steps[i].t) / 1e3);
const median = (xs) => [...xs].sort((a, b) => a - b)[Math.floor(xs.length / 2)];

describe('CONFIG', () => {
  test('a pushed max_rate sets the step interval on the coil pins', () => {
    const ctx = boot();
    run(ctx, 'HOME');
    const fast = intervalsUs(run(ctx, 'MOVE X:300')[0]);
    assert.match(ctx.serial.command('CONFIG X.MAX_RATE=250').reply, /^OK FREE:32$/);
    const slow = intervalsUs(run(ctx, 'MOVE X:100')[0]);
    // 1000 steps/s (protocol_test_config) cruises at 1 ms a step (after a ramp of 125 steps at
    // 4000 steps/s^2), 250 steps/s at 4 ms (most of the move); never faster than the rate
    // (rp2040js may fire an alarm a microsecond early).
    assert.ok(Math.abs(Math.min(...fast) - 1000) < 10, `cruise at 1000 steps/s: ${Math.min(...fast)} us`);
    assert.ok(Math.abs(median(slow) - 4000) < 10, `cruise at 250 steps/s: ${median(slow)} us`);
    assert.ok(Math.min(...slow) >= 4000 - 3, `no step faster than 250 steps/s: ${Math.min(...slow)} us`);
    assert.equal(settings(ctx.serial)['X.MAX_RATE'], '250');
    assert.match(ctx.serial.command('LIMITS').reply, /^OK/);
    assert.deepEqual(ctx.machine.illegal, []);
  });

  test('pushed backlash adds take-up steps on a reversal only, at home_rate, not counted', () => {
    const ctx = boot();
    run(ctx, 'HOME');
    assert.match(ctx.serial.command('CONFIG X.BACKLASH=12').reply, /^OK FREE:32$/);
    const away = run(ctx, 'MOVE X:100 Y:50');
    assert.equal(away[0].length, 100, 'homing ended moving away: no reversal, no take-up');
    const back = run(ctx, 'MOVE X:40 Y:80');
    assert.equal(back[0].length, 12 + 60, 'X reverses: 12 take-up steps, then the 60 of the move');
    assert.ok(back[0].every((s) => s.dir === -1));
    assert.equal(back[1].length, 30, 'Y keeps its direction and has no backlash set');
    // The take-up comes first, at home_rate (500 steps/s: 2 ms a step), before Y moves at all.
    const takeup = intervalsUs(back[0].slice(0, 12));
    assert.ok(takeup.every((dt) => dt >= 2000 - 3), `take-up at home_rate: ${takeup}`);
    assert.ok(back[1][0].t > back[0][11].t, 'the move starts once the play is taken up');
    const { lines } = ctx.serial.command('STATUS');
    assert.match(lines.find((l) => l.startsWith('STATUS')), /^STATUS IDLE X:40 Y:80 /);
    // The motor: the back-off, out 100, back 12 + 60; the firmware counts only the travel.
    assert.equal(ctx.machine.axes[0].position, 20 + 100 - 12 - 60);
    assert.deepEqual(ctx.machine.illegal, []);
  });

  test("the shipped image's built-in settings are profiles/default.json", () => {
    const profile = JSON.parse(readFileSync(new URL('../../profiles/default.json', import.meta.url)));
    const want = {};
    for (const a of ['x', 'y', 'z']) {
      const p = profile.axes[a];
      const A = a.toUpperCase();
      const perMm = p.steps_per_rev / p.lead_mm;
      want[`${A}.MAX_POSITION`] = String(Math.floor(p.travel_mm * perMm));
      want[`${A}.MAX_RATE`] = String(Math.round(p.max_rate));
      want[`${A}.ACCEL`] = String(Math.round(p.accel));
      want[`${A}.HOME_RATE`] = String(Math.round(p.home_rate));
      want[`${A}.HOME_BACKOFF`] = String(p.home_backoff_steps);
      want[`${A}.BACKLASH`] = String(profile.firmware.compensate_backlash ? Math.round(p.backlash_mm * perMm) : 0);
      want[`${A}.JERK`] = String(Math.round(p.jerk));
    }
    const fw = profile.firmware;
    const xPerMm = profile.axes.x.steps_per_rev / profile.axes.x.lead_mm;
    want.PLANNER = fw.planner.toUpperCase();
    want.JUNCTION = fw.junction.toUpperCase();
    want.JUNCTION_DEVIATION = (Math.round(fw.junction_deviation_mm * xPerMm * 1000) / 1000).toFixed(3);
    want.REST_AT_PAPER = fw.rest_at_paper ? '1' : '0';
    want.COIL_IDLE_OFF_MS = String(fw.coil_idle_off_ms);
    assert.deepEqual(settings(boot('PENSCRIPT_UF2').serial), want);
  });
});
