/** The trainer's reporters: a progress bar, the JSON-lines run log, and the files saved each generation. */
import { appendFileSync } from 'node:fs';
import cliProgress from 'cli-progress';
import { championFileText } from '../evolution/champion-file';
import { makeCheckpoint } from '../evolution/checkpoint';
import type { EvolutionReporter, EvolutionRun, GenerationRecord } from '../evolution/evolution-run';
import { writeFileAtomic } from './atomic-file';

const fmt = (x: number): string => (Math.abs(x) >= 100 ? x.toFixed(1) : x.toPrecision(4));

/** Generation progress on stderr: a live bar on a terminal, one line per generation otherwise. */
export class ProgressReporter implements EvolutionReporter {
  private readonly bar: cliProgress.SingleBar | null;
  private started = 0;
  private genStarted = 0;
  private evaluated = 0;
  private last: GenerationRecord | null = null;

  constructor(
    private readonly untilGeneration: number,
    private readonly firstGeneration: number,
  ) {
    this.bar = process.stderr.isTTY
      ? new cliProgress.SingleBar(
          {
            stream: process.stderr,
            format:
              'gen {gen}/{gens} [{bar}] {value}/{total} | {rate} eval/s | ETA {eta_run} | best {best} mean {mean} | species {species}',
            hideCursor: true,
            clearOnComplete: false,
          },
          cliProgress.Presets.shades_classic,
        )
      : null;
  }

  onGenerationStart(generation: number, genomes: readonly unknown[]): void {
    const now = performance.now();
    if (this.started === 0) this.started = now;
    this.genStarted = now;
    const payload = this.payload(generation);
    if (this.bar) {
      if (generation === this.firstGeneration) this.bar.start(genomes.length, 0, payload);
      else this.bar.setTotal(genomes.length);
      this.bar.update(0, payload);
    }
  }

  onProgress(done: number): void {
    if (!this.bar || done === 0) return;
    this.evaluated++;
    this.bar.update(done, this.payload(this.last ? this.last.generation + 1 : this.firstGeneration));
  }

  onGenerationEnd(record: GenerationRecord): void {
    this.last = record;
    if (!this.bar) {
      const secs = (performance.now() - this.genStarted) / 1000;
      process.stderr.write(
        `gen ${record.generation + 1}/${this.untilGeneration}  best ${fmt(record.best)}  mean ${fmt(record.mean)}  ` +
          `species ${record.speciesCount}  ${secs.toFixed(1)} s  ${(record.species.reduce((a, s) => a + s[1], 0) / secs).toFixed(2)} eval/s\n`,
      );
    }
  }

  stop(): void {
    this.bar?.stop();
  }

  private payload(generation: number): Record<string, string | number> {
    const elapsed = (performance.now() - this.started) / 1000;
    const rate = elapsed > 0 ? this.evaluated / elapsed : 0;
    const gensDone = generation - this.firstGeneration;
    const etaS = gensDone > 0 ? (elapsed / gensDone) * (this.untilGeneration - generation) : NaN;
    return {
      gen: generation + 1,
      gens: this.untilGeneration,
      rate: rate.toFixed(2),
      eta_run: Number.isFinite(etaS) ? formatDuration(etaS) : '--',
      best: this.last ? fmt(this.last.best) : '--',
      mean: this.last ? fmt(this.last.mean) : '--',
      species: this.last ? this.last.speciesCount : '--',
    };
  }
}

function formatDuration(s: number): string {
  const m = Math.floor(s / 60);
  return m > 0 ? `${m}m${Math.round(s % 60)}s` : `${Math.round(s)}s`;
}

/** Fields a reporter that ran before the log adds to a generation's line, and the wall seconds it took. */
export type LogExtra = (record: GenerationRecord) => { fields: Record<string, unknown>; seconds: number } | null;

/**
 * One JSON line per generation, with the wall time of its evaluation (`evalSeconds`; the time of
 * reporters that ran before it and add to the line, such as the walk bar's replay, not counted).
 */
export class RunLogReporter implements EvolutionReporter {
  private genStarted = 0;
  constructor(
    private readonly path: string,
    private readonly extra: LogExtra = () => null,
  ) {}

  onGenerationStart(): void {
    this.genStarted = performance.now();
  }

  onGenerationEnd(record: GenerationRecord): void {
    const more = this.extra(record);
    const evalSeconds = (performance.now() - this.genStarted) / 1000 - (more?.seconds ?? 0);
    const line = { ...record, evalSeconds: Number(evalSeconds.toFixed(3)), ...more?.fields };
    appendFileSync(this.path, `${JSON.stringify(line)}\n`);
  }
}

/**
 * The log a (resumed) run starts from: a line per generation of its history. A line already in
 * the log for the same generation and best genome is kept as it is, so a resumed run keeps the
 * wall times and bar verdicts of what came before; lines past the history (a generation logged
 * but not checkpointed when the run stopped) and lines of another history are replaced.
 */
export function resumedLogText(history: readonly GenerationRecord[], existing: string | null): string {
  const lines = existing === null ? [] : existing.split('\n');
  return history
    .map((record, i) => {
      const line = lines[i];
      return line !== undefined && sameGeneration(line, record) ? `${line}\n` : `${JSON.stringify(record)}\n`;
    })
    .join('');
}

function sameGeneration(line: string, record: GenerationRecord): boolean {
  try {
    const logged = JSON.parse(line) as Partial<GenerationRecord>;
    return (
      logged.generation === record.generation &&
      logged.bestGenomeId === record.bestGenomeId &&
      logged.best === record.best &&
      logged.mean === record.mean
    );
  } catch {
    return false;
  }
}

/** The provenance source of the champion files the trainer writes (the page writes the same). */
export const TRAIN_SOURCE = 'spider-evolution train';

/** After every generation: the checkpoint and the champion so far, each written atomically. */
export class SaveReporter implements EvolutionReporter {
  constructor(
    private readonly championPath: string,
    private readonly checkpointPath: string,
  ) {}

  onGenerationEnd(_record: GenerationRecord, run: EvolutionRun): void {
    writeFileAtomic(this.checkpointPath, `${JSON.stringify(makeCheckpoint(run))}\n`);
    const champion = run.champion();
    if (champion)
      writeFileAtomic(this.championPath, championFileText(champion, run.settings, { source: TRAIN_SOURCE }));
  }
}

/** A line on stderr when a staged run moves on to its next stage or starts its search over. */
export class StageReporter implements EvolutionReporter {
  onGenerationEnd(record: GenerationRecord, run: EvolutionRun): void {
    const s = record.stage;
    if (s?.restarted) {
      process.stderr.write(
        `\nstage ${s.index + 1} '${s.name}': ${s.restarted}; the search starts over with a fresh population\n`,
      );
      return;
    }
    if (!s?.ended || !run.stage) return;
    const next = run.stage.plan[run.stage.index]!;
    process.stderr.write(
      `\nstage ${s.index + 1} '${s.name}' ends after generation ${record.generation} (${s.ended}); ` +
        `stage ${run.stage.index + 1}/${run.stage.plan.length} '${next.name}' begins\n`,
    );
  }
}
