import { describe, expect, it } from 'vitest';
import { ChampionReplay } from '../../../src/app/replay/champion-replay';
import { evaluateGenomeWith, prepareEvaluation } from '../../../src/evolution/evaluate-genome';
import { EvolutionRun } from '../../../src/evolution/evolution-run';
import { defaultRunSettings } from '../../../src/evolution/run-settings';

describe('ChampionReplay', () => {
  it('replays the very episode a genome was scored on: same fitness, then it loops', () => {
    const settings = defaultRunSettings('walk', { seed: 5, populationSize: 4, task: { seconds: 0.5 } });
    const run = EvolutionRun.create(settings);
    const genome = run.genomes[2]!;
    const generation = 3; // any generation: the episode seed derives from (run seed, generation, id)
    const scored = evaluateGenomeWith(prepareEvaluation(settings), { id: genome.id, generation, genome });
    const replay = new ChampionReplay({
      genome,
      substrate: settings.substrate,
      controller: settings.controller,
      task: settings.task,
      runSeed: settings.seed,
      generation,
      fitness: scored.fitness,
      spider: settings.spider,
      sensors: settings.sensors,
      perturbation: settings.evaluation.perturbation,
    });
    expect(replay.controllerName).toBe('champion g3');
    expect(replay.label()).toContain('generation 3');
    let steps = 0;
    while (replay.laps === 0 && steps < 1000) {
      replay.step();
      steps++;
    }
    expect(replay.health()).toBeNull();
    expect(steps).toBe(60 + 30); // 1 s preparation + 0.5 s scored at 60 Hz
    expect(replay.lastLapFitness).toBe(scored.trials[0]!.fitness);
    expect(replay.time).toBe(0); // it started again
  });
});
