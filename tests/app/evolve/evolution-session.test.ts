// The browser evolution session over in-process evaluators: the same champion file, byte for byte,
// as a direct EvolutionRun and as `cli train` with the same settings; a paused run resumes exactly
// as if never paused (evaluating nothing twice); a run restored from a generation's checkpoint ends
// the same; events, reset and errors.
import { mkdtempSync, readFileSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { beforeAll, describe, expect, it } from 'vitest';
import {
  EvolutionSession,
  TRAIN_CHAMPION_SOURCE,
  type GenerationEnd,
  type SessionState,
} from '../../../src/app/evolve/evolution-session';
import { run as train } from '../../../src/cli/commands/train';
import { championFileText } from '../../../src/evolution/champion-file';
import { makeCheckpoint } from '../../../src/evolution/checkpoint';
import * as genomeHandler from '../../../src/evolution/evaluate-genome';
import type { GenomeEvaluation, GenomeJob } from '../../../src/evolution/evaluate-genome';
import { EvolutionRun, evolve, type GenomeEvaluator } from '../../../src/evolution/evolution-run';
import { defaultRunSettings, type RunSettings } from '../../../src/evolution/run-settings';
import { SerialEvaluator } from '../../../src/evolution/serial-evaluator';
import { inProcessGenomePool } from '../../fixtures/in-process-pool';

const SEED = 777;
const POPULATION = 8;
const GENERATIONS = 3;
// Exactly what `cli train --task walk --seed 777 --population 8 --seconds 0.25` and a settings file
// with { task: { preparationSeconds: 0.25 } } make.
const SETTINGS = defaultRunSettings('walk', {
  seed: SEED,
  populationSize: POPULATION,
  task: { seconds: 0.25, preparationSeconds: 0.25 },
});

let evaluations = 0;
function serial(settings: RunSettings): GenomeEvaluator {
  return new SerialEvaluator<GenomeJob, GenomeEvaluation>(
    (job) => {
      evaluations++;
      return genomeHandler.handle(settings, job);
    },
    () => genomeHandler.setup(settings),
  );
}

let reference = '';
const referenceCheckpoints: string[] = [];

beforeAll(async () => {
  const run = EvolutionRun.create(SETTINGS);
  await evolve(run, serial(SETTINGS), {
    untilGeneration: GENERATIONS,
    reporters: [{ onGenerationEnd: (_r, r) => void referenceCheckpoints.push(JSON.stringify(makeCheckpoint(r))) }],
  });
  reference = championFileText(run.champion()!, run.settings, { source: TRAIN_CHAMPION_SOURCE });
});

function collect(session: EvolutionSession): { ends: GenerationEnd[]; states: SessionState[]; log: string[] } {
  const out = { ends: [] as GenerationEnd[], states: [] as SessionState[], log: [] as string[] };
  session.on('generation-start', (e) => out.log.push(`start ${e.generation}`));
  session.on('progress', (e) => out.log.push(`progress ${e.generation} ${e.done}/${e.total}`));
  session.on('generation-end', (e) => {
    out.ends.push(e);
    out.log.push(`end ${e.record.generation}`);
  });
  session.on('state', (e) => out.states.push(e.state));
  return out;
}

describe('EvolutionSession', () => {
  it('writes the same champion file as `cli train` with the same settings', async () => {
    const dir = mkdtempSync(join(tmpdir(), 'spider-session-'));
    writeFileSync(join(dir, 'settings.json'), JSON.stringify({ task: { preparationSeconds: 0.25 } }));
    const out = join(dir, 'walk.json');
    const args = ['--task', 'walk', '--out', out, '--population', `${POPULATION}`, '--generations', `${GENERATIONS}`];
    const code = await train([
      ...args,
      '--seed',
      `${SEED}`,
      '--workers',
      '0',
      '--seconds',
      '0.25',
      '--settings',
      join(dir, 'settings.json'),
    ]);
    expect(code).toBe(0);
    expect(readFileSync(out, 'utf8')).toBe(reference);
  });

  it('over a worker pool: runs to the target with events per generation, and matches a direct EvolutionRun', async () => {
    const session = new EvolutionSession({ createEvaluator: inProcessGenomePool, workers: 2 });
    const seen = collect(session);
    await session.start(SETTINGS, GENERATIONS);
    await session.settled();
    expect(session.state).toBe('done');
    expect(seen.states).toEqual(['running', 'done']);
    expect(session.championFileText()).toBe(reference);
    expect(seen.ends.map((e) => e.record.generation)).toEqual([0, 1, 2]);
    expect(seen.ends.map((e) => JSON.stringify(e.checkpoint))).toEqual(referenceCheckpoints);
    expect(seen.ends.at(-1)!.championText).toBe(reference);
    for (const e of seen.ends) {
      expect(e.generationChampion!.genome.id).toBe(e.record.bestGenomeId);
      expect(e.generationChampion!.fitness).toBe(e.record.best);
      expect(e.target).toBe(GENERATIONS);
    }
    // Generation 1's events in order: start, progress 0..8, end.
    const g1 = seen.log.slice(seen.log.indexOf('start 1'), seen.log.indexOf('end 1') + 1);
    expect(g1).toEqual([
      'start 1',
      ...Array.from({ length: POPULATION + 1 }, (_, i) => `progress 1 ${i}/${POPULATION}`),
      'end 1',
    ]);
    await session.reset();
    expect(session.state).toBe('idle');
    expect(session.championFileText()).toBeNull();
  });

  it('pauses mid-generation and resumes exactly as if never paused, evaluating nothing twice', async () => {
    const session = new EvolutionSession({ createEvaluator: (s) => serial(s) });
    let pausing: Promise<void> | null = null;
    session.on('progress', (e) => {
      if (e.generation === 1 && e.done === 3 && pausing === null) pausing = session.pause();
    });
    const paused = new Promise<void>((resolve) => session.on('state', (e) => e.state === 'paused' && resolve()));
    evaluations = 0;
    await session.start(SETTINGS, GENERATIONS);
    await paused;
    await pausing;
    expect(session.state).toBe('paused');
    expect(session.generation).toBe(1); // generation 1 is not scored yet
    expect(evaluations).toBe(POPULATION + 3);
    expect(JSON.stringify(session.checkpoint())).toBe(referenceCheckpoints[0]); // still the state after generation 0
    const progress: number[] = [];
    session.on('progress', (e) => progress.push(e.done));
    session.resume();
    await session.settled();
    expect(session.state).toBe('done');
    expect(progress.slice(0, 2)).toEqual([3, 4]); // the three kept evaluations count as done
    expect(evaluations).toBe(POPULATION * GENERATIONS);
    expect(session.championFileText()).toBe(reference);
  });

  it('restores from a generation-1 checkpoint (object or text) and ends with the same champion file', async () => {
    for (const checkpoint of [JSON.parse(referenceCheckpoints[0]!), referenceCheckpoints[0]!]) {
      const session = new EvolutionSession({ createEvaluator: (s) => serial(s) });
      await session.restore(checkpoint, GENERATIONS);
      expect(session.history).toHaveLength(1);
      await session.settled();
      expect(session.championFileText()).toBe(reference);
    }
  });

  it('extends a finished run: 2 generations, then 3, equal to 3 at once', async () => {
    const session = new EvolutionSession({ createEvaluator: (s) => serial(s) });
    await session.start(SETTINGS, 2);
    await session.settled();
    expect(session.state).toBe('done');
    session.extend(GENERATIONS);
    expect(session.state).toBe('paused');
    session.resume();
    await session.settled();
    expect(session.championFileText()).toBe(reference);
  });

  it('reports a broken evaluator as an error; bad settings or checkpoints throw and leave the run alone', async () => {
    let closed = false;
    const broken: GenomeEvaluator = {
      evaluate: () => Promise.reject(new Error('the worker could not start')),
      close: async () => void (closed = true),
    };
    const session = new EvolutionSession({ createEvaluator: () => broken });
    const errors: string[] = [];
    session.on('error', (e) => errors.push(e.message));
    await session.start(SETTINGS, GENERATIONS);
    await session.settled();
    expect(session.state).toBe('error');
    expect(errors).toEqual(['the worker could not start']);
    await expect(session.start({ ...SETTINGS, seed: -1 }, 1)).rejects.toThrow(/seed/);
    await expect(session.restore('{"format": "spider-evolution/checkpoint", "vers', 1)).rejects.toThrow(/truncated/);
    expect(session.state).toBe('error'); // untouched by the rejected calls
    await session.reset();
    expect(closed).toBe(true);
    expect(session.state).toBe('idle');
  });

  it('a throwing listener is reported, and the run goes on', async () => {
    const session = new EvolutionSession({ createEvaluator: (s) => serial(s) });
    const errors: string[] = [];
    session.on('generation-end', () => {
      throw new Error('ui bug');
    });
    session.on('error', (e) => errors.push(e.message));
    await session.start(SETTINGS, 1);
    await session.settled();
    expect(session.state).toBe('done');
    expect(errors).toEqual(["a 'generation-end' listener threw: ui bug"]);
  });
});
