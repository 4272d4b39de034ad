/**
 * What the evolve view needs from an evolution run in the browser, whatever runs it: start,
 * pause, resume, reset, restore from an autosave, and events per generation. The implementation
 * (run-driver.ts) adapts src/app/evolve's EvolutionSession (EvolutionRun over Web Workers).
 */
import type { GenomeData } from '../../core/neat/genome-types';
import type { Champion, GenerationRecord } from '../../evolution/evolution-run';
import type { WalkerCheck } from '../../evolution/walker-goal';
import type { Checkpoint } from '../../evolution/checkpoint';
import type { Recipe } from '../../evolution/recipes';
import type { RunSettings } from '../../evolution/run-settings';
import type { DecodeMethod } from '../../core/hyperneat/network-decoder';
import type { SearchMode } from '../../core/novelty/combine';

export interface EvolveRequest {
  task: 'stand' | 'walk';
  /** The overrides the run starts from (src/evolution/recipes.ts); absent in autosaves made before recipes (they were 'thesis'). */
  recipe: Recipe;
  population: number;
  /** Generations to evaluate in all. */
  generations: number;
  seed: number;
  workers: number;
  /** Scored seconds per episode (a staged recipe's first stage). */
  seconds: number;
  /** Stop at the first generation whose champion passes the walk bar (absent in older autosaves: no). */
  untilWalker?: boolean;
  /** `cli train`'s --method, --search and --supg (absent, as in older autosaves: the recipe's). */
  method?: DecodeMethod;
  search?: SearchMode;
  supg?: boolean;
}

export type EvolveStatus = 'idle' | 'running' | 'paused' | 'done' | 'error';

export interface GenerationEvent {
  record: GenerationRecord;
  history: readonly GenerationRecord[];
  /** The best genome of the run so far. */
  champion: Champion | null;
  /** The best genome of this generation (what the replay shows), with its fitness. */
  generationChampion: { genome: GenomeData; fitness: number } | null;
  /** The champion as a genome file, byte for byte what `cli train` writes for the same settings. */
  championText: string | null;
  settings: RunSettings;
  /** The run between generations, to autosave. */
  checkpoint: Checkpoint;
  /** Generations evaluated so far, and the target. */
  generation: number;
  target: number;
}

export interface EvolveEvents {
  status(status: EvolveStatus, error?: string): void;
  progress(done: number, total: number): void;
  generation(event: GenerationEvent): void;
  /** A champion judged against the walk bar (a run until a walker). */
  walker?(check: WalkerCheck, passed: boolean): void;
  /** A generation's evaluation begins: its number and each genome's species (genome id → species id). */
  generationStart?(generation: number, species: ReadonlyMap<number, number>): void;
}

export interface EvolveBackend {
  readonly status: EvolveStatus;
  readonly request: EvolveRequest | null;
  start(request: EvolveRequest): Promise<void>;
  pause(): Promise<void>;
  resume(): Promise<void>;
  reset(): Promise<void>;
  /** Continues a saved run from its checkpoint (the request says how many generations in all). */
  restore(checkpointText: string, request: EvolveRequest): Promise<void>;
}
