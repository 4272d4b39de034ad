// A run is a pure function of its settings: the same champion file, byte for byte, serially,
// over 1, 2 or 3 worker threads, and when resumed from a checkpoint.
import { afterAll, describe, expect, it } from 'vitest';
import { championFileText } from '../../src/evolution/champion-file';
import { makeCheckpoint, restoreCheckpoint } from '../../src/evolution/checkpoint';
import * as genomeHandler from '../../src/evolution/evaluate-genome';
import type { GenomeEvaluation, GenomeJob } from '../../src/evolution/evaluate-genome';
import { EvolutionRun, evolve, type GenomeEvaluator } from '../../src/evolution/evolution-run';
import { createNodeWorkerPool } from '../../src/evolution/node-worker-endpoint';
import { defaultRunSettings, type RunSettings } from '../../src/evolution/run-settings';
import { SerialEvaluator } from '../../src/evolution/serial-evaluator';

// Population 24, 3 generations; very short episodes keep it a test, not a training run.
const SETTINGS = defaultRunSettings('walk', {
  seed: 20261213,
  populationSize: 24,
  task: { seconds: 0.25, preparationSeconds: 0.25 },
});
const GENERATIONS = 3;
const evaluators: GenomeEvaluator[] = [];

function serial(): GenomeEvaluator {
  return SerialEvaluator.forHandler(genomeHandler, SETTINGS as unknown);
}

function pool(size: number): GenomeEvaluator {
  const p = createNodeWorkerPool<GenomeJob, GenomeEvaluation, RunSettings>({
    handler: 'genome',
    context: SETTINGS,
    size,
  });
  evaluators.push(p);
  return p;
}

function championText(run: EvolutionRun): string {
  const champion = run.champion();
  if (!champion) throw new Error('no champion');
  return championFileText(champion, run.settings, { source: 'test' });
}

async function championAfter(
  run: EvolutionRun,
  evaluator: GenomeEvaluator,
  generations = GENERATIONS,
): Promise<string> {
  await evolve(run, evaluator, { untilGeneration: generations });
  return championText(run);
}

afterAll(async () => {
  await Promise.all(evaluators.map((e) => e.close()));
});

describe('evolution run determinism', () => {
  let reference = '';
  let referenceAt1 = '';
  let checkpointAt2 = '';

  it('serial run: evolves, scores every genome and records each generation', async () => {
    const run = EvolutionRun.create(SETTINGS);
    await evolve(run, serial(), {
      untilGeneration: 2,
      reporters: [
        {
          onGenerationEnd: (record, r) => {
            expect(record.failures).toEqual([]);
            expect(record.episodes).toBe(24);
            expect(record.species.reduce((a, [, n]) => a + n, 0)).toBe(24);
            if (r.generation === 1) referenceAt1 = championText(r);
            if (r.generation === 2) checkpointAt2 = JSON.stringify(makeCheckpoint(r));
          },
        },
      ],
    });
    expect(run.history.map((h) => h.generation)).toEqual([0, 1]);
    reference = await championAfter(run, serial());
    expect(run.history).toHaveLength(GENERATIONS);
    expect(reference).toContain('"format": "spider-evolution/genome"');
  });

  it.each([1, 2, 3])('%i worker thread(s) give the same champion file', async (size) => {
    expect(await championAfter(EvolutionRun.create(SETTINGS), pool(size))).toBe(reference);
  });

  it('resuming from the generation-2 checkpoint gives the same champion file', async () => {
    const resumed = restoreCheckpoint(checkpointAt2);
    expect(resumed.generation).toBe(2);
    expect(await championAfter(resumed, serial())).toBe(reference);
  });

  // One generation shows it (a whole population drawn from another stream); the three above add nothing.
  it('a different seed gives a different run', async () => {
    expect(referenceAt1).toContain('"format": "spider-evolution/genome"');
    const other = EvolutionRun.create({ ...SETTINGS, seed: SETTINGS.seed + 1 });
    expect(await championAfter(other, serial(), 1)).not.toBe(referenceAt1);
  });
});
