/**
 * The champions the app ships (public/genomes/*.json) are what the training runs in
 * training/runs/ produced, byte for byte, and stand or walk as below when replayed alone for 60 s
 * (the same figures `cli replay FILE --seconds 60 --json` prints). The walker's 60-s replay is the
 * walk bar's own check (checkWalkerBar: the same replay, which only stops early on a failure), so
 * that one replay serves both these figures and the bar's verdict with cli replay's recorded ones.
 */
import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { parseGenomeFile, type GenomeFile } from '../../src/core/genome-io/genome-file';
import { replayGenome } from '../../src/evolution/replay';
import { checkWalkerBar } from '../../src/evolution/walker-bar';
import type { EpisodeSummary } from '../../src/sim/episode/summary';

const ROOT = new URL('../../', import.meta.url);
const read = (path: string): string => readFileSync(new URL(path, ROOT), 'utf8');

function replay60(file: GenomeFile): EpisodeSummary {
  const r = replayGenome(
    {
      genome: file.genome,
      substrate: file.substrate,
      controller: file.controller,
      sensors: file.sensors,
      task: file.task as Record<string, unknown>,
      seed: file.seed,
    },
    60,
  );
  expect(r.end).toBe('completed');
  return r.summary;
}

describe('bundled champions', () => {
  it('stand.json is the stand-r1 run champion and stands 60 s: no vital contact, sternum within 0.5 of its start', () => {
    const text = read('public/genomes/stand.json');
    expect(text).toBe(read('training/runs/stand-r1.json'));
    const s = replay60(parseGenomeFile(text, 'stand.json'));
    expect(s.vital_contact_s).toBe(0);
    expect(s.fell).toBe(false);
    expect(s.drift).toBeLessThanOrEqual(0.5);
  });

  it('walk.json is the walk-r9 run champion and walks: ≥ 7 units in 15 s, ≥ 3× that at 60 s, no vital contact, sideways ≤ a fifth', () => {
    const text = read('public/genomes/walk.json');
    expect(text).toBe(read('training/runs/walk-r9.json'));
    const r = checkWalkerBar(parseGenomeFile(text, 'walk.json'));
    expect(r.replayed_s).toBeCloseTo(60, 9); // not stopped early: the whole 60 s, as replay60 runs it
    expect(r.distance_15s).toBeGreaterThanOrEqual(7);
    expect(r.distance_60s).toBeGreaterThanOrEqual(3 * r.distance_15s!);
    expect(r.vital_contact_s).toBe(0);
    expect(r.sideways).toBeLessThanOrEqual(r.distance_60s! / 5);
    // the walk bar passes it, with the figures `cli replay --seconds 60` recorded
    const recorded = JSON.parse(read('training/runs/walk-r9.replay60.json'));
    expect(r.failures).toEqual([]);
    expect(r.passed).toBe(true);
    expect(r.distance_15s).toBe(recorded.distance_z_at_15s);
    expect(r.distance_60s).toBe(recorded.distance_z);
    expect(r.sideways).toBe(recorded.max_abs_x);
  });
});
