// The page's population view does not change the run: a seeded short run in the browser session
// (a real WorkerPool whose workers run the production registry in this thread) writes the same
// champion file, byte for byte, with the population streamed and without; the streamed run
// received frames of the evaluations (their genomes, with their species known at generation start).
import { describe, expect, it } from 'vitest';
import { EvolutionSession, MAX_STREAMS, streamsJob } from '../../../src/app/evolve/evolution-session';
import type { PoseFrame } from '../../../src/evolution/evaluation-stream';
import { defaultRunSettings } from '../../../src/evolution/run-settings';
import { inProcessGenomePool } from '../../fixtures/in-process-pool';

const SETTINGS = defaultRunSettings('walk', {
  seed: 41,
  populationSize: 6,
  task: { seconds: 0.25, preparationSeconds: 0.2 },
});

async function champion(streaming: boolean) {
  const session = new EvolutionSession({ workers: 2, createEvaluator: inProcessGenomePool });
  const frames: { id: number; frame: PoseFrame }[] = [];
  const species: ReadonlyMap<number, number>[] = [];
  const genomes = new Set<number>();
  session.on('generation-start', (e) => {
    species.push(e.species);
    for (const g of e.genomes) genomes.add(g.id);
  });
  if (streaming) session.watchPopulation((id, frame) => frames.push({ id, frame }));
  await session.start(SETTINGS, 2);
  await session.settled();
  expect(session.state).toBe('done');
  const text = session.championFileText();
  await session.reset();
  return { text, frames, species, genomes };
}

describe('streaming the population', () => {
  it('leaves the champion file byte-identical', async () => {
    const off = await champion(false);
    const on = await champion(true);
    expect(off.text).not.toBeNull();
    expect(on.text).toBe(off.text);
    expect(off.frames).toHaveLength(0);
    // With 2 workers every evaluation streams: every genome of both generations (an elite keeps its id).
    const ids = new Set(on.frames.map((f) => f.id));
    expect([...ids].sort()).toEqual([...on.genomes].sort());
    expect(ids.size).toBeGreaterThan(6);
    expect(on.frames.some((f) => f.frame.done)).toBe(true);
    // Each streamed genome's species was told at its generation's start.
    for (const id of ids) expect(on.species.some((m) => m.has(id))).toBe(true);
  });

  it('chooses the streamed jobs by their place in the batch: every one up to 8 workers, then every k-th', () => {
    expect([0, 1, 2, 7].map((i) => streamsJob(i, 8))).toEqual([true, true, true, true]);
    expect([0, 1, 2, 3].map((i) => streamsJob(i, 9))).toEqual([true, false, true, false]);
    expect([0, 1, 2, 3, 6].map((i) => streamsJob(i, 24))).toEqual([true, false, false, true, true]);
    expect(MAX_STREAMS).toBe(8);
  });
});
