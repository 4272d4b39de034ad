/**
 * Re-runs a genome alone for any length, on the episode settings its genome file carries (task,
 * sensors; the file's seed, or the one given): the figures `cli replay` prints. The episode goes
 * on past the task's own stopping rules (a fall, a hopeless walker), so what is measured is what
 * the controller really does for that long. The episode is built where the evaluator builds its
 * own (episode-setup.ts); a file does not record a run's perturbation or lead-in, so none is run.
 */
import { decodedController } from '../controllers/genome-controller';
import type { NetworkControllerSettings } from '../core/hyperneat/controller-settings';
import type { RebuildSpec } from '../core/hyperneat/genome-network';
import { decoderFor } from '../core/hyperneat/network-decoder';
import type { Substrate } from '../core/hyperneat/substrate';
import type { GenomeData } from '../core/neat/genome-types';
import type { StoredSensorSettings } from '../core/genome-io/genome-file';
import { runEpisode, type EpisodeOptions, type EpisodeResult } from '../sim/episode';
import { resolveSpiderOptions } from '../sim/physics/options';
import { taskSettings, type TaskName } from '../sim/tasks/registry';
import { episodeSetup, prepareEpisodes } from './episode-setup';

/** `method`, `esHyperneat`, `supg`: how a genome file says to rebuild its controller (absent: hyperneat, no SUPGs). */
export interface ReplayInput extends RebuildSpec {
  genome: GenomeData;
  substrate: Substrate;
  controller: NetworkControllerSettings;
  /** The sensor settings it was evolved with (a genome file's `sensors`; absent: the defaults). */
  sensors?: StoredSensorSettings;
  /** The task settings the genome was evolved on (a genome file's `task`), or a task name. */
  task: Record<string, unknown> | TaskName;
  seed?: number;
}

export function replayGenome(input: ReplayInput, seconds: number, options: EpisodeOptions = {}): EpisodeResult {
  const task = taskSettings(typeof input.task === 'string' ? { task: input.task } : input.task);
  const episodes = prepareEpisodes({
    seed: input.seed ?? 0,
    task,
    sensors: input.sensors ?? {},
    spider: {},
    evaluation: { perturbation: null, leadIn: null },
  });
  const episode = episodeSetup(episodes, { seed: input.seed ?? 0 });
  const controlDt = resolveSpiderOptions(options.spider ?? episode.options.spider).controlDt;
  const controller = decodedController(
    decoderFor(input.substrate, input),
    input.genome,
    input,
    input.controller,
    controlDt,
  ).create();
  return runEpisode(controller, { ...episode.task, seconds }, episode.seed, {
    ...episode.options,
    ...options,
    seconds,
    ignoreTaskStop: true,
  });
}
