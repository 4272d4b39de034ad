/**
 * `npm run cli -- train --task stand|walk --out FILE [options]`: evolves a controller headless
 * over a pool of worker threads. Writes, after every generation and atomically, the champion so
 * far (FILE), a checkpoint (FILE with .checkpoint.json) and the run log (FILE with .log.jsonl,
 * one JSON line per generation). Ctrl-C stops cleanly: the last finished generation is saved.
 */
import { existsSync, readFileSync } from 'node:fs';
import { dirname, resolve } from 'node:path';
import type { BatchEvaluator } from '../../evolution/batch-evaluator';
import { restoreCheckpoint } from '../../evolution/checkpoint';
import * as genomeHandler from '../../evolution/evaluate-genome';
import type { GenomeEvaluation, GenomeJob } from '../../evolution/evaluate-genome';
import { EvolutionRun, evolve, type GenomeEvaluator, type StageOverrides } from '../../evolution/evolution-run';
import { parseGenomeFile } from '../../evolution/genome-files';
import { createNodeWorkerPool, defaultNodePoolSize } from '../../evolution/node-worker-endpoint';
import { SerialEvaluator } from '../../evolution/serial-evaluator';
import { inlineLeadInFiles } from '../../evolution/lead-in-files';
import { RECIPES, isRecipe, recipeOverrides, recipeStages } from '../../evolution/recipes';
import { defaultRunSettings, type RunSettings, type RunSettingsOverrides } from '../../evolution/run-settings';
import { StageEvaluator } from '../../evolution/stage-evaluator';
import { STAGE_OVERRIDE_KEYS, parseStagePlan, type StagePlan } from '../../evolution/stages';
import type { WalkerBar } from '../../evolution/walker-bar';
import { TASK_NAMES, type TaskName } from '../../sim/tasks/registry';
import { intArg, numberArg, parseCommandArgs, runCommand, UsageError } from '../args';
import {
  ProgressReporter,
  RunLogReporter,
  SaveReporter,
  StageReporter,
  TRAIN_SOURCE,
  resumedLogText,
} from '../train-reporters';
import { writeFileAtomic } from '../atomic-file';
import {
  UNTIL_USAGE,
  WalkerFileReporter,
  describeBar,
  untilWalkerBar,
  walkerGoal,
  walkerLogExtra,
  walkerSummary,
} from '../until-walker';
import { QUEUE_USAGE, openQueueEvaluator } from '../queue-evaluator-option';
import { METHOD_SEARCH_USAGE, methodSearchOverrides } from '../method-search-option';

const USAGE = `usage: npm run cli -- train --task stand|walk --out FILE [--population N] [--generations G]
         [--seed S] [--workers W] [--seconds T] [--trials K] [--settings FILE | --recipe ours|thesis]
         [--resume CHECKPOINT] [--queue URL] [--until walker] [--json]
         [--method hyperneat|es-hyperneat] [--search objective|novelty|novelty+objective] [--supg]
  --generations G  total generations to evaluate (a resumed run goes on up to G)
  --workers W      worker threads (default: one per core); 0 evaluates in this thread
  --settings FILE  JSON overrides: { task, neat, controller, evaluation, spider, stages }; a lead-in's
                   "genomeFile" may be a path (relative to FILE), read in as the run's data; "stages"
                   lists training stages the run moves through by itself (docs/training.md)
  --recipe R       named overrides instead of --settings: ours (src/evolution/recipes/walk-curriculum.settings.json,
                   stand-rest-switch.settings.json) or thesis (none; also the default)
  --resume FILE    go on from a checkpoint (its settings are used; --task, if given, must match)
  --next-stage FILE  with --resume: go on under new { task, evaluation, controller, neat } overrides (a
                   curriculum stage, e.g. longer episodes); the champion so far is forgotten, the rest carries on;
                   with "stages", the run moves through them from here by their rules
${METHOD_SEARCH_USAGE}
${QUEUE_USAGE}
${UNTIL_USAGE}`;

const OPTIONS = {
  task: { type: 'string' },
  out: { type: 'string' },
  population: { type: 'string' },
  generations: { type: 'string' },
  seed: { type: 'string' },
  workers: { type: 'string' },
  seconds: { type: 'string' },
  trials: { type: 'string' },
  settings: { type: 'string' },
  recipe: { type: 'string' },
  resume: { type: 'string' },
  'next-stage': { type: 'string' },
  'time-limit': { type: 'string' },
  queue: { type: 'string' },
  until: { type: 'string' },
  method: { type: 'string' },
  search: { type: 'string' },
  supg: { type: 'boolean' },
  json: { type: 'boolean' },
  // For tests only (src/cli/until-walker.ts): other numbers for the walk bar.
  'test-only-walker-bar': { type: 'string' },
  help: { type: 'boolean', short: 'h' },
} as const;

/** Paths of the files a run writes beside its champion. */
export function runFiles(out: string): { champion: string; checkpoint: string; log: string } {
  const base = out.endsWith('.json') ? out.slice(0, -5) : out;
  return { champion: out, checkpoint: `${base}.checkpoint.json`, log: `${base}.log.jsonl` };
}

/** The overrides of --settings FILE or --recipe NAME (they are alternatives) and their stages, or none. */
function readRecipe(
  task: TaskName,
  path: string | undefined,
  recipe: string | undefined,
): { overrides: RunSettingsOverrides; stages: StagePlan | null } {
  if (recipe !== undefined) {
    if (path !== undefined) throw new UsageError('--settings and --recipe are alternatives: give one of them');
    if (!isRecipe(recipe))
      throw new UsageError(`--recipe: unknown recipe '${recipe}'; known recipes: ${RECIPES.join(', ')}`);
    return { overrides: recipeOverrides(task, recipe), stages: recipeStages(task, recipe) };
  }
  if (path === undefined) return { overrides: {}, stages: null };
  const { stages, ...overrides } = readOverrides(path, '--settings') as RunSettingsOverrides & { stages?: unknown };
  if (stages === undefined) return { overrides, stages: null };
  try {
    return { overrides, stages: parseStagePlan(stages) };
  } catch (e) {
    throw new UsageError(`--settings ${path}: ${(e as Error).message}`);
  }
}

/** The run's settings; what they refuse (an unknown key, a value out of range) is a usage error naming the file. */
function settingsOf(task: TaskName, path: string | undefined, overrides: RunSettingsOverrides): RunSettings {
  try {
    return defaultRunSettings(task, overrides);
  } catch (e) {
    throw new UsageError(`${path !== undefined ? `--settings ${path}: ` : ''}${(e as Error).message}`);
  }
}

/** A settings file's overrides, its lead-in genome files read in. */
function readOverrides(path: string, flag: string): RunSettingsOverrides {
  let json: unknown;
  try {
    json = JSON.parse(readFileSync(path, 'utf8'));
  } catch (e) {
    throw new UsageError(`${flag} ${path}: ${(e as Error).message}`);
  }
  if (typeof json !== 'object' || json === null || Array.isArray(json))
    throw new UsageError(`${flag} ${path}: expected a JSON object`);
  inlineLeadInFiles(json as Record<string, unknown>, (genomeFile, field) =>
    readLeadInGenomeFile(genomeFile, `${flag} ${path}: ${field}`, path),
  );
  return json as RunSettingsOverrides;
}

/** --next-stage FILE: a resumed run under new task/evaluation/controller/neat overrides, all checked here. */
function nextStage(run: EvolutionRun, path: string): EvolutionRun {
  // A staged run moves on by its own rules; once in its last stage it may go on by hand (leaving its plan).
  if (run.stage && run.stage.index < run.stage.plan.length - 1)
    throw new UsageError(
      `--next-stage: this run moves through its recipe's ${run.stage.plan.length} stages by itself (it is in '${run.stage.plan[run.stage.index]!.name}'; --next-stage can follow the last)`,
    );
  const { stages, ...o } = readOverrides(path, '--next-stage') as Record<string, unknown>;
  const allowed: readonly string[] = STAGE_OVERRIDE_KEYS;
  const extra = Object.keys(o).filter((k) => !allowed.includes(k));
  if (extra.length > 0) {
    const quoted = allowed.map((k) => `'${k}'`);
    throw new UsageError(
      `--next-stage ${path}: a stage may change only ${quoted.slice(0, -1).join(', ')} and ${quoted.at(-1)} (and list 'stages' to move through from there), not ${extra.map((k) => `'${k}'`).join(', ')}`,
    );
  }
  try {
    const next = run.nextStage(o as StageOverrides);
    // A curriculum from here: its first stage is these settings, its later ones move on by their rules.
    if (stages !== undefined)
      next.staged({ plan: parseStagePlan(stages, 'stages'), index: 0, enteredAt: next.generation });
    return next;
  } catch (e) {
    throw new UsageError(`--next-stage ${path}: ${(e as Error).message}`);
  }
}

/**
 * A lead-in's genome file given as a path (relative to the settings file) is read in, so that
 * workers and checkpoints carry the lead-in as data (a resumed run needs no other file).
 */
function readLeadInGenomeFile(genomeFile: string, field: string, settingsPath: string): unknown {
  const file = resolve(dirname(settingsPath), genomeFile);
  if (!existsSync(file)) throw new UsageError(`${field}: no such file '${file}'`);
  try {
    return JSON.parse(JSON.stringify(parseGenomeFile(readFileSync(file, 'utf8'), file)));
  } catch (e) {
    throw new UsageError(`${field}: ${(e as Error).message}`);
  }
}

/** Everything is checked here, before any work starts. */
function prepare(values: Record<string, string | boolean | undefined>): {
  run: EvolutionRun;
  until: number;
  workers: number;
  out: string;
  timeLimitS: number;
  bar: WalkerBar | null;
} {
  if (typeof values.out !== 'string') throw new UsageError(`--out FILE is required\n${USAGE}`);
  const task = values.task;
  if (task !== undefined && !(TASK_NAMES as readonly unknown[]).includes(task)) {
    throw new UsageError(`--task: unknown task '${String(task)}'; known tasks: ${TASK_NAMES.join(', ')}`);
  }
  const workers = intArg('workers', values.workers, defaultNodePoolSize(), 0, 256);
  const timeLimitS = numberArg('time-limit', values['time-limit'], 600, 1);
  let run: EvolutionRun;
  if (typeof values.resume === 'string') {
    for (const flag of [
      'population',
      'seed',
      'seconds',
      'trials',
      'settings',
      'recipe',
      'method',
      'search',
      'supg',
    ] as const) {
      if (values[flag] !== undefined)
        throw new UsageError(`--${flag} cannot change a resumed run (its checkpoint holds the settings)`);
    }
    if (!existsSync(values.resume)) throw new UsageError(`--resume: no such file '${values.resume}'`);
    run = restoreCheckpoint(readFileSync(values.resume, 'utf8'), values.resume);
    if (task !== undefined && run.settings.task.task !== task) {
      throw new UsageError(`--resume: the checkpoint is a '${run.settings.task.task}' run, not '${task}'`);
    }
    if (typeof values['next-stage'] === 'string') run = nextStage(run, values['next-stage']);
  } else {
    if (values['next-stage'] !== undefined)
      throw new UsageError('--next-stage goes with --resume (it continues a run)');
    if (task === undefined) throw new UsageError(`--task is required\n${USAGE}`);
    const { overrides: o, stages } = readRecipe(
      task as TaskName,
      values.settings as string | undefined,
      values.recipe as string | undefined,
    );
    const seconds = values.seconds === undefined ? undefined : numberArg('seconds', values.seconds, 0, 0.1, 3600);
    const settings: RunSettings = settingsOf(task as TaskName, values.settings as string | undefined, {
      ...o,
      ...methodSearchOverrides(values, o),
      seed: intArg('seed', values.seed, o.seed ?? 1, 0),
      populationSize: intArg(
        'population',
        values.population,
        o.populationSize ?? o.neat?.populationSize ?? 150,
        2,
        100_000,
      ),
      task: { ...o.task, ...(seconds !== undefined ? { seconds } : {}) },
      evaluation: {
        ...o.evaluation,
        ...(values.trials !== undefined ? { trials: intArg('trials', values.trials, 1, 1, 64) } : {}),
      },
    });
    run = EvolutionRun.create(settings);
    if (stages) {
      try {
        run.staged({ plan: stages, index: 0, enteredAt: 0 });
      } catch (e) {
        throw new UsageError(`stages: ${(e as Error).message}`);
      }
    }
  }
  const until = intArg('generations', values.generations, 100, 1);
  if (until <= run.generation)
    throw new UsageError(`--generations ${until}: the run has already evaluated ${run.generation} generations`);
  const bar = untilWalkerBar(values.until, values['test-only-walker-bar'], run.settings.task.task);
  return { run, until, workers, out: values.out, timeLimitS, bar };
}

/** The run's evaluator; a staged run's is made again for each stage's settings (its workers get them as context). */
async function makeEvaluator(
  run: EvolutionRun,
  workers: number,
  timeLimitS: number,
  queue: string | undefined,
  out: string,
): Promise<BatchEvaluator<GenomeJob, GenomeEvaluation>> {
  const make = (settings: RunSettings): GenomeEvaluator | Promise<GenomeEvaluator> => {
    if (queue !== undefined) return openQueueEvaluator(queue, run, out, timeLimitS);
    if (workers === 0) return SerialEvaluator.forHandler(genomeHandler, settings as unknown);
    return createNodeWorkerPool<GenomeJob, GenomeEvaluation, RunSettings>({
      handler: 'genome',
      context: settings,
      size: workers,
      timeLimitMs: timeLimitS * 1000,
    });
  };
  return run.stage ? StageEvaluator.open(() => run.settings, make) : make(run.settings);
}

export async function run(argv: string[]): Promise<number> {
  return runCommand('train', async () => {
    const { values } = parseCommandArgs(argv, OPTIONS, USAGE);
    if (values.help) {
      process.stdout.write(`${USAGE}\n`);
      return 0;
    }
    if (values.queue !== undefined && values.workers !== undefined)
      throw new UsageError('--queue and --workers are alternatives (a queue worker sets its own --concurrency)');
    const { run, until, workers, out, timeLimitS, bar } = prepare(values);
    const started = performance.now();
    const files = runFiles(out);
    // The log always mirrors the run's history (a resumed run keeps the lines that match it).
    const existingLog = run.generation > 0 && existsSync(files.log) ? readFileSync(files.log, 'utf8') : null;
    writeFileAtomic(files.log, resumedLogText(run.history, existingLog));
    const progress = new ProgressReporter(until, run.generation);
    const goal = bar ? walkerGoal(run, bar, TRAIN_SOURCE) : null;
    const walkerFile = goal ? new WalkerFileReporter(goal, files.champion) : null;
    // A resumed run whose champion so far already passes is done before it starts.
    const resumedWalker = goal && run.generation > 0 ? await goal.judgeChampion(run) : null;
    if (resumedWalker) {
      process.stderr.write(
        `  walk bar, the champion so far (generation ${resumedWalker.generation}): ${describeBar(resumedWalker.result)}\n`,
      );
      if (resumedWalker.result.passed) walkerFile!.write(resumedWalker);
    }
    const evaluator = await makeEvaluator(run, workers, timeLimitS, values.queue as string | undefined, out);
    const abort = new AbortController();
    const onSigint = (): void => {
      if (abort.signal.aborted) process.exit(130);
      process.stderr.write('\nstopping: the last finished generation is saved (Ctrl-C again to quit now)\n');
      abort.abort(new Error('interrupted'));
    };
    process.on('SIGINT', onSigint);
    try {
      await evolve(run, evaluator, {
        untilGeneration: until,
        // The goal judges before the log is written (its figures go in the line) and the walker
        // replaces the champion file after the save.
        reporters: [
          progress,
          ...(goal ? [goal] : []),
          new RunLogReporter(files.log, goal ? walkerLogExtra(goal) : undefined),
          new SaveReporter(files.champion, files.checkpoint),
          ...(walkerFile ? [walkerFile] : []),
          new StageReporter(),
        ],
        signal: abort.signal,
        ...(goal ? { stop: () => goal.passed } : {}),
      });
    } catch (err) {
      if (!abort.signal.aborted) throw err;
    } finally {
      progress.stop();
      process.off('SIGINT', onSigint);
      await evaluator.close();
    }
    const champion = run.champion();
    const where = `champion ${files.champion}, checkpoint ${files.checkpoint}, log ${files.log}`;
    const seconds = (performance.now() - started) / 1000;
    if (goal && values.json) process.stdout.write(`${JSON.stringify(walkerSummary(goal, run, seconds))}\n`);
    if (abort.signal.aborted) {
      process.stderr.write(`stopped after ${run.generation} generations; ${where}\n`);
      return 130;
    }
    if (goal) {
      const w = goal.walker;
      process.stderr.write(
        w
          ? `walker: generation ${w.generation}'s champion ${describeBar(w.result)}, after ${run.generation} generations, ` +
              `${goal.evaluations} evaluations and ${(seconds / 60).toFixed(1)} min wall time; walker ${files.champion}, checkpoint ${files.checkpoint}, log ${files.log}\n`
          : `no walker in ${run.generation} generations (${(seconds / 60).toFixed(1)} min); ${where}\n`,
      );
      return w ? 0 : 3;
    }
    process.stderr.write(
      `done: ${run.generation} generations, best fitness ${champion?.fitness ?? 'none'} (generation ${champion?.generation ?? '-'}); ${where}\n`,
    );
    return 0;
  });
}
