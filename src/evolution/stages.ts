/**
 * Staged runs: a recipe may list training stages (a curriculum) and, for each but the last, the
 * rule that ends it. The run starts in the first stage on the recipe's own settings; when a
 * stage's rule holds after a generation, the run moves on by itself: the next stage's task,
 * evaluation, controller and NEAT overrides apply (as `cli train --next-stage` applies a file's) and
 * the champion so far is forgotten. Rules read only the run's own log lines, so moving on is as
 * reproducible as the run, and a resumed run decides exactly as the uninterrupted one.
 */
import { z } from 'zod';
import { formatIssues } from '../core/validation/issues';
import { parseRunSettings, type RunSettings } from './run-settings';

/** When a stage ends: after a generation for which every given condition holds. */
const ruleSchema = z
  .strictObject({
    /** The generation champion's scored distance along +z (its first trial's summary) is at least this. */
    championDistance: z.number().finite().optional(),
    /** The generation's best fitness is at least this. */
    bestFitness: z.number().finite().optional(),
    /** The conditions above held in this many generations in a row (default 1). */
    holdFor: z.number().int().min(1).max(1000).optional(),
    /** And the stage has run at least this many generations (default 1). */
    minGenerations: z.number().int().min(1).max(100_000).optional(),
    /** Ends the stage after this many generations whatever the conditions say. */
    maxGenerations: z.number().int().min(1).max(100_000).optional(),
  })
  .superRefine((r, ctx) => {
    if (r.championDistance === undefined && r.bestFitness === undefined && r.maxGenerations === undefined)
      ctx.addIssue({ code: 'custom', message: 'give championDistance, bestFitness or maxGenerations' });
    if (r.minGenerations !== undefined && r.maxGenerations !== undefined && r.minGenerations > r.maxGenerations)
      ctx.addIssue({ code: 'custom', message: 'minGenerations exceeds maxGenerations', path: ['minGenerations'] });
  });
export type StageRule = z.output<typeof ruleSchema>;

/**
 * When the first stage starts the search over: after `afterGenerations` generations (since the
 * run or the last restart) in which no champion went `unlessChampionDistance` along +z. A seed
 * whose first generations found nothing that walks rarely finds it later (a population of slow
 * shufflers); a fresh one from the same generator often does.
 */
const restartSchema = z.strictObject({
  afterGenerations: z.number().int().min(1).max(100_000),
  unlessChampionDistance: z.number().finite(),
});
export type RestartRule = z.output<typeof restartSchema>;

const overridesSchema = z.record(z.string(), z.unknown());

/** The parts of the run settings a stage (or a `--next-stage` file) may change. */
export const STAGE_OVERRIDE_KEYS = ['task', 'evaluation', 'controller', 'neat'] as const;

const stageSchema = z.strictObject({
  /** Shown in logs and in the page ("walk-30", "robust"). */
  name: z.string().min(1).max(40),
  /** What the stage changes when the run enters it, as a --next-stage file (the first stage changes nothing). */
  task: overridesSchema.optional(),
  evaluation: overridesSchema.optional(),
  controller: overridesSchema.optional(),
  /** NEAT's breeding settings from the stage on (not populationSize), e.g. allowClones. */
  neat: overridesSchema.optional(),
  /** When the stage ends; the last stage has none (it runs until the run stops). */
  until: ruleSchema.optional(),
  /** First stage only: when to start the search over with a fresh population. */
  restart: restartSchema.optional(),
});
export type Stage = z.output<typeof stageSchema>;

export const stagePlanSchema = z
  .array(stageSchema)
  .min(1)
  .max(16)
  .superRefine((plan, ctx) => {
    const last = plan.length - 1;
    plan.forEach((s, i) => {
      if (i < last && !s.until) ctx.addIssue({ code: 'custom', message: 'needs an until rule', path: [i, 'until'] });
      if (i === last && s.until)
        ctx.addIssue({ code: 'custom', message: 'the last stage has no until rule', path: [i, 'until'] });
      if (i > 0 && s.restart)
        ctx.addIssue({ code: 'custom', message: 'only the first stage may restart the search', path: [i, 'restart'] });
      if (i === 0)
        for (const key of STAGE_OVERRIDE_KEYS)
          if (s[key])
            ctx.addIssue({
              code: 'custom',
              message: "the first stage runs on the recipe's own settings (put them there)",
              path: [0, key],
            });
    });
    const names = plan.map((s) => s.name);
    names.forEach((n, i) => {
      if (names.indexOf(n) !== i) ctx.addIssue({ code: 'custom', message: `repeats '${n}'`, path: [i, 'name'] });
    });
  });
export type StagePlan = z.output<typeof stagePlanSchema>;

/** Validates a stage plan; throws one error naming every problem by path. */
export function parseStagePlan(input: unknown, prefix = 'stages'): StagePlan {
  const r = stagePlanSchema.safeParse(input);
  if (!r.success) throw new Error(`invalid stages:\n  ${formatIssues(r.error, prefix).join('\n  ')}`);
  return r.data;
}

/** Where a staged run is: its plan, the stage it is in and the generation that stage began with. */
export interface StageState {
  plan: StagePlan;
  index: number;
  enteredAt: number;
}

const stateSchema = z.strictObject({
  plan: z.unknown(),
  index: z.number().int().min(0),
  enteredAt: z.number().int().min(0),
});

/** Validates a checkpoint's stage state against the generation the run is at. */
export function parseStageState(input: unknown, generation: number, prefix = 'stages'): StageState {
  const r = stateSchema.safeParse(input);
  if (!r.success) throw new Error(`invalid stage state:\n  ${formatIssues(r.error, prefix).join('\n  ')}`);
  const plan = parseStagePlan(r.data.plan, `${prefix}.plan`);
  if (r.data.index >= plan.length)
    throw new Error(`${prefix}.index: ${r.data.index} is past the plan's ${plan.length} stages`);
  if (r.data.enteredAt > generation)
    throw new Error(`${prefix}.enteredAt: generation ${r.data.enteredAt} is after the run's ${generation}`);
  return { plan, index: r.data.index, enteredAt: r.data.enteredAt };
}

/** What a stage rule reads of a generation's log line. */
export interface StageEvidence {
  best: number;
  bestSummary: { distance_z: number } | null;
}

/** The generation champion's scored distance along +z, as the rules read it (−∞ without a summary). */
const championDistance = (r: StageEvidence): number => r.bestSummary?.distance_z ?? -Infinity;

/**
 * Whether `rule` ends the stage after the last of `records` (the stage's generations so far, in
 * order): the reason, for the log, or null to stay.
 */
export function stageEnds(rule: StageRule, records: readonly StageEvidence[]): string | null {
  const n = records.length;
  if (n === 0) return null;
  if (rule.maxGenerations !== undefined && n >= rule.maxGenerations) return `${n} generations in the stage`;
  if (rule.championDistance === undefined && rule.bestFitness === undefined) return null;
  if (n < (rule.minGenerations ?? 1)) return null;
  const hold = rule.holdFor ?? 1;
  if (n < hold) return null;
  const holds = (r: StageEvidence): boolean =>
    (rule.championDistance === undefined || championDistance(r) >= rule.championDistance) &&
    (rule.bestFitness === undefined || r.best >= rule.bestFitness);
  if (!records.slice(n - hold).every(holds)) return null;
  const what = [
    rule.championDistance !== undefined ? `champion distance ≥ ${rule.championDistance}` : null,
    rule.bestFitness !== undefined ? `best fitness ≥ ${rule.bestFitness}` : null,
  ]
    .filter((s) => s !== null)
    .join(' and ');
  return hold > 1 ? `${what} in ${hold} generations in a row` : what;
}

/**
 * Whether `rule` starts the search over after the last of `records` (the generations since the
 * stage began or last restarted): the reason, for the log, or null to go on.
 */
export function restartDue(rule: RestartRule, records: readonly StageEvidence[]): string | null {
  if (records.length < rule.afterGenerations) return null;
  if (records.some((r) => championDistance(r) >= rule.unlessChampionDistance)) return null;
  return `no champion went ${rule.unlessChampionDistance} in ${records.length} generations`;
}

/** A stage's overrides, in the form EvolutionRun.nextStage takes. */
export function stageOverrides(stage: Stage): StageOverrides {
  return {
    ...(stage.task ? { task: stage.task } : {}),
    ...(stage.evaluation ? { evaluation: stage.evaluation } : {}),
    ...(stage.controller ? { controller: stage.controller } : {}),
    ...(stage.neat ? { neat: stage.neat } : {}),
  };
}

/** What a training stage may change: the task, the evaluation, the controller, NEAT's breeding (not the substrate). */
export interface StageOverrides {
  task?: Record<string, unknown>;
  evaluation?: Record<string, unknown>;
  controller?: Record<string, unknown>;
  /** NEAT settings other than populationSize (the population goes on as it is). */
  neat?: Record<string, unknown>;
}

/** Run settings under a stage's overrides (each part merged key by key), validated; the task must stay. */
export function applyStageOverrides(settings: RunSettings, overrides: StageOverrides): RunSettings {
  const task = { ...settings.task, ...overrides.task };
  if (task.task !== settings.task.task)
    throw new Error(`a stage cannot change the task ('${settings.task.task}' to '${String(task.task)}')`);
  const neat = { ...settings.neat, ...overrides.neat };
  if (neat.populationSize !== settings.neat.populationSize)
    throw new Error(`a stage cannot change neat.populationSize (${settings.neat.populationSize})`);
  return parseRunSettings({
    ...settings,
    task,
    neat,
    evaluation: { ...settings.evaluation, ...overrides.evaluation },
    controller: { ...settings.controller, ...overrides.controller },
  });
}

/** Checks that every stage after `from` applies to the settings (so a run never fails on moving on). */
export function checkStagesApply(settings: RunSettings, plan: StagePlan, from: number): void {
  let s = settings;
  for (let i = from + 1; i < plan.length; i++) {
    try {
      s = applyStageOverrides(s, stageOverrides(plan[i]!));
    } catch (e) {
      throw new Error(`stage ${i} '${plan[i]!.name}': ${(e as Error).message}`);
    }
  }
}
