import { describe, expect, it } from 'vitest';
import { Rng } from '../../../src/core/rng/rng';
import { VibrationMeter } from '../../../src/sim/tasks/vibration';

/** The thesis program's Vibrating finalizer on a recorded direction table (slow reference). */
function referenceFactor(dirs: number[][], duration: number, thresholdHz: number): number {
  const numJoints = dirs.length;
  let current = 0;
  for (let i = 0; i < numJoints; i++) {
    let dir = 0;
    let freq = 0;
    for (const d of dirs[i]!) {
      if (d !== dir) freq += 1;
      dir = d;
    }
    if (freq / duration > thresholdHz) current -= 1 / numJoints;
  }
  return 1 + current;
}

describe('vibration penalty', () => {
  const dt = 1 / 60;
  const angles = new Float64Array(40);

  it('counts a first upward step as a flip and a held direction as none', () => {
    const m = new VibrationMeter(5);
    const targets = new Float64Array(40);
    targets[0] = 1; // joint 0 upwards
    targets[1] = -1; // joint 1 downwards: direction 0, the initial value
    for (let k = 0; k < 60; k++) m.record(targets, angles);
    expect(m.flipCount(0)).toBe(1);
    expect(m.flipCount(1)).toBe(0);
    expect(m.factor(1)).toBe(1);
  });

  it('penalises 1/40 for each joint flipping more than the threshold per second', () => {
    const m = new VibrationMeter(5);
    const targets = new Float64Array(40);
    for (let k = 0; k < 60; k++) {
      targets[0] = k % 2 === 0 ? 1 : -1; // 60 flips in 1 s
      targets[1] = k % 12 < 6 ? 1 : -1; // 10 flips in 1 s
      targets[2] = k % 24 < 12 ? 1 : -1; // 5 flips in 1 s: not more than 5
      m.record(targets, angles);
    }
    expect([m.flipCount(0), m.flipCount(1), m.flipCount(2)]).toEqual([60, 10, 5]);
    expect(m.vibratingJoints(60 * dt)).toBe(2);
    expect(m.factor(60 * dt)).toBeCloseTo(1 - 2 / 40, 15);
    expect(new VibrationMeter(10).factor(1)).toBe(1);
  });

  it('compares targets with the angles they were set against, not with the last target', () => {
    const m = new VibrationMeter(5);
    const targets = new Float64Array(40).fill(0.5);
    const a = new Float64Array(40);
    for (let k = 0; k < 60; k++) {
      a.fill(k % 2 === 0 ? 0 : 1); // the joint overshoots back and forth around a fixed target
      m.record(targets, a);
    }
    expect(m.flipCount(5)).toBe(60);
  });

  it('matches the thesis finalizer on random traces', () => {
    const rng = new Rng(5);
    for (let trial = 0; trial < 20; trial++) {
      const steps = 30 + rng.int(300);
      const threshold = rng.pick([5, 10]);
      const m = new VibrationMeter(threshold);
      const dirs: number[][] = Array.from({ length: 40 }, () => []);
      const flipRate = Array.from({ length: 40 }, () => rng.next() * 0.5);
      const targets = new Float64Array(40);
      const cur = new Float64Array(40);
      for (let k = 0; k < steps; k++) {
        for (let j = 0; j < 40; j++) {
          if (rng.chance(flipRate[j]!)) targets[j] = -targets[j]! || 1;
          cur[j] = rng.chance(0.05) ? targets[j]! : 0; // ties count as "not above"
          dirs[j]!.push(targets[j]! > cur[j]! ? 1 : 0);
        }
        m.record(targets, cur);
      }
      expect(m.factor(steps * dt)).toBeCloseTo(referenceFactor(dirs, steps * dt, threshold), 12);
    }
  });
});
