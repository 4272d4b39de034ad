// The evolve view's request → run settings: recipe 'ours' is defaultRunSettings over the recipe
// file's overrides (the form's seed, population and episode length on top), 'thesis' is what the
// view did before recipes (and `cli train` with no --settings); the form starts on 'ours' at its
// population and first stage's episode length.
import { describe, expect, it } from 'vitest';
import { evolveFormDefaults } from '../../../src/app/evolve/evolve-controls';
import type { EvolveRequest } from '../../../src/app/evolve/evolve-backend';
import { runSettingsFor } from '../../../src/app/evolve/run-driver';
import { recipeOverrides } from '../../../src/evolution/recipes';
import { defaultRunSettings } from '../../../src/evolution/run-settings';

// The recipe files themselves, lead-ins inlined (tests/evolution/recipes.test.ts checks that).
const overridesOf = (task: 'walk' | 'stand') => recipeOverrides(task, 'ours');

describe('runSettingsFor', () => {
  for (const task of ['walk', 'stand'] as const) {
    const request: EvolveRequest = {
      task,
      recipe: 'ours',
      population: 12,
      generations: 3,
      seed: 5,
      workers: 1,
      seconds: 7,
    };

    it(`${task}, 'ours': the recipe file's overrides with the form's seed, population and seconds`, () => {
      const json = overridesOf(task);
      const got = runSettingsFor(request);
      expect(got).toEqual(
        defaultRunSettings(task, { ...json, seed: 5, populationSize: 12, task: { ...json.task, seconds: 7 } }),
      );
      expect(got.controller.outputOrigin).toBe('rest-pose');
      expect(got.task.seconds).toBe(7);
      expect(got.neat.populationSize).toBe(12);
      // At the recipe's own length, the run is the recipe's.
      const atRecipeLength = runSettingsFor({ ...request, seconds: json.task!.seconds as number });
      expect(atRecipeLength).toEqual(defaultRunSettings(task, { ...json, seed: 5, populationSize: 12 }));
    });

    it(`${task}, 'thesis': as before recipes`, () => {
      expect(runSettingsFor({ ...request, recipe: 'thesis' })).toEqual(
        defaultRunSettings(task, { seed: 5, populationSize: 12, task: { seconds: 7 } }),
      );
    });
  }

  it("the form starts on our recipe, a walk, with the recipe's population and episode length", () => {
    expect(evolveFormDefaults(3)).toEqual({
      task: 'walk',
      recipe: 'ours',
      population: 60,
      generations: 300,
      seed: 1,
      workers: 3,
      seconds: 30,
      untilWalker: true,
      method: 'hyperneat',
      search: 'objective',
      supg: false,
    });
  });

  it("the form's method, search and SUPG choices are cli train's --method, --search and --supg", () => {
    const request: EvolveRequest = {
      task: 'walk',
      recipe: 'thesis',
      population: 12,
      generations: 3,
      seed: 5,
      workers: 1,
      seconds: 7,
    };
    const base = { seed: 5, populationSize: 12, task: { seconds: 7 } };
    // The defaults are the run without them.
    expect(runSettingsFor({ ...request, method: 'hyperneat', search: 'objective', supg: false })).toEqual(
      runSettingsFor(request),
    );
    const all = runSettingsFor({ ...request, method: 'es-hyperneat', search: 'novelty', supg: true });
    expect(all).toEqual(defaultRunSettings('walk', { ...base, method: 'es-hyperneat', search: 'novelty', supg: true }));
    expect([all.method, all.search, all.supg?.trigger]).toEqual(['es-hyperneat', 'novelty', 'foot-contact']);
  });
});
