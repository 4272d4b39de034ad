/**
 * Named recipes: the run-settings overrides a run starts from, and for a staged recipe its
 * training stages (stages.ts). 'ours' is, for walking, a two-stage curriculum on a left-right
 * symmetric network with the yaw input doubled (src/evolution/recipes/walk-curriculum.settings.json:
 * 30-s episodes after a stander lead-in, then, by a rule written in the file, 30-s episodes judged
 * by the worse of two starts — one of them the walk bar's own — bred without clones;
 * docs/training.md says why) and, for standing, the bundled
 * stander's recipe (stand-rest-switch.settings.json) — the very files `cli train --settings`
 * reads, imported here so that they are the one source. A lead-in genome named by its path in a
 * file is imported here too and inlined, so the app needs no file beside it.
 * 'thesis' is the published setup (defaultRunSettings with no overrides). DOM-free: the app's
 * evolve view and the CLI both use it.
 */
import standOurs from './recipes/stand-rest-switch.settings.json';
import walkOurs from './recipes/walk-curriculum.settings.json';
import standR1 from '../../training/runs/stand-r1.json';
import type { TaskName } from '../sim/tasks/registry';
import { inlineLeadInFiles } from './lead-in-files';
import { defaultRunSettings, type RunSettingsOverrides } from './run-settings';
import { parseStagePlan, type StagePlan } from './stages';

export const RECIPES = ['ours', 'thesis'] as const;
export type Recipe = (typeof RECIPES)[number];

export const RECIPE_LABELS: Readonly<Record<Recipe, string>> = {
  ours: 'ours (walk: a symmetric 2-stage curriculum)',
  thesis: 'thesis (as published)',
};

/** The genome files the recipe files name, by the path they give (relative to src/evolution/recipes/). */
const LEAD_IN_FILES: Readonly<Record<string, unknown>> = { '../../../training/runs/stand-r1.json': standR1 };

const OURS: Readonly<Record<TaskName, unknown>> = { walk: walkOurs, stand: standOurs };

export function isRecipe(name: unknown): name is Recipe {
  return (RECIPES as readonly unknown[]).includes(name);
}

/** A recipe file with its lead-in genome files inlined (a fresh copy: callers may change it). */
function recipeFile(task: TaskName, recipe: Recipe): Record<string, unknown> {
  if (recipe !== 'ours') return {};
  const o = structuredClone(OURS[task]) as Record<string, unknown>;
  inlineLeadInFiles(o, (path, field) => {
    const file = LEAD_IN_FILES[path];
    if (file === undefined) throw new Error(`recipe '${recipe}' (${task}): ${field}: '${path}' is not bundled`);
    return structuredClone(file);
  });
  return o;
}

/** The overrides of a recipe for a task, its stages left out (a fresh copy each call: callers may change it). */
export function recipeOverrides(task: TaskName, recipe: Recipe): RunSettingsOverrides {
  const { stages: _stages, ...o } = recipeFile(task, recipe);
  return o as RunSettingsOverrides;
}

/** A staged recipe's stages for a task, or null when the recipe has one stage. */
export function recipeStages(task: TaskName, recipe: Recipe): StagePlan | null {
  const stages = recipeFile(task, recipe).stages;
  return stages === undefined ? null : parseStagePlan(stages, `recipe '${recipe}' (${task}): stages`);
}

/** The scored episode length a recipe gives a task (its first stage's; walk 'ours' 30 s, thesis 15 s; stand 10 s). */
export function recipeSeconds(task: TaskName, recipe: Recipe): number {
  return defaultRunSettings(task, recipeOverrides(task, recipe)).task.seconds;
}
