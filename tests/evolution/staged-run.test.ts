// A staged run moves through its stages by itself, records where it is in its log and checkpoint,
// and is a pure function of its settings and plan: the same champion file, byte for byte, when
// resumed mid-stage and over 2 worker threads (the pool made again for each stage; that 1, 2 or 3
// threads give one run is evolution-determinism.test.ts's to show).
import { afterAll, describe, expect, it } from 'vitest';
import { championFileText } from '../../src/evolution/champion-file';
import { makeCheckpoint, restoreCheckpoint } from '../../src/evolution/checkpoint';
import * as genomeHandler from '../../src/evolution/evaluate-genome';
import type { GenomeEvaluation, GenomeJob } from '../../src/evolution/evaluate-genome';
import { EvolutionRun, evolve, type GenomeEvaluator } from '../../src/evolution/evolution-run';
import { createNodeWorkerPool } from '../../src/evolution/node-worker-endpoint';
import { defaultRunSettings, type RunSettings } from '../../src/evolution/run-settings';
import { SerialEvaluator } from '../../src/evolution/serial-evaluator';
import { StageEvaluator } from '../../src/evolution/stage-evaluator';
import { parseStagePlan } from '../../src/evolution/stages';
import type { GenomeData } from '../../src/core/neat/genome-types';

// Tiny episodes: a test, not a training run. Rules chosen to fire at known generations: 'a' after
// two generations; 'b' once its champion has gone at least −1000 (any summary) twice in a row.
const SETTINGS = defaultRunSettings('walk', {
  seed: 20261217,
  populationSize: 6,
  task: { seconds: 0.25, preparationSeconds: 0.25 },
});
const PLAN = parseStagePlan([
  { name: 'a', until: { maxGenerations: 2 } },
  { name: 'b', task: { seconds: 0.5 }, until: { championDistance: -1000, holdFor: 2 } },
  {
    name: 'c',
    evaluation: { trials: 2, aggregate: 'min' },
    neat: { allowClones: false },
    controller: { yawGain: 2 },
  },
]);
const GENERATIONS = 5;
// Generous: worker threads start slowly on a loaded machine (a limit, not a timed assertion).
const SLOW = 600_000;
const made: RunSettings[] = [];
const closers: GenomeEvaluator[] = [];

const staged = (): EvolutionRun => EvolutionRun.create(SETTINGS).staged({ plan: PLAN, index: 0, enteredAt: 0 });

function evaluatorFor(run: EvolutionRun, workers: number): GenomeEvaluator {
  const e = new StageEvaluator(
    () => run.settings,
    (s) => {
      made.push(s);
      return workers === 0
        ? SerialEvaluator.forHandler(genomeHandler, s as unknown)
        : createNodeWorkerPool<GenomeJob, GenomeEvaluation, RunSettings>({
            handler: 'genome',
            context: s,
            size: workers,
          });
    },
  );
  closers.push(e);
  return e;
}

/** The champion file, and the population bred after the last generation (under stage c's NEAT settings). */
async function championAfter(run: EvolutionRun, workers: number): Promise<string> {
  await evolve(run, evaluatorFor(run, workers), { untilGeneration: GENERATIONS });
  const c = run.champion();
  if (!c) throw new Error('no champion');
  return `${championFileText(c, run.settings, { source: 'test' })}\n${JSON.stringify(run.populationState)}`;
}

afterAll(async () => {
  await Promise.all(closers.map((e) => e.close()));
});

describe('a staged run', () => {
  let reference = '';
  let checkpointAt3 = '';

  it('moves on by its rules, marks each generation with its stage, and changes its settings', async () => {
    const run = staged();
    const seen: { generation: number; seconds: number; trials: number }[] = [];
    await evolve(run, evaluatorFor(run, 0), {
      untilGeneration: 3,
      reporters: [
        {
          onGenerationStart: (g) =>
            seen.push({ generation: g, seconds: run.settings.task.seconds, trials: run.settings.evaluation.trials }),
          onGenerationEnd: (_r, r) => {
            if (r.generation === 3) checkpointAt3 = JSON.stringify(makeCheckpoint(r));
          },
        },
      ],
    });
    made.length = 0;
    reference = await championAfter(run, 0);
    expect(run.history.map((r) => r.stage)).toEqual([
      { index: 0, name: 'a' },
      { index: 0, name: 'a', ended: '2 generations in the stage' },
      { index: 1, name: 'b' },
      { index: 1, name: 'b', ended: 'champion distance ≥ -1000 in 2 generations in a row' },
      { index: 2, name: 'c' },
    ]);
    expect(seen).toEqual([
      { generation: 0, seconds: 0.25, trials: 1 },
      { generation: 1, seconds: 0.25, trials: 1 },
      { generation: 2, seconds: 0.5, trials: 1 },
    ]);
    expect(run.settings.task.seconds).toBe(0.5);
    expect(run.settings.evaluation.trials).toBe(2);
    // Stage c breeds without clones: the run's settings and its population's say so, and a checkpoint keeps it.
    expect(run.settings.neat.allowClones).toBe(false);
    expect(run.populationState.settings.allowClones).toBe(false);
    expect(SETTINGS.neat.allowClones).toBe(true);
    expect(restoreCheckpoint(JSON.stringify(makeCheckpoint(run))).settings.neat.allowClones).toBe(false);
    expect(run.history[4]!.episodes).toBe(12);
    // ... and with its yaw gain, which its champion file carries (the walk bar replays that file).
    expect(run.settings.controller.yawGain).toBe(2);
    const championFile = JSON.parse(championFileText(run.champion()!, run.settings, { source: 'test' }));
    expect(championFile.controller.yawGain).toBe(2);
    // Stage c's evaluator was made for its settings (the serial one once per stage from gen 3 on: b, c).
    expect(made.map((s) => [s.task.seconds, s.evaluation.trials])).toEqual([
      [0.5, 1],
      [0.5, 2],
    ]);
    expect(run.stage).toMatchObject({ index: 2, enteredAt: 4 });
    const cp = JSON.parse(JSON.stringify(makeCheckpoint(run)));
    expect(cp.stages).toEqual({ plan: JSON.parse(JSON.stringify(PLAN)), index: 2, enteredAt: 4 });
  });

  it(
    'resumed mid-stage (generation 3, one generation into b) gives the same champion file',
    async () => {
      const resumed = restoreCheckpoint(checkpointAt3);
      expect(resumed.stage).toMatchObject({ index: 1, enteredAt: 2 });
      expect(resumed.settings.task.seconds).toBe(0.5);
      expect(await championAfter(resumed, 0)).toBe(reference);
    },
    SLOW,
  );

  it(
    '2 worker threads, a pool per stage, give the same champion file',
    async () => {
      expect(await championAfter(staged(), 2)).toBe(reference);
    },
    SLOW,
  );

  it('a checkpoint whose stage state is wrong is refused, naming the field; one without stages loads as before', () => {
    const cp = JSON.parse(checkpointAt3);
    expect(() => restoreCheckpoint(JSON.stringify({ ...cp, stages: { ...cp.stages, index: 3 } }), 'x.json')).toThrow(
      /x\.json: stages\.index: 3 is past the plan's 3 stages/,
    );
    expect(() =>
      restoreCheckpoint(JSON.stringify({ ...cp, stages: { ...cp.stages, enteredAt: 1 } }), 'x.json'),
    ).toThrow(/history\[1\] is not marked as stage 1/);
    const { stages: _s, ...plain } = cp;
    const run = restoreCheckpoint(JSON.stringify(plain));
    expect(run.stage).toBeNull();
    expect(run.generation).toBe(3);
  });

  it(
    'starts the search over by its restart rule: logged, counted anew, reproducible from a checkpoint',
    async () => {
      // No champion goes 1000 units in 0.25 s: the rule fires after every second generation of 'a'.
      const plan = parseStagePlan([
        { name: 'a', until: { maxGenerations: 3 }, restart: { afterGenerations: 2, unlessChampionDistance: 1000 } },
        { name: 'b' },
      ]);
      const restarting = () => EvolutionRun.create(SETTINGS).staged({ plan, index: 0, enteredAt: 0 });
      const run = restarting();
      let atGeneration2: GenomeData[] = [];
      const idsBefore: number[] = [];
      let checkpointAt3Restarting = '';
      await evolve(run, evaluatorFor(run, 0), {
        untilGeneration: 3,
        reporters: [
          {
            onGenerationStart: (g, genomes) => {
              if (g === 2) atGeneration2 = genomes.map((x) => structuredClone(x));
              else idsBefore.push(...genomes.map((x) => x.id));
            },
            onGenerationEnd: (_r, r) => {
              if (r.generation === 3) checkpointAt3Restarting = JSON.stringify(makeCheckpoint(r));
            },
          },
        ],
      });
      const why = 'no champion went 1000 in 2 generations';
      expect(run.history.map((r) => r.stage)).toEqual([
        { index: 0, name: 'a' },
        { index: 0, name: 'a', restarted: why },
        { index: 0, name: 'a' },
      ]);
      expect(run.stage).toMatchObject({ index: 0, enteredAt: 2 });
      // Generation 2 is a fresh first generation: the seed genome's shape, ids past every earlier one.
      const first = EvolutionRun.create(SETTINGS).genomes;
      const earlier = Math.max(...idsBefore);
      for (const g of atGeneration2) {
        expect(g.links.map((l) => l.innovation)).toEqual(first[0]!.links.map((l) => l.innovation));
        expect(g.id).toBeGreaterThan(earlier);
      }
      await evolve(run, evaluatorFor(run, 0), { untilGeneration: 6 });
      expect(run.history.map((r) => r.stage?.restarted ?? r.stage?.ended ?? null)).toEqual([
        null,
        why,
        null,
        why,
        null,
        why,
      ]);
      const resumed = restoreCheckpoint(checkpointAt3Restarting);
      expect(resumed.stage).toMatchObject({ index: 0, enteredAt: 2 });
      await evolve(resumed, evaluatorFor(resumed, 0), { untilGeneration: 6 });
      expect(JSON.stringify(makeCheckpoint(resumed))).toBe(JSON.stringify(makeCheckpoint(run)));
      // A champion that goes far enough keeps the population: no restart.
      const keep = parseStagePlan([
        { name: 'a', until: { maxGenerations: 9 }, restart: { afterGenerations: 1, unlessChampionDistance: -1000 } },
        { name: 'b' },
      ]);
      const kept = EvolutionRun.create(SETTINGS).staged({ plan: keep, index: 0, enteredAt: 0 });
      await evolve(kept, evaluatorFor(kept, 0), { untilGeneration: 2 });
      expect(kept.history.map((r) => r.stage)).toEqual([
        { index: 0, name: 'a' },
        { index: 0, name: 'a' },
      ]);
      expect(() =>
        parseStagePlan([
          { name: 'a', until: { maxGenerations: 1 } },
          { name: 'b', restart: { afterGenerations: 2, unlessChampionDistance: 1 } },
        ]),
      ).toThrow(/stages\[1\]\.restart: only the first stage may restart the search/);
    },
    SLOW,
  );

  it('refuses a plan whose later stage does not apply, before any work', () => {
    const plan = parseStagePlan([
      { name: 'a', until: { maxGenerations: 1 } },
      { name: 'b', task: { seconds: -1 } },
    ]);
    expect(() => EvolutionRun.create(SETTINGS).staged({ plan, index: 0, enteredAt: 0 })).toThrow(
      /stage 1 'b': invalid run settings:\n.*task\.seconds/,
    );
    const resized = parseStagePlan([
      { name: 'a', until: { maxGenerations: 1 } },
      { name: 'b', neat: { populationSize: 9 } },
    ]);
    expect(() => EvolutionRun.create(SETTINGS).staged({ plan: resized, index: 0, enteredAt: 0 })).toThrow(
      /stage 1 'b': a stage cannot change neat\.populationSize \(6\)/,
    );
    expect(() => parseStagePlan([{ name: 'a', neat: { allowClones: false } }])).toThrow(
      /stages\[0\]\.neat: the first stage/,
    );
  });
});
