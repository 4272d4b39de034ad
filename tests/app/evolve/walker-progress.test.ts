// The evolve view's walk-bar read-out (src/app/evolve/walker-progress.ts) on constructed checks.
import { describe, expect, it } from 'vitest';
import {
  REFERENCE_GENERATIONS,
  formatMinutes,
  stageLabel,
  walkerProgress,
} from '../../../src/app/evolve/walker-progress';
import { judgeWalker } from '../../../src/evolution/walker-bar';
import type { GenerationRecord } from '../../../src/evolution/evolution-run';
import { parseStagePlan } from '../../../src/evolution/stages';
import type { WalkerCheck } from '../../../src/evolution/walker-goal';

const checkOf = (generation: number, d15: number | null, d60: number, sideways: number, seconds = 60): WalkerCheck => ({
  generation,
  fitness: 1,
  fileText: '{}',
  seconds: 1,
  result: judgeWalker({
    seconds,
    distance_z: d60,
    distance_z_at_15s: d15,
    max_abs_x: sideways,
    vital_contact_s: 0,
  }),
});
const base = {
  generations: 10,
  cap: 300,
  elapsedSeconds: 600,
  recentGenerationSeconds: [50, 70],
  stage: 'stage 1/3 walk-30',
};

describe('walkerProgress', () => {
  it('before the first check: the bar and no champion yet, no estimate', () => {
    const p = walkerProgress({
      ...base,
      check: null,
      walker: null,
      generations: 0,
      elapsedSeconds: 3,
      recentGenerationSeconds: [],
    });
    expect(p.passed).toBe(false);
    expect(p.lines[0]).toMatch(/≥ 7 units by 15 s, ≥ 3× that at 60 s, no vital contact, sideways ≤ ⅕/);
    expect(p.lines[1]).toMatch(/none judged yet/);
    expect(p.lines[2]).toMatch(/generation 0 of at most 300 · 3 s so far · estimate after the first generation/);
  });

  it("a champion short at 15 s: its distance beside the bar, the 60 s not replayed, a rough estimate by the bundled walker's generations", () => {
    const p = walkerProgress({ ...base, check: checkOf(9, 3.2, 3.2, 0.4, 15), walker: null });
    expect(p.lines[1]).toBe(
      'Champion of generation 9: 15 s: 3.20 ✗ · 60 s: not replayed (already short) · sideways 0.40',
    );
    const left = (REFERENCE_GENERATIONS - 10) * 60;
    expect(p.lines[2]).toBe(
      `stage 1/3 walk-30 · generation 10 of at most 300 · 10 min 0 s so far · rough estimate ${formatMinutes(left)} more, if it needs the bundled walker's 65 generations at 60 s each (later stages cost more)`,
    );
  });

  it('past the yardstick, the time to the cap', () => {
    const p = walkerProgress({ ...base, generations: 80, check: checkOf(79, 8, 20, 1), walker: null });
    expect(p.lines[1]).toBe('Champion of generation 79: 15 s: 8.00 ✓ · 60 s: 20.00 ✗ · sideways 1.00');
    expect(p.lines[2]).toMatch(/the cap of 300 generations is about 3 h 40 min away$/);
  });

  it('a walker: says so', () => {
    const w = checkOf(40, 9, 40, 2);
    const p = walkerProgress({ ...base, generations: 41, check: w, walker: w, elapsedSeconds: 1800 });
    expect(p.passed).toBe(true);
    expect(p.lines[1]).toBe('Champion of generation 40: 15 s: 9.00 ✓ · 60 s: 40.00 ✓ · sideways 2.00');
    expect(p.lines[2]).toBe("A walker! Generation 40's champion passes the bar, after 41 generations and 30 min 0 s.");
  });
});

describe('stageLabel', () => {
  const plan = parseStagePlan([
    { name: 'walk-30', until: { championDistance: 20 }, restart: { afterGenerations: 2, unlessChampionDistance: 10 } },
    { name: 'robust-30' },
  ]);
  const record = (generation: number, restarted?: string) =>
    ({ generation, stage: { index: 0, name: 'walk-30', ...(restarted ? { restarted } : {}) } }) as GenerationRecord;

  it('names the stage of a staged run, and nothing for an unstaged one', () => {
    expect(stageLabel(undefined, [record(0)])).toBeNull();
    expect(stageLabel({ plan, index: 1, enteredAt: 4 }, [record(0), record(1)])).toBe('stage 2/2 robust-30');
  });

  it('says how often the search started over, and why the last time', () => {
    const why = 'no champion went 10 in 2 generations';
    const once = stageLabel({ plan, index: 0, enteredAt: 2 }, [record(0), record(1, why), record(2)]);
    expect(once).toBe(`stage 1/2 walk-30 (search started over once, last after generation 1: ${why})`);
    const twice = stageLabel({ plan, index: 0, enteredAt: 4 }, [record(0), record(1, why), record(2), record(3, why)]);
    expect(twice).toContain('started over 2 times, last after generation 3');
  });
});
