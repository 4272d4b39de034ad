// The walk bar (src/evolution/walker-bar.ts): the verdict on constructed replay summaries, and the
// check itself on the bundled genomes (its figures are those `cli replay --seconds 60` printed).
import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { parseGenomeFile } from '../../src/evolution/genome-files';
import { WALKER_BAR, checkWalkerBar, judgeWalker, type BarSummary } from '../../src/evolution/walker-bar';

const read = (path: string): string => readFileSync(new URL(`../../${path}`, import.meta.url), 'utf8');
const summary = (d15: number | null, d60: number, sideways: number, vital = 0, seconds = 60): BarSummary => ({
  seconds,
  distance_z: d60,
  distance_z_at_15s: d15,
  max_abs_x: sideways,
  vital_contact_s: vital,
});

describe('judgeWalker', () => {
  it('passes the bundled walkers (their recorded 60-s replays)', () => {
    for (const run of ['walk-r9', 'walk-r8']) {
      const s = JSON.parse(read(`training/runs/${run}.replay60.json`)) as BarSummary;
      const r = judgeWalker(s);
      expect(r.failures).toEqual([]);
      expect(r.passed).toBe(true);
      expect(r.distance_15s).toBe(s.distance_z_at_15s);
      expect(r.distance_60s).toBe(s.distance_z);
    }
  });

  it('at the edges: 7 at 15 s, exactly 3×, sideways exactly a fifth pass; a hair less fails', () => {
    expect(judgeWalker(summary(7, 21, 4.2)).passed).toBe(true);
    expect(judgeWalker(summary(6.999, 21, 1)).failures).toEqual(['7.00 units at 15 s (bar 7)']);
    expect(judgeWalker(summary(7, 20.99, 1)).failures).toEqual(['20.99 units at 60 s, under 3× the 15-s 7.00']);
    expect(judgeWalker(summary(7, 21, 4.21)).failures).toEqual(['4.21 sideways, over 0.20× the 21.00 forward']);
    expect(judgeWalker(summary(7, 21, 1, 0.0167)).failures).toEqual(['vital contact for 0.02 s']);
  });

  it("names every failure of the issue's shuffler (2.7 in 15 s, 4.7 in 60 s, 2.9 sideways)", () => {
    const r = judgeWalker(summary(2.7, 4.7, 2.9));
    expect(r.passed).toBe(false);
    expect(r.failures).toEqual([
      '2.70 units at 15 s (bar 7)',
      '4.70 units at 60 s, under 3× the 15-s 2.70',
      '2.90 sideways, over 0.20× the 4.70 forward',
    ]);
  });

  it('a replay that stopped early has no 60-s distance and fails; one that ended before 15 s has neither', () => {
    const stopped = judgeWalker(summary(3, 3, 0, 0, 15));
    expect(stopped).toMatchObject({ passed: false, distance_15s: 3, distance_60s: null, replayed_s: 15 });
    expect(judgeWalker(summary(8, 8, 0, 0, 15)).failures).toEqual(['replayed 15.00 s of 60']);
    expect(judgeWalker(summary(null, 1, 0, 0, 4.5)).failures).toEqual(['the replay ended at 4.50 s, before 15 s']);
    // Stopped at a vital contact: that is the failure.
    expect(judgeWalker(summary(null, 1, 0, 0.5, 2)).failures).toEqual(['vital contact for 0.50 s']);
  });

  it('takes other numbers (what --test-only-walker-bar passes)', () => {
    const low = { ...WALKER_BAR, distance15: -1000, ratio: -1000, sidewaysFraction: 1000 };
    expect(judgeWalker(summary(0.1, 0.1, 0.5), low).passed).toBe(true);
  });
});

describe('checkWalkerBar', () => {
  // The bundled walker, replayed 60 s, passes with cli replay's figures: that replay is
  // tests/evolution/bundled-champions.test.ts's (the walk figures and this verdict from one replay).
  it('the bundled stander stops at 15 s, short of the bar, with the figures of a full replay so far', () => {
    const r = checkWalkerBar(parseGenomeFile(read('public/genomes/stand.json')));
    const recorded = JSON.parse(read('training/runs/stand-r1.replay60.json'));
    expect(r.passed).toBe(false);
    expect(r.replayed_s).toBeCloseTo(15, 9);
    expect(r.distance_15s).toBe(recorded.distance_z_at_15s);
    expect(r.distance_60s).toBeNull();
  }, 300_000);
});
