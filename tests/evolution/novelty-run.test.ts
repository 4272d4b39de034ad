// Novelty search in the evolution loop: settings, behaviour from workers, search scores for
// selection, the objective champion, checkpoints with the archive; deterministic on 2 workers (that
// 1, 2 or 3 threads give one run is evolution-determinism.test.ts's to show).
import { afterAll, describe, expect, it } from 'vitest';
import { parseNoveltySettings } from '../../src/core/novelty/settings';
import { championFileText } from '../../src/evolution/champion-file';
import { makeCheckpoint, restoreCheckpoint } from '../../src/evolution/checkpoint';
import * as genomeHandler from '../../src/evolution/evaluate-genome';
import type { GenomeEvaluation, GenomeJob } from '../../src/evolution/evaluate-genome';
import { EvolutionRun, evolve, type GenomeEvaluator } from '../../src/evolution/evolution-run';
import { createNodeWorkerPool } from '../../src/evolution/node-worker-endpoint';
import { defaultRunSettings, parseRunSettings, type RunSettings } from '../../src/evolution/run-settings';
import { SerialEvaluator } from '../../src/evolution/serial-evaluator';

const BASE = { seed: 7, populationSize: 12, task: { seconds: 0.5, preparationSeconds: 0.25 } } as const;
const NOVELTY = { behaviour: { samples: 5, intervalSeconds: 0.1 }, k: 4, pMin: 0.05, pMinMin: 0.005 };
const SETTINGS = defaultRunSettings('walk', { ...BASE, search: 'novelty+objective', novelty: NOVELTY });
const evaluators: GenomeEvaluator[] = [];

const serial = (s: RunSettings): GenomeEvaluator => SerialEvaluator.forHandler(genomeHandler, s as unknown);
function pool(s: RunSettings, size: number): GenomeEvaluator {
  const p = createNodeWorkerPool<GenomeJob, GenomeEvaluation, RunSettings>({ handler: 'genome', context: s, size });
  evaluators.push(p);
  return p;
}
/** Everything a run leaves: its champion file, log and checkpoint. */
function outcome(run: EvolutionRun): string {
  const champion = run.champion();
  if (!champion) throw new Error('no champion');
  return [
    championFileText(champion, run.settings, { source: 'test' }),
    JSON.stringify(run.history),
    JSON.stringify(makeCheckpoint(run)),
  ].join('\n');
}
function problems(input: Record<string, unknown>): string {
  try {
    parseRunSettings({ ...defaultRunSettings('walk'), ...input });
  } catch (e) {
    return (e as Error).message;
  }
  return 'accepted';
}

afterAll(async () => {
  await Promise.all(evaluators.map((e) => e.close()));
});

describe('novelty search settings in a run', () => {
  it('leave an objective run as it was: neither key, and no novelty in results or checkpoints', async () => {
    const s = defaultRunSettings('walk', BASE);
    expect(Object.keys(s)).not.toContain('search');
    expect(Object.keys(s)).not.toContain('novelty');
    expect(parseRunSettings({ ...s, search: 'objective' })).toEqual(s);
    const run = EvolutionRun.create(s);
    await evolve(run, serial(s), { untilGeneration: 1 });
    expect(run.history[0]).not.toHaveProperty('novelty');
    expect(makeCheckpoint(run)).not.toHaveProperty('novelty');
    const one = genomeHandler.evaluateGenomeWith(genomeHandler.prepareEvaluation(s), {
      id: run.genomes[0]!.id,
      generation: 1,
      genome: run.genomes[0]!,
    });
    expect(one).not.toHaveProperty('behaviour');
    expect(genomeHandler.transferables(one)).toEqual([]);
  });

  it("fill the novelty defaults (MultiNEAT's, the 15 × 1-s trajectory, rank weight 0.5)", () => {
    const s = defaultRunSettings('walk', { search: 'novelty' });
    expect(s.search).toBe('novelty');
    expect(s.novelty).toEqual({
      ...parseNoveltySettings(), // MultiNEAT's (tests/core/novelty/archive.test.ts lists them)
      behaviour: { kind: 'trajectory', samples: 15, intervalSeconds: 1 },
      noveltyWeight: 0.5,
      normalise: 'rank',
    });
    expect(parseRunSettings(JSON.parse(JSON.stringify(s)))).toEqual(s);
  });

  it('name every problem', () => {
    expect(problems({ search: 'novel' })).toMatch(/search: expected 'objective', 'novelty', 'novelty\+objective'/);
    expect(problems({ novelty: { k: 3 } })).toMatch(/novelty: only used with search 'novelty' or 'novelty\+objective'/);
    const m = problems({ search: 'novelty', novelty: { K: 3, pMin: 0.1, pMinMin: 0.2, behaviour: { samples: 0 } } });
    expect(m).toMatch(/novelty\.K: unknown key/);
    expect(m).toMatch(/novelty\.pMinMin: must not exceed pMin/);
    expect(m).toMatch(/novelty\.behaviour\.samples: /);
    expect(problems({ search: 'novelty', novelty: 3 })).toMatch(/novelty: /);
  });
});

describe('a novelty+objective run', () => {
  let reference = '';
  let checkpointAt2 = '';

  it('scores by novelty and fitness, archives behaviours, and keeps the best-by-fitness champion', async () => {
    const run = EvolutionRun.create(SETTINGS);
    await evolve(run, serial(SETTINGS), {
      untilGeneration: 3,
      reporters: [
        {
          onGenerationEnd: (record, r) => {
            expect(record.failures).toEqual([]);
            if (r.generation === 2) checkpointAt2 = JSON.stringify(makeCheckpoint(r));
          },
        },
      ],
    });
    const h = run.history;
    expect(h.map((r) => r.novelty!.archiveSize)).toEqual(
      h.map((_, i) => h.slice(0, i + 1).reduce((n, r) => n + r.novelty!.added, 0)),
    );
    expect(h[0]!.novelty!.added).toBeGreaterThan(0);
    for (const r of h) expect(r.novelty!.bestNovelty).toBeGreaterThan(0);
    // The champion is the best task fitness of the whole run; the log's best is task fitness too.
    const champion = run.champion()!;
    expect(champion.fitness).toBe(Math.max(...h.map((r) => r.best)));
    expect(h[champion.generation]!.best).toBe(champion.fitness);
    const checkpoint = makeCheckpoint(run) as unknown as { novelty: { archive: { entries: unknown[] } } };
    expect(checkpoint.novelty.archive.entries).toHaveLength(h[2]!.novelty!.archiveSize);
    reference = outcome(run);
  });

  it('is the same on 2 worker threads (the behaviour comes back from the workers)', async () => {
    const run = EvolutionRun.create(SETTINGS);
    await evolve(run, pool(SETTINGS, 2), { untilGeneration: 3 });
    expect(outcome(run)).toBe(reference);
  });

  it('resumes from a checkpoint with its archive exactly', async () => {
    const resumed = restoreCheckpoint(checkpointAt2);
    await evolve(resumed, serial(SETTINGS), { untilGeneration: 3 });
    expect(outcome(resumed)).toBe(reference);
  });

  it('refuses a checkpoint whose novelty state is missing, altered or out of place', () => {
    const cp = JSON.parse(checkpointAt2) as Record<string, unknown> & { novelty: { archive: Record<string, unknown> } };
    const { novelty, ...without } = cp;
    expect(() => restoreCheckpoint(JSON.stringify(without))).toThrow(/without its novelty state/);
    const k = JSON.parse(checkpointAt2);
    k.novelty.archive.settings.k = 9;
    expect(() => restoreCheckpoint(JSON.stringify(k))).toThrow(/archive's settings differ/);
    const bad = JSON.parse(checkpointAt2);
    bad.novelty.archive.pMin = -1;
    expect(() => restoreCheckpoint(JSON.stringify(bad))).toThrow(/pMin/);
    const objective = makeCheckpoint(EvolutionRun.create(defaultRunSettings('walk', BASE)));
    expect(() => restoreCheckpoint(JSON.stringify({ ...objective, novelty }))).toThrow(/searches on the objective/);
  });

  it('selects differently from the objective run with the same seed', async () => {
    const objective = EvolutionRun.create(defaultRunSettings('walk', BASE));
    const novelty = EvolutionRun.create(defaultRunSettings('walk', { ...BASE, search: 'novelty', novelty: NOVELTY }));
    expect(JSON.stringify(novelty.genomes)).toBe(JSON.stringify(objective.genomes)); // same first generation
    await evolve(objective, serial(objective.settings), { untilGeneration: 1 });
    await evolve(novelty, serial(novelty.settings), { untilGeneration: 1 });
    expect(novelty.history[0]!.best).toBe(objective.history[0]!.best); // the same task fitness ...
    expect(JSON.stringify(novelty.genomes)).not.toBe(JSON.stringify(objective.genomes)); // ... bred differently
  });
});
