// Streaming an evaluation (the page's population view) only reads it: a streamed evaluation
// returns exactly what an unstreamed one does, frames come every `everySteps` control steps of
// simulated time plus one at each trial's end, and through the worker protocol only the jobs the
// watcher selects stream, with the pool's results unchanged.
import { describe, expect, it } from 'vitest';
import { evaluateGenomeWith, prepareEvaluation, type GenomeJob } from '../../src/evolution/evaluate-genome';
import { EpisodeStreamer, parseStreamRequest, type PoseFrame } from '../../src/evolution/evaluation-stream';
import { EvolutionRun } from '../../src/evolution/evolution-run';
import { defaultRunSettings, type RunSettings } from '../../src/evolution/run-settings';
import { inProcessGenomePool } from '../fixtures/in-process-pool';

function jobsFor(settings: RunSettings, n: number): GenomeJob[] {
  return EvolutionRun.create(settings)
    .genomes.slice(0, n)
    .map((genome) => ({ id: genome.id, generation: 0, genome }));
}

function collect(everySteps: number): { frames: PoseFrame[]; streamer: EpisodeStreamer } {
  const frames: PoseFrame[] = [];
  // What a worker's post does: a structured clone, so the streamer's reused arrays are copied.
  const streamer = new EpisodeStreamer({
    request: { everySteps },
    post: (f) => frames.push(structuredClone(f) as PoseFrame),
  });
  return { frames, streamer };
}

describe('a streamed evaluation', () => {
  const cases: [string, RunSettings][] = [
    [
      'walk, 2 trials',
      defaultRunSettings('walk', {
        seed: 3,
        populationSize: 6,
        task: { seconds: 0.5, preparationSeconds: 0.25 },
        evaluation: { trials: 2 },
      }),
    ],
    [
      'stand',
      defaultRunSettings('stand', { seed: 4, populationSize: 6, task: { seconds: 0.5, preparationSeconds: 0.25 } }),
    ],
  ];
  it.each(cases)('returns exactly the unstreamed result (%s)', (_name, settings) => {
    const prep = prepareEvaluation(settings);
    for (const job of jobsFor(settings, 2)) {
      const plain = evaluateGenomeWith(prep, job);
      const { frames, streamer } = collect(6);
      const streamed = evaluateGenomeWith(prep, job, streamer);
      expect(streamed).toEqual(plain);
      expect(Object.is(streamed.fitness, plain.fitness)).toBe(true);
      expect(frames.length).toBeGreaterThan(2);
    }
  });

  it('sends a frame every everySteps control steps and one at each trial end, with the final fitness', () => {
    const settings = cases[0]![1];
    const prep = prepareEvaluation(settings);
    const job = jobsFor(settings, 1)[0]!;
    const { frames, streamer } = collect(5);
    const result = evaluateGenomeWith(prep, job, streamer);
    const dt = 1 / 60;
    for (const trial of [0, 1]) {
      const mine = frames.filter((f) => f.trial === trial);
      const last = mine.at(-1)!;
      expect(last.done).toBe(true);
      expect(last.score).toBe(result.trials[trial]!.fitness);
      const running = mine.slice(0, -1);
      expect(running.every((f) => !f.done)).toBe(true);
      running.forEach((f, i) => expect(f.time).toBeCloseTo((i + 1) * 5 * dt, 9));
      // Unscored preparation first (no score), then the scored phase with the task's running score.
      expect(running[0]!.phase).toBe('preparation');
      expect(running[0]!.score).toBeNull();
      expect(running.some((f) => f.phase === 'scored' && typeof f.score === 'number')).toBe(true);
      expect(last.poses.length).toBe(45 * 7);
    }
    // The poses move: the first and the last frame differ.
    expect([...frames[0]!.poses]).not.toEqual([...frames.at(-1)!.poses]);
  });

  it('rejects a bad request', () => {
    expect(() => parseStreamRequest({ everySteps: 0 })).toThrow(/everySteps/);
    expect(() => parseStreamRequest(null)).toThrow(/everySteps/);
    expect(parseStreamRequest({ everySteps: 3 })).toEqual({ everySteps: 3 });
  });
});

describe('streaming through the worker pool', () => {
  it('streams only the selected jobs and returns the same results as an unwatched pool', async () => {
    const settings = defaultRunSettings('walk', {
      seed: 5,
      populationSize: 6,
      task: { seconds: 0.25, preparationSeconds: 0.1 },
    });
    const jobs = jobsFor(settings, 6);
    const plain = inProcessGenomePool(settings, 2);
    const watched = inProcessGenomePool(settings, 2);
    const framesById = new Map<number, number>();
    watched.watch({
      select: (_job, index) => index % 2 === 0,
      request: { everySteps: 4 },
      onFrame: (id) => framesById.set(id, (framesById.get(id) ?? 0) + 1),
    });
    try {
      const a = await plain.evaluate(jobs);
      const b = await watched.evaluate(jobs);
      expect(b).toEqual(a);
      expect([...framesById.keys()].sort((x, y) => x - y)).toEqual([jobs[0]!.id, jobs[2]!.id, jobs[4]!.id]);
      for (const n of framesById.values()) expect(n).toBeGreaterThan(1);
      // watch(null): nothing streams any more.
      watched.watch(null);
      framesById.clear();
      await watched.evaluate(jobs.map((j) => ({ ...j, id: j.id + 1000 })));
      expect(framesById.size).toBe(0);
    } finally {
      await plain.close();
      await watched.close();
    }
  });
});
