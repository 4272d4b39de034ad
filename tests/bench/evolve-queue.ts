/**
 * `bench:evolve -- --queue`: the same genome jobs evaluated by the local pool of N threads and by N
 * `cli worker` processes (one evaluation at a time each) over a Redis job queue on this machine,
 * timed in alternating rounds, so that a change in load hits both alike. Reported: the throughput
 * ratio queue ÷ local and the per-job overhead ((queue − local batch time) × N ÷ jobs: the
 * worker-time each job costs extra), for the given episodes and for the shortest (0.01 s, no
 * preparation: mostly building the spider), where the machinery's own cost shows most.
 * Redis: a redis-server started on a free loopback port, or `--redis URL`.
 */
import type { Outcome } from '../../src/evolution/batch-evaluator';
import type { GenomeEvaluation, GenomeJob } from '../../src/evolution/evaluate-genome';
import { createNodeWorkerPool } from '../../src/evolution/node-worker-endpoint';
import { QueueEvaluator } from '../../src/evolution/queue/queue-evaluator';
import type { RunSettings } from '../../src/evolution/run-settings';
import { WorkerProcess } from '../fixtures/redis/queue-worker-process';
import { RedisServer } from '../fixtures/redis/redis-server';
import { median } from '../../src/core/math/median';

export interface QueueBenchOptions {
  readonly settings: RunSettings;
  readonly jobs: readonly GenomeJob[];
  readonly workers: number;
  readonly runs: number;
  readonly redisUrl: string | undefined;
  /** The same jobs with the shortest episodes, `shortJobs` of them. */
  readonly shortSettings: RunSettings;
  readonly shortJobs: readonly GenomeJob[];
}

export const round3 = (x: number): number => Math.round(x * 1000) / 1000;

/** The fitness of every job, failures named, for comparing evaluators. */
export function fingerprint(out: Map<number, Outcome<GenomeEvaluation>>): string {
  return [...out].map(([id, o]) => `${id}:${o.ok ? o.result.fitness : `failed(${o.reason})`}`).join(',');
}

interface Compared {
  local: { evalsPerSecond: number; batchSeconds: number[] };
  queue: { evalsPerSecond: number; batchSeconds: number[] };
  /** Queue ÷ local throughput (1 = no cost). */
  throughputRatio: number;
  /** Extra worker-milliseconds per job on the queue: (queue − local batch time) × workers ÷ jobs. */
  overheadMsPerJob: number;
  consistentResults: boolean;
}

/** Times the same jobs on a local pool and through the queue, in alternating rounds (warm-up not timed). */
async function compare(
  url: string,
  settings: RunSettings,
  jobs: readonly GenomeJob[],
  workers: number,
  runs: number,
  closers: (() => Promise<unknown>)[],
): Promise<Compared> {
  const local = createNodeWorkerPool<GenomeJob, GenomeEvaluation, RunSettings>({
    handler: 'genome',
    context: settings,
    size: workers,
    timeLimitMs: 3_600_000,
  });
  closers.push(() => local.close());
  const queue = await QueueEvaluator.open<GenomeJob, GenomeEvaluation, RunSettings>({
    url,
    handler: 'genome',
    context: settings,
    label: 'bench',
    timeLimitMs: 3_600_000,
  });
  closers.push(() => queue.close());
  // Every thread started, loaded and JIT-warmed first (two jobs per worker).
  const warm = Array.from({ length: 2 * workers }, (_, i) => ({ ...jobs[i % jobs.length]!, id: i }));
  await local.evaluate(warm);
  await queue.evaluate(warm);
  const times = { local: [] as number[], queue: [] as number[] };
  let reference: string | null = null;
  let consistent = true;
  for (let r = 0; r < runs; r++) {
    for (const mode of r % 2 === 0 ? (['local', 'queue'] as const) : (['queue', 'local'] as const)) {
      const t0 = performance.now();
      const out = await (mode === 'local' ? local : queue).evaluate(jobs);
      times[mode].push((performance.now() - t0) / 1000);
      reference ??= fingerprint(out);
      if (fingerprint(out) !== reference) consistent = false;
    }
  }
  await queue.close();
  await local.close();
  const localS = median(times.local);
  const queueS = median(times.queue);
  return {
    local: { evalsPerSecond: round3(jobs.length / localS), batchSeconds: times.local.map(round3) },
    queue: { evalsPerSecond: round3(jobs.length / queueS), batchSeconds: times.queue.map(round3) },
    throughputRatio: round3(localS / queueS),
    overheadMsPerJob: round3(((queueS - localS) * 1000 * workers) / jobs.length),
    consistentResults: consistent,
  };
}

export async function queueBench(o: QueueBenchOptions) {
  const redis = o.redisUrl === undefined ? await RedisServer.start() : null;
  const url = o.redisUrl ?? redis!.url;
  const closers: (() => Promise<unknown>)[] = [];
  try {
    const workers = await Promise.all(
      Array.from({ length: o.workers }, (_, i) => WorkerProcess.start(url, `bench-${i + 1}`, 1)),
    );
    closers.push(() => Promise.all(workers.map((w) => w.stop())));
    const episodes = await compare(url, o.settings, o.jobs, o.workers, o.runs, closers);
    const short = await compare(url, o.shortSettings, o.shortJobs, o.workers, o.runs, closers);
    return { workers: o.workers, redis: redis === null ? 'given' : 'started on loopback', ...episodes, short };
  } finally {
    for (const close of closers.reverse()) await close().catch(() => undefined);
    await redis?.dispose();
  }
}
