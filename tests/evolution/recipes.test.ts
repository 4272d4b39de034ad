// The named recipes are the recipe files themselves (one source for the app and `cli train`),
// handed out as copies with their lead-in genome files inlined; their stages; their episode lengths.
import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { RECIPES, isRecipe, recipeOverrides, recipeSeconds, recipeStages } from '../../src/evolution/recipes';
import { defaultRunSettings, parseRunSettings } from '../../src/evolution/run-settings';
import { applyStageOverrides, stageOverrides } from '../../src/evolution/stages';

const read = (path: string): Record<string, unknown> =>
  JSON.parse(readFileSync(new URL(`../../${path}`, import.meta.url), 'utf8'));
const recipeFile = (name: string) => read(`src/evolution/recipes/${name}`);
const STANDER = read('training/runs/stand-r1.json');

describe('recipes', () => {
  it("'ours' is the recipe files cli train --settings reads, lead-in genome files inlined; 'thesis' overrides nothing", () => {
    const { stages, ...walk } = recipeFile('walk-curriculum.settings.json');
    const lead = (walk.evaluation as { leadIn: { controller: { genomeFile: unknown } } }).leadIn;
    expect(lead.controller.genomeFile).toBe('../../../training/runs/stand-r1.json');
    lead.controller.genomeFile = STANDER;
    expect(recipeOverrides('walk', 'ours')).toEqual(walk);
    const plan = stages as { evaluation?: { leadIn?: { controller: { genomeFile: unknown } } } }[];
    plan[1]!.evaluation!.leadIn!.controller.genomeFile = STANDER;
    expect(recipeStages('walk', 'ours')).toEqual(plan);
    expect(recipeOverrides('stand', 'ours')).toEqual(recipeFile('stand-rest-switch.settings.json'));
    expect(recipeStages('stand', 'ours')).toBeNull();
    expect(recipeOverrides('walk', 'thesis')).toEqual({});
    expect(recipeOverrides('stand', 'thesis')).toEqual({});
    expect(recipeStages('walk', 'thesis')).toBeNull();
    expect(recipeOverrides('walk', 'ours').controller?.outputOrigin).toBe('rest-pose');
  });

  it('hands out a fresh copy each time', () => {
    const a = recipeOverrides('stand', 'ours');
    a.task!.seconds = 99;
    a.evaluation!.trials = 7;
    expect(recipeOverrides('stand', 'ours')).toEqual(recipeFile('stand-rest-switch.settings.json'));
    const s = recipeStages('walk', 'ours')!;
    s[1]!.name = 'changed';
    expect(recipeStages('walk', 'ours')![1]!.name).toBe('robust-30');
  });

  it('needs no file beside it (every lead-in genome inlined), so the app can bundle it', () => {
    for (const task of ['walk', 'stand'] as const) {
      const text = JSON.stringify([recipeOverrides(task, 'ours'), recipeStages(task, 'ours')]);
      expect(text).not.toMatch(/"genomeFile":"/);
    }
  });

  it("walk 'ours': 2 stages, each applying to the one before (as the run checks before it starts)", () => {
    const plan = recipeStages('walk', 'ours')!;
    expect(plan.map((s) => s.name)).toEqual(['walk-30', 'robust-30']);
    // A seed with no champion at 10 units in 8 generations starts over (bench seeds 2 and 4 did;
    // seeds 1 and 3 had one by generation 0 and 5): docs/benchmarks.md, "Levers, session 12".
    expect(plan[0]!.restart).toEqual({ afterGenerations: 8, unlessChampionDistance: 10 });
    const settings = defaultRunSettings('walk', recipeOverrides('walk', 'ours'));
    expect(settings.neat.populationSize).toBe(60);
    expect(settings.evaluation.leadIn).not.toBeNull();
  });

  it("walk 'ours': a symmetric network with the yaw input doubled throughout; the last stage is walk-r8's judging from the bar's start too", () => {
    // docs/benchmarks.md, "Levers, session 11": bilateral substrate and inputs, yaw gain 2 from
    // generation 0, 30-s episodes in both stages; the last judges by the worse of a start after
    // walk-r8's 0–3 s stander lead-in and one from the walk bar's own start, and breeds no clones.
    const first = defaultRunSettings('walk', { ...recipeOverrides('walk', 'ours'), seed: 2 });
    let last = first;
    for (const stage of recipeStages('walk', 'ours')!.slice(1)) last = applyStageOverrides(last, stageOverrides(stage));
    for (const s of [first, last]) {
      expect(s.substrate.symmetry).toBe('bilateral');
      expect(s.controller).toMatchObject({ inputLayout: 'bilateral', yawGain: 2, outputOrigin: 'rest-pose' });
      expect(s.task.seconds).toBe(30);
    }
    expect(first.evaluation.trials).toBe(1);
    expect(first.neat.allowClones).toBe(true);
    const r8 = parseRunSettings(read('training/runs/walk-r8.run-settings.json'));
    expect(JSON.parse(JSON.stringify(last.evaluation))).toEqual(
      JSON.parse(JSON.stringify({ ...r8.evaluation, trialsWithoutLeadIn: 1 })),
    );
    expect(last.neat).toEqual({ ...first.neat, allowClones: false });
    expect(JSON.parse(JSON.stringify(last.task))).toEqual(JSON.parse(JSON.stringify(first.task)));
  });

  it("gives the first stage's episode length: walk 30 s ('ours') or 15 s ('thesis'), stand 10 s", () => {
    expect(recipeSeconds('walk', 'ours')).toBe(30);
    expect(recipeSeconds('walk', 'thesis')).toBe(15);
    for (const r of RECIPES) expect(recipeSeconds('stand', r)).toBe(10);
  });

  it('knows its names', () => {
    expect(RECIPES).toEqual(['ours', 'thesis']);
    expect(isRecipe('ours') && isRecipe('thesis')).toBe(true);
    expect(isRecipe('mine') || isRecipe(undefined)).toBe(false);
  });
});
