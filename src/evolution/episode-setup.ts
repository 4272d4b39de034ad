/**
 * The one place that turns run settings into an episode: its task settings, seed and options
 * (physics, sensors, start-pose perturbation, lead-in). The evaluator, the headless replay and the
 * app's champion replay all build their episodes here, so a replay runs exactly the episode a
 * genome was scored on. A run's trial seed derives from (run seed, generation, genome id, trial);
 * a genome replayed alone may name its seed instead.
 */
import { decoderFor } from '../core/hyperneat/network-decoder';
import { evaluationSeed } from '../core/rng/rng';
import { SELF, type EpisodeOptions, type LeadIn, type LeadInOptions } from '../sim/episode';
import { decodedController } from '../controllers/genome-controller';
import { resolveSpiderOptions } from '../sim/physics/options';
import type { TaskSettings } from '../sim/tasks/registry';
import { SCRIPTED_CONTROLLERS } from '../controllers/scripted-controllers';
import type { LeadInSegmentSettings, LeadInSettings, RunSettings } from './run-settings';

/** The part of the run settings that shapes an episode (a genome file alone supplies some of it). */
export interface EpisodeSettings {
  seed: number;
  task: TaskSettings;
  sensors: RunSettings['sensors'];
  spider: RunSettings['spider'];
  evaluation: Pick<RunSettings['evaluation'], 'perturbation' | 'leadIn' | 'trialsWithoutLeadIn'>;
}

/** Episode settings with the lead-in made once (a genome file's network decoded), for many episodes. */
export interface PreparedEpisodes {
  readonly settings: EpisodeSettings;
  readonly leadIn: LeadIn | null;
}

export function prepareEpisodes(settings: EpisodeSettings): PreparedEpisodes {
  const lead = settings.evaluation.leadIn;
  return { settings, leadIn: lead ? leadInOptions(lead, resolveSpiderOptions(settings.spider).controlDt) : null };
}

/** Which episode: trial `trial` of a genome evaluated in `job.generation`, or an explicit seed. */
export type EpisodeAt =
  | { readonly job: { readonly id: number; readonly generation: number }; readonly trial: number }
  | { readonly seed: number };

export interface EpisodeSetup {
  readonly task: TaskSettings;
  readonly seed: number;
  readonly options: EpisodeOptions;
}

export function episodeSetup(prep: PreparedEpisodes, at: EpisodeAt): EpisodeSetup {
  const s = prep.settings;
  const seed = 'seed' in at ? at.seed : evaluationSeed(s.seed, at.job.generation, at.job.id, at.trial);
  return {
    task: s.task,
    seed,
    options: {
      spider: s.spider,
      sensors: s.sensors,
      perturbation: s.evaluation.perturbation,
      // A run's first trialsWithoutLeadIn trials start as a replay of the genome's file does.
      leadIn: 'trial' in at && at.trial < (s.evaluation.trialsWithoutLeadIn ?? 0) ? null : prep.leadIn,
    },
  };
}

function leadInOptions(lead: LeadInSettings, controlDt: number): LeadIn {
  return Array.isArray(lead)
    ? lead.map((l) => leadInSegment(l, controlDt))
    : leadInSegment(lead as LeadInSegmentSettings, controlDt);
}

function leadInSegment(lead: LeadInSegmentSettings, controlDt: number): LeadInOptions {
  const seconds = { min: lead.minSeconds, max: lead.maxSeconds };
  const c = lead.controller;
  if (c === 'self') return { controller: SELF, seconds };
  if (typeof c === 'string') return { controller: SCRIPTED_CONTROLLERS[c].create, seconds };
  // One controller serves every episode: the episode resets it when its lead-in begins.
  const file = c.genomeFile;
  // Rebuilt with the method and SUPGs the file records (absent: the fixed substrate, none).
  const controller = decodedController(decoderFor(file.substrate, file), file.genome, file, file.controller, controlDt);
  // A file without sensor settings was evolved with the defaults, whatever this run uses.
  return { controller: controller.create(), seconds, sensors: file.sensors ?? {} };
}
