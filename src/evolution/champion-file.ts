/** The champion of a run as a genome file that replays alone (src/core/genome-io). */
import { formatGenomeFile, makeGenomeFile } from '../core/genome-io/genome-file';
import type { Champion } from './evolution-run';
import type { RunSettings } from './run-settings';

export interface ChampionProvenance {
  /** ISO time to record; omitted by default so that a run's files depend on its settings alone. */
  created?: string;
  source: string;
  command?: string;
}

export function championFileText(champion: Champion, settings: RunSettings, provenance: ChampionProvenance): string {
  return formatGenomeFile(
    makeGenomeFile({
      genome: champion.genome,
      substrate: settings.substrate,
      controller: settings.controller,
      // Only when set, so that a thesis-sensor run's files stay as they were.
      ...(Object.keys(settings.sensors).length > 0 ? { sensors: settings.sensors } : {}),
      // Only for ES-HyperNEAT: a HyperNEAT run's files stay as they were.
      ...(settings.method === 'es-hyperneat' ? { method: settings.method, esHyperneat: settings.esHyperneat } : {}),
      // Only with SUPGs, likewise.
      ...(settings.supg !== undefined ? { supg: settings.supg } : {}),
      task: settings.task as unknown as Record<string, unknown>,
      neat: settings.neat as unknown as Record<string, unknown>,
      seed: settings.seed,
      provenance: {
        ...(provenance.created !== undefined ? { created: provenance.created } : {}),
        generation: champion.generation,
        fitness: champion.fitness,
        source: provenance.source,
        ...(provenance.command !== undefined ? { command: provenance.command } : {}),
      },
    }),
  );
}
