/**
 * Time to a walker: per seed, the default walk recipe from scratch until its champion passes the
 * walk bar — `cli train --task walk --recipe ours --seed S --workers W --generations G
 * --until walker --json`, one process after another, so every seed has the machine alike —
 * and what it took: wall minutes (workers started, bar replays and all), generations, genome
 * evaluations, the walker's 15-s and 60-s distances (of the last champion judged, when none passed).
 *
 *   npm run --silent bench:walker -- --seeds N [--first-seed S] [--workers W] [--max-generations G] [--resume]
 *     [--settings FILE] --json
 *
 * Prints one JSON line: {runs: [{seed, passed, minutes, generations, evaluations, distance_15s,
 * distance_60s}], passed, median_minutes}; without --json, a line per seed. `passed` counts the
 * seeds that reached the bar; median_minutes is the median over all seeds with a seed that did
 * not pass counted as longer than any (null when the median falls on one). Each seed's walker,
 * checkpoint and log are kept in --out-dir (default runs/bench-walker/seed-S.*).
 * Defaults: --seeds 5, --first-seed 1, --workers 2, --max-generations 300.
 *
 * --settings FILE times another recipe (a settings file as `cli train --settings` reads it, e.g. a
 * lever under docs/data/levers/) instead of the default one, so that a lever is measured the same way.
 *
 * --resume goes on from what --out-dir holds, so that a bench longer than a sitting can be
 * stopped (at any time; what a generation had done is redone) and run again: a seed whose log
 * ends in a walker is read from its log, one with a checkpoint is trained on from it
 * (`cli train --resume`), the others start from scratch. A resumed seed's minutes are its log's
 * (every generation's evaluation and bar-replay seconds, each generation once): the seconds its
 * processes spent starting workers, and re-judging the champion on resuming, are not counted.
 *
 * For a quick check that it works only (not a measurement): --test-only-population N runs the
 * recipe at another population.
 */
import { spawn } from 'node:child_process';
import { existsSync, mkdirSync, readFileSync } from 'node:fs';
import { join, resolve } from 'node:path';
import { parseArgs } from 'node:util';

const ROOT = new URL('../..', import.meta.url).pathname;

const { values } = parseArgs({
  options: {
    seeds: { type: 'string', default: '5' },
    'first-seed': { type: 'string', default: '1' },
    workers: { type: 'string', default: '2' },
    'max-generations': { type: 'string', default: '300' },
    'out-dir': { type: 'string', default: 'runs/bench-walker' },
    json: { type: 'boolean', default: false },
    resume: { type: 'boolean', default: false },
    settings: { type: 'string' },
    'test-only-population': { type: 'string' },
  },
  strict: true,
});

function intFlag(name: string, raw: string, min: number): number {
  const n = Number(raw);
  if (!Number.isInteger(n) || n < min) throw new Error(`--${name}: expected an integer ≥ ${min}, got '${raw}'`);
  return n;
}

interface WalkerRun {
  seed: number;
  passed: boolean;
  minutes: number;
  generations: number;
  evaluations: number;
  distance_15s: number | null;
  distance_60s: number | null;
}

/** The median with non-passing runs as +∞; null when it is one of them. */
function medianMinutes(runs: readonly WalkerRun[]): number | null {
  if (runs.length === 0) return null;
  const t = runs.map((r) => (r.passed ? r.minutes : Number.POSITIVE_INFINITY)).sort((a, b) => a - b);
  const m = t.length % 2 === 1 ? t[(t.length - 1) / 2]! : (t[t.length / 2 - 1]! + t[t.length / 2]!) / 2;
  return Number.isFinite(m) ? Number(m.toFixed(2)) : null;
}

/** What a seed's log says of the generations it holds: their wall seconds, genomes and last bar verdict. */
interface SeedLog {
  generations: number;
  seconds: number;
  evaluations: number;
  walker: { distance_15s: number | null; distance_60s: number | null; passed: boolean } | null;
}

function readSeedLog(path: string): SeedLog {
  const log: SeedLog = { generations: 0, seconds: 0, evaluations: 0, walker: null };
  for (const line of readFileSync(path, 'utf8').split('\n')) {
    if (line.trim() === '') continue;
    const r = JSON.parse(line) as {
      evalSeconds?: number;
      species: [number, number][];
      walkerBar?: { passed: boolean; distance_15s: number | null; distance_60s: number | null; checkSeconds: number };
    };
    log.generations++;
    log.seconds += (r.evalSeconds ?? 0) + (r.walkerBar?.checkSeconds ?? 0);
    for (const [, size] of r.species) log.evaluations += size;
    if (r.walkerBar) log.walker = r.walkerBar;
  }
  return log;
}

/** A seed whose log ends in a walker (or at the cap), read back without training. */
function finishedSeed(seed: number, log: SeedLog, cap: number): WalkerRun | null {
  if (!log.walker?.passed && log.generations < cap) return null;
  return {
    seed,
    passed: log.walker?.passed ?? false,
    minutes: Number((log.seconds / 60).toFixed(2)),
    generations: log.generations,
    evaluations: log.evaluations,
    distance_15s: log.walker?.distance_15s ?? null,
    distance_60s: log.walker?.distance_60s ?? null,
  };
}

/** One seed: the trainer as a child process (its progress on our stderr), its --json line parsed. */
function trainSeed(
  seed: number,
  workers: number,
  cap: number,
  outDir: string,
  population: number | undefined,
  earlier: SeedLog | null,
  settings: string | undefined,
): Promise<WalkerRun> {
  const out = join(outDir, `seed-${seed}.json`);
  const recipe = settings === undefined ? ['--recipe', 'ours'] : ['--settings', settings];
  const from = earlier
    ? ['--resume', join(outDir, `seed-${seed}.checkpoint.json`)]
    : ['--task', 'walk', ...recipe, '--seed', String(seed)];
  const args = [
    join(ROOT, 'node_modules/tsx/dist/cli.mjs'),
    join(ROOT, 'src/cli/main.ts'),
    'train',
    ...from,
    '--workers',
    String(workers),
    '--generations',
    String(cap),
    '--until',
    'walker',
    '--json',
    '--out',
    out,
    ...(population !== undefined && !earlier ? ['--population', String(population)] : []),
  ];
  return new Promise((done, fail) => {
    const child = spawn(process.execPath, args, { cwd: ROOT, stdio: ['ignore', 'pipe', 'inherit'] });
    let stdout = '';
    child.stdout.setEncoding('utf8').on('data', (d: string) => (stdout += d));
    child.on('error', fail);
    child.on('close', (code) => {
      // 0: a walker; 3: the cap came first. Anything else is a failure of the bench, not a result.
      if (code !== 0 && code !== 3) return fail(new Error(`seed ${seed}: train exited with ${code}`));
      const resumedLog = earlier ? readSeedLog(join(outDir, `seed-${seed}.log.jsonl`)) : null;
      const s = JSON.parse(stdout.trim().split('\n').pop()!) as {
        passed: boolean;
        generations: number;
        evaluations: number;
        seconds: number;
        distance_15s: number | null;
        distance_60s: number | null;
      };
      done({
        seed,
        passed: s.passed,
        minutes: Number(((resumedLog?.seconds ?? s.seconds) / 60).toFixed(2)),
        generations: s.generations,
        evaluations: resumedLog?.evaluations ?? s.evaluations,
        distance_15s: s.distance_15s,
        distance_60s: s.distance_60s,
      });
    });
  });
}

async function main(): Promise<void> {
  const seeds = intFlag('seeds', values.seeds, 1);
  const first = intFlag('first-seed', values['first-seed'], 0);
  const workers = intFlag('workers', values.workers, 0);
  const cap = intFlag('max-generations', values['max-generations'], 1);
  const population =
    values['test-only-population'] === undefined
      ? undefined
      : intFlag('test-only-population', values['test-only-population'], 2);
  const outDir = resolve(ROOT, values['out-dir']);
  const settings = values.settings === undefined ? undefined : resolve(ROOT, values.settings);
  if (settings !== undefined && !existsSync(settings)) throw new Error(`--settings: no file '${values.settings}'`);
  mkdirSync(outDir, { recursive: true });
  const runs: WalkerRun[] = [];
  for (let seed = first; seed < first + seeds; seed++) {
    const checkpoint = join(outDir, `seed-${seed}.checkpoint.json`);
    const earlier =
      values.resume && existsSync(checkpoint) ? readSeedLog(join(outDir, `seed-${seed}.log.jsonl`)) : null;
    if (earlier) process.stderr.write(`seed ${seed}: resuming after generation ${earlier.generations - 1}\n`);
    const r =
      (earlier && finishedSeed(seed, earlier, cap)) ??
      (await trainSeed(seed, workers, cap, outDir, population, earlier, settings));
    runs.push(r);
    if (!values.json)
      process.stdout.write(
        `seed ${seed}: ${r.passed ? 'walker' : 'no walker'} after ${r.generations} generations, ${r.evaluations} evaluations, ` +
          `${r.minutes} min; 15 s ${r.distance_15s?.toFixed(2) ?? '–'}, 60 s ${r.distance_60s?.toFixed(2) ?? '–'}\n`,
      );
  }
  const result = { runs, passed: runs.filter((r) => r.passed).length, median_minutes: medianMinutes(runs) };
  if (values.json) process.stdout.write(`${JSON.stringify(result)}\n`);
  else process.stdout.write(`${result.passed}/${runs.length} passed; median ${result.median_minutes ?? '–'} min\n`);
}

main().catch((e: unknown) => {
  process.stderr.write(`bench:walker: ${(e as Error).message}\n`);
  process.exit(1);
});
