/**
 * Evolution throughput: genome evaluations per second over 1..N Node worker threads on the walk
 * task (the thesis's settings, defaultRunSettings('walk')), and the parallel efficiency
 * evals/s(k) ÷ (k × evals/s(1)). The genomes are a fixed population: the first `--genomes` of
 * EvolutionRun.create with seed 1, evaluated as generation 0 (the same jobs a run would send).
 *
 * Every pool is made and warmed first (each worker evaluates one genome: thread start-up ~0.3 s,
 * module load and JIT warm-up are not timed), then the timed batches run in rounds, each round
 * timing every worker count once, so a change in the machine's load hits every count alike.
 * Quoted: the median over `--runs` rounds, the load average before and after, and the time a
 * 150-genome generation would take at that rate. Also the CPU seconds per evaluation and the cores
 * a batch really got (CPU ÷ wall time): on a shared, loaded machine these show whether a low
 * speedup is the pool's overhead or the other processes. The results of every pool are checked to
 * be identical (an evaluation is a pure function of genome, settings and seed).
 *
 *   npm run --silent bench:evolve -- --json     one JSON line
 *   npm run --silent bench:evolve                a table
 *   options: --max-workers N (default: cores)  --genomes G (default 2·lcm(1..N), capped at 24)
 *            --runs R (default 3)  --seconds T (scored, default 15)  --prep P (default 1)
 *
 *   npm run --silent bench:evolve -- --stream --json   also times every batch with the page's population
 *            stream on (every job streams its poses every 6 control steps to a watcher here, as the
 *            page asks), alternating off/on within each round: streamingOverhead per worker count
 *            is median(on) ÷ median(off) − 1, and the results must be identical either way
 *
 *   npm run --silent bench:evolve -- --queue --json   the local pool of 2 against 2 `cli worker`
 *            processes over a Redis job queue on this machine (tests/bench/evolve-queue.ts): the
 *            throughput ratio and the per-job overhead; --queue-workers N (default 2),
 *            --redis URL (default: a redis-server started on a free loopback port), --genomes
 *            (default 24), --short-jobs J (default 48: jobs of 0.01-s episodes, where the
 *            machinery's own cost shows most)
 */
import { availableParallelism, cpus, loadavg } from 'node:os';
import { parseArgs } from 'node:util';
import type { Outcome } from '../../src/evolution/batch-evaluator';
import type { GenomeEvaluation, GenomeJob } from '../../src/evolution/evaluate-genome';
import { EvolutionRun } from '../../src/evolution/evolution-run';
import { createNodeWorkerPool } from '../../src/evolution/node-worker-endpoint';
import { defaultRunSettings, type RunSettings } from '../../src/evolution/run-settings';
import { DEFAULT_STREAM_REQUEST } from '../../src/evolution/evaluation-stream';
import type { PoolWatcher, WorkerPool } from '../../src/evolution/worker-pool';
import { median } from '../../src/core/math/median';
import { fingerprint, queueBench, round3 } from './evolve-queue';

const { values } = parseArgs({
  options: {
    json: { type: 'boolean', default: false },
    'max-workers': { type: 'string' },
    genomes: { type: 'string' },
    runs: { type: 'string', default: '3' },
    seconds: { type: 'string', default: '15' },
    prep: { type: 'string', default: '1' },
    queue: { type: 'boolean', default: false },
    stream: { type: 'boolean', default: false },
    'queue-workers': { type: 'string' },
    redis: { type: 'string' },
    'short-jobs': { type: 'string' },
  },
  strict: true,
});

function intFlag(name: string, raw: string | undefined, fallback: number, min: number): number {
  if (raw === undefined) return fallback;
  const n = Number(raw);
  if (!Number.isInteger(n) || n < min) throw new Error(`--${name}: expected an integer ≥ ${min}, got '${raw}'`);
  return n;
}

function numFlag(name: string, raw: string, min: number): number {
  const n = Number(raw);
  if (!Number.isFinite(n) || n < min) throw new Error(`--${name}: expected a number ≥ ${min}, got '${raw}'`);
  return n;
}

const gcd = (a: number, b: number): number => (b === 0 ? a : gcd(b, a % b));
const lcmUpTo = (n: number): number =>
  Array.from({ length: n }, (_, i) => i + 1).reduce((a, b) => (a * b) / gcd(a, b), 1);

const cores = availableParallelism();
const maxWorkers = intFlag('max-workers', values['max-workers'], cores, 1);
// A multiple of every worker count, so no count is timed with idle workers in its last round.
const genomeCount = intFlag('genomes', values.genomes, values.queue ? 24 : Math.min(24, 2 * lcmUpTo(maxWorkers)), 1);
const runs = intFlag('runs', values.runs, 3, 1);
const seconds = numFlag('seconds', values.seconds, 0.01);
const prep = numFlag('prep', values.prep, 0);
const GENERATION_SIZE = 150;

const settings = defaultRunSettings('walk', {
  seed: 1,
  populationSize: Math.max(GENERATION_SIZE, genomeCount),
  task: { seconds, preparationSeconds: prep },
});
const genomes = EvolutionRun.create(settings).genomes.slice(0, genomeCount);
const jobs: GenomeJob[] = genomes.map((genome) => ({ id: genome.id, generation: 0, genome }));

const round2 = (x: number): number => Math.round(x * 100) / 100;

type Pool = WorkerPool<GenomeJob, GenomeEvaluation, RunSettings>;

/** What every result line starts with: the bench, the episodes and jobs, the machine and its load. */
function header(bench: string, loadBefore: number[]) {
  return {
    bench,
    task: 'walk',
    episode: { scoredSeconds: seconds, preparationSeconds: prep, simulatedSeconds: seconds + prep },
    genomes: genomeCount,
    runs,
    cores,
    cpu: cpus()[0]?.model ?? 'unknown',
    loadAverageBefore: loadBefore.map(round2),
    loadAverageAfter: loadavg().map(round2),
  };
}

/** --queue: the local pool against queue workers, same jobs (see tests/bench/evolve-queue.ts). */
async function mainQueue(): Promise<void> {
  const loadBefore = loadavg();
  const workers = intFlag('queue-workers', values['queue-workers'], 2, 1);
  const shortCount = intFlag('short-jobs', values['short-jobs'], 48, 1);
  const shortSettings = defaultRunSettings('walk', {
    seed: 1,
    populationSize: Math.max(GENERATION_SIZE, shortCount),
    task: { seconds: 0.01, preparationSeconds: 0 },
  });
  const shortJobs = EvolutionRun.create(shortSettings)
    .genomes.slice(0, shortCount)
    .map((genome) => ({ id: genome.id, generation: 0, genome }));
  const r = await queueBench({ settings, jobs, workers, runs, redisUrl: values.redis, shortSettings, shortJobs });
  const result = { ...header('evolve-queue', loadBefore), ...r };
  if (values.json) {
    process.stdout.write(`${JSON.stringify(result)}\n`);
    return;
  }
  process.stdout.write(
    `evolve bench, queue: walk, ${seconds} s scored + ${prep} s preparation, ${genomeCount} genomes, median of ${runs} rounds\n` +
      `load average before ${result.loadAverageBefore.join(' ')}, after ${result.loadAverageAfter.join(' ')}\n` +
      `local pool of ${workers}: ${r.local.evalsPerSecond} evals/s (${r.local.batchSeconds.join(' ')} s)\n` +
      `${workers} queue workers: ${r.queue.evalsPerSecond} evals/s (${r.queue.batchSeconds.join(' ')} s)\n` +
      `throughput queue ÷ local ${r.throughputRatio}; overhead ${r.overheadMsPerJob} ms per job\n` +
      `${shortCount} jobs of 0.01 s: ${r.short.local.evalsPerSecond} vs ${r.short.queue.evalsPerSecond} evals/s, ` +
      `ratio ${r.short.throughputRatio}, overhead ${r.short.overheadMsPerJob} ms per job\n` +
      `results identical: ${r.consistentResults && r.short.consistentResults ? 'yes' : 'NO'}\n`,
  );
}

async function main(): Promise<void> {
  if (values.queue) return mainQueue();
  const loadBefore = loadavg();
  const counts = Array.from({ length: maxWorkers }, (_, i) => i + 1);
  const pools = new Map<number, Pool>();
  const times = new Map<number, number[]>(counts.map((k) => [k, []]));
  // CPU seconds the process (workers included) spent per batch: what the batch cost whatever the load.
  const cpu = new Map<number, number[]>(counts.map((k) => [k, []]));
  // --stream: the same batches with the population stream on (every job watched, as the page asks).
  const streamTimes = new Map<number, number[]>(counts.map((k) => [k, []]));
  const streamCpu = new Map<number, number[]>(counts.map((k) => [k, []]));
  let frames = 0;
  const watcher: PoolWatcher<GenomeJob> = {
    select: () => true,
    request: DEFAULT_STREAM_REQUEST,
    onFrame: () => {
      frames++;
    },
  };
  let reference: string | null = null;
  let consistent = true;
  let failures = 0;
  const check = (out: Map<number, Outcome<GenomeEvaluation>>): void => {
    const f = fingerprint(out);
    reference ??= f;
    if (f !== reference) consistent = false;
  };
  try {
    const warmStart = performance.now();
    for (const k of counts) {
      const pool = createNodeWorkerPool<GenomeJob, GenomeEvaluation, RunSettings>({
        handler: 'genome',
        context: settings,
        size: k,
        timeLimitMs: 3_600_000,
      });
      pools.set(k, pool);
      // One genome per worker: every thread is started, loaded and JIT-warmed before timing.
      await pool.evaluate(Array.from({ length: k }, (_, i) => jobs[i % jobs.length]!).map((j, i) => ({ ...j, id: i })));
    }
    const warmSeconds = (performance.now() - warmStart) / 1000;
    for (let r = 0; r < runs; r++) {
      // Alternate the order, so neither end of a round is always the more loaded one.
      for (const k of r % 2 === 0 ? counts : [...counts].reverse()) {
        // With --stream, off and on alternate which goes first, round by round.
        const modes = values.stream ? (r % 2 === 0 ? [false, true] : [true, false]) : [false];
        for (const streaming of modes) {
          const pool = pools.get(k)!;
          pool.watch(streaming ? watcher : null);
          const c0 = process.cpuUsage();
          const t0 = performance.now();
          const out = await pool.evaluate(jobs);
          const wall = (performance.now() - t0) / 1000;
          const c = process.cpuUsage(c0);
          pool.watch(null);
          check(out);
          if (streaming) {
            streamTimes.get(k)!.push(wall);
            streamCpu.get(k)!.push((c.user + c.system) / 1e6);
            continue;
          }
          times.get(k)!.push(wall);
          cpu.get(k)!.push((c.user + c.system) / 1e6);
          if (r === 0 && k === 1) failures = [...out.values()].filter((o) => !o.ok).length;
        }
      }
    }
    const base = genomeCount / median(times.get(1)!);
    const rows = counts.map((k) => {
      const ts = times.get(k)!;
      const evalsPerSecond = genomeCount / median(ts);
      return {
        workers: k,
        evalsPerSecond: round3(evalsPerSecond),
        speedup: round3(evalsPerSecond / base),
        efficiency: round3(evalsPerSecond / (k * base)),
        generation150Seconds: round2(GENERATION_SIZE / evalsPerSecond),
        batchSeconds: ts.map(round3),
        cpuSecondsPerEval: round3(median(cpu.get(k)!) / genomeCount),
        /** CPU seconds ÷ wall seconds: the cores the batch really got (k on an idle machine). */
        coresUsed: round2(median(cpu.get(k)!.map((c, i) => c / ts[i]!))),
        ...(values.stream
          ? {
              streamingBatchSeconds: streamTimes.get(k)!.map(round3),
              /** median(stream on) ÷ median(stream off) − 1: what watching the population costs the workers. */
              streamingOverhead: round3(median(streamTimes.get(k)!) / median(ts) - 1),
              /** The same for CPU seconds (workers and main thread): less shaken by the machine's other load. */
              streamingCpuOverhead: round3(median(streamCpu.get(k)!) / median(cpu.get(k)!) - 1),
              streamingCpuSecondsPerEval: round3(median(streamCpu.get(k)!) / genomeCount),
              /** CPU seconds of every batch, off and on, to see the spread. */
              batchCpuSeconds: cpu.get(k)!.map(round3),
              streamingBatchCpuSeconds: streamCpu.get(k)!.map(round3),
            }
          : {}),
      };
    });
    const result = {
      ...header('evolve', loadBefore),
      warmupSeconds: round2(warmSeconds),
      failedEvaluations: failures,
      consistentResults: consistent,
      ...(values.stream ? { streamedFrames: frames } : {}),
      workers: rows,
    };
    if (values.json) {
      process.stdout.write(`${JSON.stringify(result)}\n`);
      return;
    }
    process.stdout.write(
      `evolve bench: walk, ${seconds} s scored + ${prep} s preparation, ${genomeCount} genomes, median of ${runs} rounds, ${cores} cores\n` +
        `load average before ${result.loadAverageBefore.join(' ')}, after ${result.loadAverageAfter.join(' ')}; warm-up ${result.warmupSeconds} s\n\n` +
        `workers  evals/s  speedup  efficiency  150-genome generation  CPU s/eval  cores used  batch seconds\n`,
    );
    for (const row of rows) {
      process.stdout.write(
        `${String(row.workers).padStart(7)}  ${row.evalsPerSecond.toFixed(3).padStart(7)}  ${row.speedup.toFixed(2).padStart(7)}  ` +
          `${row.efficiency.toFixed(2).padStart(10)}  ${`${row.generation150Seconds.toFixed(1)} s`.padStart(21)}  ` +
          `${row.cpuSecondsPerEval.toFixed(3).padStart(10)}  ${row.coresUsed.toFixed(2).padStart(10)}  ${row.batchSeconds.join(' ')}\n`,
      );
    }
    if (values.stream) {
      for (const row of rows) {
        process.stdout.write(
          `streaming, ${row.workers} worker(s): overhead ${((row.streamingOverhead ?? 0) * 100).toFixed(1)} % wall, ` +
            `${((row.streamingCpuOverhead ?? 0) * 100).toFixed(1)} % CPU ` +
            `(on: ${(row.streamingBatchSeconds ?? []).join(' ')} s; off: ${row.batchSeconds.join(' ')} s)\n`,
        );
      }
    }
    process.stdout.write(
      `\nresults identical across worker counts${values.stream ? ' and stream on/off' : ''}: ${consistent ? 'yes' : 'NO'}; failed evaluations: ${failures}\n`,
    );
  } finally {
    await Promise.all([...pools.values()].map((p) => p.close()));
  }
}

main().catch((err: unknown) => {
  process.stderr.write(`bench:evolve: ${err instanceof Error ? err.message : String(err)}\n`);
  process.exitCode = 1;
});
