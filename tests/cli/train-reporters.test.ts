import { describe, expect, it } from 'vitest';
import { resumedLogText } from '../../src/cli/train-reporters';
import type { GenerationRecord } from '../../src/evolution/evolution-run';

function record(generation: number, best: number): GenerationRecord {
  return {
    generation,
    best,
    mean: best / 2,
    median: 0,
    bestGenomeId: 10 + generation,
    speciesCount: 1,
    compatThreshold: 3,
    species: [[1, 6]],
    episodes: 6,
    failures: [],
    bestSummary: null,
  };
}

const logged = (r: GenerationRecord, evalSeconds: number): string => `${JSON.stringify({ ...r, evalSeconds })}`;

describe('resumedLogText', () => {
  const history = [record(0, 0.5), record(1, 0.75)];

  it('keeps the lines of the same history as logged, extra fields and all', () => {
    const existing = `${logged(history[0]!, 12.5)}\n${logged(history[1]!, 9.25)}\n`;
    expect(resumedLogText(history, existing)).toBe(existing);
  });

  it('drops a generation logged past the checkpoint and rewrites lines of another history', () => {
    const other = record(1, 0.9);
    const existing = `${logged(history[0]!, 12.5)}\n${logged(other, 3)}\n${logged(record(2, 1), 4)}\n`;
    const lines = resumedLogText(history, existing).trim().split('\n');
    expect(lines).toHaveLength(2);
    expect(JSON.parse(lines[0]!).evalSeconds).toBe(12.5);
    expect(JSON.parse(lines[1]!)).toEqual(history[1]);
  });

  it('writes the history alone without a log, or over a broken one', () => {
    const plain = history.map((r) => `${JSON.stringify(r)}\n`).join('');
    expect(resumedLogText(history, null)).toBe(plain);
    expect(resumedLogText(history, '{"generation":0,\nnot json\n')).toBe(plain);
  });
});
