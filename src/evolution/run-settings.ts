/**
 * The settings of one evolution run: everything a worker needs to evaluate a genome, and
 * everything a checkpoint needs to go on. Plain JSON-able data; each part is validated by its
 * owner (task, NEAT, substrate, controller, spider) and every problem is reported at once.
 */
import { z } from 'zod';
import { Activation } from '../core/cppn/activation';
import { parseNetworkControllerSettings, type NetworkControllerSettings } from '../core/hyperneat/controller-settings';
import { THESIS_STANDER_SUBSTRATE, THESIS_SUBSTRATE, type Substrate } from '../core/hyperneat/substrate';
import { substrateSchema } from '../core/hyperneat/substrate-schema';
import { GenomeFileError } from '../core/genome-io/errors';
import { sensorSettingsSchema } from '../core/genome-io/genome-file-schema';
import type { GenomeFile, StoredSensorSettings } from '../core/genome-io/genome-file';
import { genomeFileFromJson } from './genome-files';
import { THESIS_NEAT_SETTINGS, THESIS_STANDER_NEAT_SETTINGS } from '../core/neat/presets';
import { validateNeatSettings, type NeatSettings } from '../core/neat/settings';
import type { GenomeInit } from '../core/neat/genome';
import { spiderOptionsSchema, type SpiderOptions } from '../sim/physics/options';
import { parseTaskSettings, type TaskName, type TaskSettings } from '../sim/tasks/registry';
import { formatIssues } from '../core/validation/issues';
import { parseSearchSettings, type SearchRunSettings } from './search-settings';
import { parseMethodSettings, type MethodRunSettings } from './method-settings';
import { parseSupgRunSettings, type SupgRunSettings } from './supg-run-settings';
import { bilateralProblems } from '../core/hyperneat/bilateral';
import { rebuildProblems } from '../core/hyperneat/genome-network';
import { supgGenomeInit } from '../core/hyperneat/supg-cppn';
import { SCRIPTED_NAMES, type ScriptedName } from '../controllers/scripted-controllers';

export const RUN_SETTINGS_VERSION = 1;

/**
 * Who drives during a lead-in segment: a scripted controller, the candidate itself ('self'), or
 * an evolved controller from its genome file.
 */
export type LeadInControllerSetting = ScriptedName | 'self' | { genomeFile: GenomeFile };
const SCRIPTED_LEAD_INS: readonly string[] = [...SCRIPTED_NAMES, 'self'];

/** Validates a lead-in controller: a scripted name, or { genomeFile } holding a whole genome file. */
const leadInControllerSchema = z.unknown().transform((v, ctx): LeadInControllerSetting => {
  if (typeof v === 'string' && SCRIPTED_LEAD_INS.includes(v)) return v as LeadInControllerSetting;
  const keys = v !== null && typeof v === 'object' && !Array.isArray(v) ? Object.keys(v) : null;
  if (keys?.length !== 1 || keys[0] !== 'genomeFile') {
    ctx.addIssue({
      code: 'custom',
      message: `expected ${SCRIPTED_LEAD_INS.map((n) => `'${n}'`).join(', ')} or { genomeFile: <a genome file object> }, got ${JSON.stringify(v)}`,
    });
    return z.NEVER;
  }
  try {
    return { genomeFile: genomeFileFromJson((v as { genomeFile: unknown }).genomeFile, 'genomeFile') };
  } catch (e) {
    const problems = e instanceof GenomeFileError ? e.problems : [(e as Error).message];
    for (const p of problems) {
      // A genome file problem reads 'path: message'; its path goes under genomeFile.
      const m = /^([^\s:()]+): ([\s\S]*)$/.exec(p);
      ctx.addIssue({ code: 'custom', message: m ? m[2]! : p, path: m ? ['genomeFile', m[1]!] : ['genomeFile'] });
    }
    return z.NEVER;
  }
});

const leadInSegmentSchema = z
  .strictObject({
    controller: leadInControllerSchema,
    /** The lead-in's length in each trial is drawn uniformly from [minSeconds, maxSeconds] (seeded). */
    minSeconds: z.number().min(0).max(60),
    maxSeconds: z.number().min(0).max(60),
  })
  .superRefine(
    (v, ctx) => {
      const { minSeconds: min, maxSeconds: max } = v as { minSeconds: unknown; maxSeconds: unknown };
      if (typeof min === 'number' && typeof max === 'number' && min > max)
        ctx.addIssue({ code: 'custom', message: `must be ≥ minSeconds (${min}), got ${max}`, path: ['maxSeconds'] });
    },
    // Also when another field failed, so that every problem is named at once.
    { when: () => true },
  );
export type LeadInSegmentSettings = z.output<typeof leadInSegmentSchema>;

/** One segment, or a sequence of up to four driven one after another (each drawn on its own stream). */
const leadInSequenceSchema = z.array(leadInSegmentSchema).min(1).max(4);
export type LeadInSettings = LeadInSegmentSettings | LeadInSegmentSettings[];
// Dispatched by shape rather than a z.union, so that each problem keeps its own message and path.
const leadInSchema = z.unknown().transform((v, ctx): LeadInSettings => {
  const r = Array.isArray(v) ? leadInSequenceSchema.safeParse(v) : leadInSegmentSchema.safeParse(v);
  if (r.success) return r.data;
  for (const issue of r.error.issues)
    ctx.addIssue({ code: 'custom', message: issue.message, path: issue.path as (string | number)[] });
  return z.NEVER;
});

const evaluationSchema = z
  .strictObject({
    /** Episodes per genome, each with its own seed; their fitness is aggregated. */
    trials: z.number().int().min(1).max(64).default(1),
    /** 'mean' rewards the typical episode, 'min' the worst one (robustness). */
    aggregate: z.enum(['mean', 'min']).default('mean'),
    /** Varied start poses (after the preparation): each joint offset by up to ±jointAngle rad. */
    perturbation: z
      .strictObject({ jointAngle: z.number().min(0).max(3), seconds: z.number().min(0).max(10) })
      .nullable()
      .default(null),
    /**
     * Switch robustness: before each trial's scored phase other controllers drive the spider
     * (after the perturbation, if any), and the candidate is scored from the state they leave.
     */
    leadIn: leadInSchema.nullable().default(null),
    /**
     * The first this many trials of each genome start without the lead-in, as a replay of its file
     * does (the walk bar's start), so that a genome is judged from both starts. Absent: 0 (files
     * without it keep their bytes).
     */
    trialsWithoutLeadIn: z.number().int().min(1).max(64).optional(),
  })
  .superRefine(
    (v, ctx) => {
      const { trials, trialsWithoutLeadIn: bare } = v as { trials: unknown; trialsWithoutLeadIn: unknown };
      if (typeof bare === 'number' && typeof trials === 'number' && bare > trials)
        ctx.addIssue({
          code: 'custom',
          message: `must be ≤ trials (${trials}), got ${bare}`,
          path: ['trialsWithoutLeadIn'],
        });
    },
    { when: () => true },
  );
export type EvaluationSettings = z.output<typeof evaluationSchema>;

/** `search` and `novelty` (search-settings.ts) are present only in a run that does not search on the objective. */
/** `method` and `esHyperneat` (method-settings.ts) are present only in an ES-HyperNEAT run. */
/** `supg` (supg-run-settings.ts) is present only in a run with SUPGs. */
export interface RunSettings extends SearchRunSettings, MethodRunSettings, SupgRunSettings {
  version: typeof RUN_SETTINGS_VERSION;
  /** The run seed: NEAT's generator and every evaluation seed derive from it. */
  seed: number;
  task: TaskSettings;
  neat: NeatSettings;
  substrate: Substrate;
  controller: NetworkControllerSettings;
  evaluation: EvaluationSettings;
  /** Sensor settings for every episode (src/sim/sensors.ts; empty = the thesis's, clock 2 rad/s). */
  sensors: StoredSensorSettings;
  /** Physics options for every episode (defaults when empty). */
  spider: SpiderOptions;
}

const KNOWN_KEYS = [
  'version',
  'seed',
  'task',
  'neat',
  'substrate',
  'controller',
  'evaluation',
  'sensors',
  'spider',
  'search',
  'method',
  'esHyperneat',
  'novelty',
  'supg',
] as const;

/** Validates run settings; throws one error that lists every problem by path. */
export function parseRunSettings(input: unknown): RunSettings {
  const problems: string[] = [];
  if (typeof input !== 'object' || input === null || Array.isArray(input))
    throw new Error('run settings: expected an object');
  const raw = input as Record<string, unknown>;
  for (const key of Object.keys(raw))
    if (!(KNOWN_KEYS as readonly string[]).includes(key)) problems.push(`${key}: unknown setting`);
  if (raw.version !== RUN_SETTINGS_VERSION)
    problems.push(`version: expected ${RUN_SETTINGS_VERSION}, got ${JSON.stringify(raw.version)}`);
  if (typeof raw.seed !== 'number' || !Number.isSafeInteger(raw.seed) || raw.seed < 0)
    problems.push('seed: expected a non-negative integer');

  const task = parseTaskSettings(raw.task, 'task');
  if (!task.ok) problems.push(...task.problems);
  const neat = validateNeatSettings(raw.neat);
  if (!neat.ok) problems.push(...neat.problems.map((p) => `neat.${p}`));
  const substrate = substrateSchema.safeParse(raw.substrate);
  if (!substrate.success) problems.push(...formatIssues(substrate.error, 'substrate'));
  let controller: NetworkControllerSettings | null = null;
  try {
    controller = parseNetworkControllerSettings(raw.controller ?? {});
  } catch (e) {
    problems.push(`controller: ${(e as Error).message}`);
  }
  const evaluation = evaluationSchema.safeParse(raw.evaluation ?? {});
  if (!evaluation.success) problems.push(...formatIssues(evaluation.error, 'evaluation'));
  const sensors = sensorSettingsSchema.safeParse(raw.sensors ?? {});
  if (!sensors.success) problems.push(...formatIssues(sensors.error, 'sensors'));
  const method = parseMethodSettings(raw);
  problems.push(...method.problems);
  const spider = spiderOptionsSchema.safeParse(raw.spider ?? {});
  if (!spider.success) problems.push(...formatIssues(spider.error, 'spider'));
  const search = parseSearchSettings(raw);
  problems.push(...search.problems);
  const supg = parseSupgRunSettings(raw);
  problems.push(...supg.problems);
  problems.push(...rebuildProblems({ ...method.settings, ...supg.settings }));
  if (substrate.success && controller && sensors.success)
    problems.push(
      ...bilateralProblems({
        substrate: substrate.data,
        controller,
        sensors: sensors.data,
        ...method.settings,
        ...supg.settings,
      }),
    );

  if (
    problems.length > 0 ||
    !substrate.success ||
    !task.ok ||
    !neat.ok ||
    !controller ||
    !evaluation.success ||
    !sensors.success ||
    !spider.success
  ) {
    throw new Error(`invalid run settings:\n  ${problems.join('\n  ')}`);
  }
  return {
    version: RUN_SETTINGS_VERSION,
    seed: raw.seed as number,
    task: task.settings,
    neat: neat.settings,
    substrate: raw.substrate as Substrate,
    controller,
    ...method.settings,
    evaluation: evaluation.data,
    sensors: sensors.data,
    spider: (raw.spider ?? {}) as SpiderOptions,
    ...search.settings,
    ...supg.settings,
  };
}

/**
 * CPPN inputs [x1, y1, z1, x2, y2, z2] + bias; outputs: link expression, weight. With SUPGs the
 * time input before the bias and the SUPG output (docs/supg.md).
 */
export function cppnGenomeInit(substrate: Substrate, spec: SupgRunSettings = {}): GenomeInit {
  const dims = substrate.inputs[0]?.length ?? 3;
  const init = {
    numInputs: dims * 2 + 1,
    numOutputs: 2,
    outputActivation: Activation.SignedSine,
    hiddenActivation: Activation.SignedGauss,
  };
  return spec.supg ? supgGenomeInit(init) : init;
}

export interface RunSettingsOverrides {
  seed?: number;
  populationSize?: number;
  task?: Record<string, unknown>;
  neat?: Partial<NeatSettings>;
  controller?: Partial<NetworkControllerSettings>;
  evaluation?: Partial<EvaluationSettings>;
  sensors?: StoredSensorSettings;
  /** 'hyperneat' (default) or 'es-hyperneat', and ES-HyperNEAT's settings (method-settings.ts). */
  method?: string;
  esHyperneat?: Record<string, unknown>;
  /** Fields of the task's thesis substrate to replace (e.g. a smaller maxWeight). */
  substrate?: Partial<Substrate>;
  spider?: SpiderOptions;
  /** 'objective' (default), 'novelty' or 'novelty+objective', and the novelty settings (search-settings.ts). */
  search?: string;
  novelty?: Record<string, unknown>;
  /** SUPGs: true (the defaults) or SUPG settings (supg-run-settings.ts); absent or false: none. */
  supg?: boolean | Record<string, unknown>;
}

const OVERRIDE_KEYS = [
  'seed',
  'populationSize',
  'task',
  'neat',
  'controller',
  'evaluation',
  'sensors',
  'method',
  'esHyperneat',
  'substrate',
  'spider',
  'search',
  'novelty',
  'supg',
] as const satisfies readonly (keyof RunSettingsOverrides)[];
// Every override has its key above (a compile error names one that is missing).
const everyOverrideKeyListed: Exclude<keyof RunSettingsOverrides, (typeof OVERRIDE_KEYS)[number]> extends never
  ? true
  : never = true;
void everyOverrideKeyListed;

/**
 * The thesis's setup for a task (its champion's substrate and NEAT settings), with overrides. An
 * override key it does not know (a settings file's typo) is refused by name rather than dropped.
 */
export function defaultRunSettings(task: TaskName, o: RunSettingsOverrides = {}): RunSettings {
  const unknown = Object.keys(o).filter((k) => !(OVERRIDE_KEYS as readonly string[]).includes(k));
  if (unknown.length > 0)
    throw new Error(
      `unknown setting${unknown.length > 1 ? 's' : ''} ${unknown.map((k) => `'${k}'`).join(', ')}; known: ${OVERRIDE_KEYS.join(', ')}`,
    );
  const stand = task === 'stand';
  const neat = { ...(stand ? THESIS_STANDER_NEAT_SETTINGS : THESIS_NEAT_SETTINGS), ...o.neat };
  if (o.populationSize !== undefined) neat.populationSize = o.populationSize;
  return parseRunSettings({
    version: RUN_SETTINGS_VERSION,
    seed: o.seed ?? 1,
    task: { ...o.task, task },
    neat,
    substrate: { ...(stand ? THESIS_STANDER_SUBSTRATE : THESIS_SUBSTRATE), ...o.substrate },
    controller: { activationsPerStep: stand ? 4 : 8, recurrentState: 'flush', ...o.controller },
    ...(o.method !== undefined ? { method: o.method } : {}),
    ...(o.esHyperneat !== undefined ? { esHyperneat: o.esHyperneat } : {}),
    evaluation: { ...o.evaluation },
    sensors: { ...o.sensors },
    spider: { ...o.spider },
    ...(o.search !== undefined ? { search: o.search } : {}),
    ...(o.novelty !== undefined ? { novelty: o.novelty } : {}),
    ...(o.supg !== undefined ? { supg: o.supg } : {}),
  });
}
