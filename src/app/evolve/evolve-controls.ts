/**
 * The evolve view's form and buttons: task, recipe, population, generations, seed, workers,
 * episode seconds (the recipe's for the task until the user changes it), until a walker, the
 * method (hyperneat | es-hyperneat), SUPGs on or off and the search (objective | novelty |
 * novelty+objective), as `cli train`'s --method, --supg and --search; start,
 * pause, resume, reset; the progress bar of the generation under evaluation, a status line, the
 * walk bar's read-out with the offer to drive a walker, the resume offer after a reload, and the
 * replay's label and speed. Plain DOM; it reports what the user asked for and shows what it is told.
 */
import { DECODE_METHODS, type DecodeMethod } from '../../core/hyperneat/network-decoder';
import { SEARCH_MODES, type SearchMode } from '../../core/novelty/combine';
import { RECIPE_LABELS, RECIPES, isRecipe, recipeOverrides, recipeSeconds, type Recipe } from '../../evolution/recipes';
import { defaultRunSettings } from '../../evolution/run-settings';
import { SPEED_MAX, SPEED_MIN } from '../sim-loop';
import type { WalkerProgress } from './walker-progress';

export interface EvolveForm {
  task: 'stand' | 'walk';
  recipe: Recipe;
  population: number;
  generations: number;
  seed: number;
  workers: number;
  seconds: number;
  /** Stop at the first walker (walk only; `generations` is then the cap). */
  untilWalker: boolean;
  /** How a CPPN becomes a network (docs/es-hyperneat.md). */
  method: DecodeMethod;
  /** What selection rewards (docs/novelty.md). */
  search: SearchMode;
  /** Single-unit pattern generators on the joints (docs/supg.md). */
  supg: boolean;
}

export type EvolveButton =
  | 'start'
  | 'pause'
  | 'resume'
  | 'reset'
  | 'resume-saved'
  | 'dismiss-saved'
  | 'drive-walker'
  | 'bundled-walker';

export interface EvolveControls {
  readonly element: HTMLElement;
  read(): EvolveForm;
  write(form: Partial<EvolveForm>): void;
  setProgress(done: number, total: number): void;
  setStatus(text: string, isError?: boolean): void;
  /** Which buttons apply now. */
  setRunning(status: string): void;
  setReplayLabel(text: string): void;
  /** Shows (generation) or hides (null) the offer to resume a saved run. */
  offerResume(generation: number | null, detail?: string): void;
  /** The read-out of a run until a walker (null hides it); a passed one offers it to drive mode. */
  setWalker(progress: WalkerProgress | null): void;
  /** A row where the plots go, and one for the export buttons. */
  readonly plotSlot: HTMLElement;
  readonly exportSlot: HTMLElement;
}

/**
 * What the form shows first: a walk on our recipe until a walker (at most 300 generations), its
 * population and (first stage's) episode length.
 */
export function evolveFormDefaults(workers: number): EvolveForm {
  return {
    task: 'walk',
    recipe: 'ours',
    population: defaultRunSettings('walk', recipeOverrides('walk', 'ours')).neat.populationSize,
    generations: 300,
    seed: 1,
    workers,
    seconds: recipeSeconds('walk', 'ours'),
    untilWalker: true,
    method: 'hyperneat',
    search: 'objective',
    supg: false,
  };
}

function checkbox(id: string, checked: boolean, title: string): HTMLInputElement {
  const c = document.createElement('input');
  c.type = 'checkbox';
  c.id = id;
  c.checked = checked;
  c.title = title;
  c.style.width = 'auto'; // the grid's inputs are 70 px wide; a check box stays a check box
  return c;
}

function choiceSelect(id: string, choices: readonly string[], value: string): HTMLSelectElement {
  const s = document.createElement('select');
  s.id = id;
  for (const c of choices) s.add(new Option(c, c));
  s.value = value;
  return s;
}

const SPEEDS = [0.25, 0.5, 1, 2, 4, 8].filter((s) => s >= SPEED_MIN && s <= SPEED_MAX);

function field(label: string, input: HTMLInputElement | HTMLSelectElement): HTMLLabelElement {
  const l = document.createElement('label');
  l.append(label, input);
  return l;
}

function numberInput(id: string, value: number, min: number, max: number): HTMLInputElement {
  const i = document.createElement('input');
  i.type = 'number';
  i.id = id;
  i.value = String(value);
  i.min = String(min);
  i.max = String(max);
  i.step = id === 'evolve-seconds' ? '0.5' : '1';
  return i;
}

export function createEvolveControls(
  parent: HTMLElement,
  defaults: EvolveForm,
  onButton: (b: EvolveButton) => void,
  onReplaySpeed: (s: number) => void,
): EvolveControls {
  const root = document.createElement('section');
  root.id = 'evolve-panel';
  root.className = 'side-panel';
  const title = document.createElement('h2');
  title.textContent = 'Evolve';

  const task = document.createElement('select');
  task.id = 'evolve-task';
  for (const t of ['walk', 'stand']) task.add(new Option(t, t));
  task.value = defaults.task;
  const recipe = document.createElement('select');
  recipe.id = 'evolve-recipe';
  for (const r of RECIPES) recipe.add(new Option(RECIPE_LABELS[r], r));
  // A long recipe label would widen its grid column and push the other column's inputs out of the panel.
  recipe.style.maxWidth = '9em';
  recipe.value = defaults.recipe;
  const population = numberInput('evolve-population', defaults.population, 2, 1000);
  const generations = numberInput('evolve-generations', defaults.generations, 1, 10000);
  const seed = numberInput('evolve-seed', defaults.seed, 0, 2 ** 31);
  const workers = numberInput('evolve-workers', defaults.workers, 1, 64);
  const seconds = numberInput('evolve-seconds', defaults.seconds, 0.5, 60);
  const untilWalker = checkbox(
    'evolve-until-walker',
    defaults.untilWalker,
    'stop at the first champion that passes the walk bar (walk only)',
  );
  const method = choiceSelect('evolve-method', DECODE_METHODS, defaults.method);
  method.title = 'the fixed hidden grid, or hidden neurons placed where the CPPN varies (ES-HyperNEAT)';
  const search = choiceSelect('evolve-search', SEARCH_MODES, defaults.search);
  search.title = 'what selection rewards: the task fitness, novel behaviour, or both';
  const supg = checkbox('evolve-supg', defaults.supg, 'single-unit pattern generators, restarted by foot contact');
  // The episode length follows the task and recipe until the user types one.
  let secondsChosen = false;
  seconds.addEventListener('input', () => (secondsChosen = true));
  const followRecipe = (): void => {
    const f = controls.read();
    if (!secondsChosen) seconds.value = String(recipeSeconds(f.task, f.recipe));
  };
  task.addEventListener('change', followRecipe);
  // Only a walk run can stop at a walker.
  const followTask = (): void => {
    untilWalker.disabled = task.value !== 'walk' || task.disabled;
  };
  task.addEventListener('change', followTask);
  recipe.addEventListener('change', followRecipe);
  const form = document.createElement('div');
  form.className = 'form-grid';
  form.append(
    field('task', task),
    field('recipe', recipe),
    field('population', population),
    field('generations', generations),
    field('seed', seed),
    field('workers', workers),
    field('episode s', seconds),
    field('until a walker', untilWalker),
    field('method', method),
    field('SUPG', supg),
    field('search', search),
  );

  const buttons = new Map<EvolveButton, HTMLButtonElement>();
  const row = document.createElement('div');
  row.className = 'button-row';
  for (const [b, label] of [
    ['start', '▶ Start'],
    ['pause', '❚❚ Pause'],
    ['resume', '▶ Resume'],
    ['reset', '↺ Reset'],
  ] as const) {
    const el = document.createElement('button');
    el.type = 'button';
    el.id = `evolve-${b}`;
    el.textContent = label;
    el.addEventListener('click', () => onButton(b));
    buttons.set(b, el);
    row.append(el);
  }

  const offer = document.createElement('div');
  offer.id = 'resume-offer';
  offer.hidden = true;
  const offerText = document.createElement('span');
  const offerYes = document.createElement('button');
  offerYes.type = 'button';
  offerYes.id = 'resume-saved';
  offerYes.textContent = 'Resume';
  offerYes.addEventListener('click', () => onButton('resume-saved'));
  const offerNo = document.createElement('button');
  offerNo.type = 'button';
  offerNo.id = 'dismiss-saved';
  offerNo.textContent = 'Discard';
  offerNo.addEventListener('click', () => onButton('dismiss-saved'));
  offer.append(offerText, offerYes, offerNo);

  const progress = document.createElement('progress');
  progress.id = 'evolve-progress';
  progress.max = 1;
  progress.value = 0;
  const status = document.createElement('p');
  status.id = 'evolve-status';
  status.setAttribute('role', 'status');
  status.textContent = 'Choose settings and press Start.';

  const replay = document.createElement('div');
  replay.className = 'replay-row';
  const replayLabel = document.createElement('span');
  replayLabel.id = 'replay-label';
  replayLabel.textContent = 'replay: no champion yet';
  const speed = document.createElement('select');
  speed.id = 'replay-speed';
  for (const s of SPEEDS) speed.add(new Option(`${s}×`, String(s), s === 1, s === 1));
  speed.addEventListener('change', () => onReplaySpeed(Number(speed.value)));
  replay.append(replayLabel, field(' speed', speed));

  const walker = document.createElement('div');
  walker.id = 'walker-goal';
  walker.hidden = true;
  const walkerLines = document.createElement('div');
  walkerLines.id = 'walker-progress';
  const walkerOffer = document.createElement('div');
  walkerOffer.className = 'button-row';
  walkerOffer.hidden = true;
  for (const [b, label] of [
    ['drive-walker', 'Drive this walker'],
    ['bundled-walker', 'Bundled walker back'],
  ] as const) {
    const el = document.createElement('button');
    el.type = 'button';
    el.id = b;
    el.textContent = label;
    el.addEventListener('click', () => onButton(b));
    walkerOffer.append(el);
  }
  walker.append(walkerLines, walkerOffer);

  const plotSlot = document.createElement('div');
  const exportSlot = document.createElement('div');
  exportSlot.className = 'button-row';
  root.append(title, offer, form, row, progress, status, walker, replay, plotSlot, exportSlot);
  parent.prepend(root);

  const controls: EvolveControls = {
    element: root,
    plotSlot,
    exportSlot,
    read() {
      return {
        task: task.value === 'stand' ? 'stand' : 'walk',
        recipe: isRecipe(recipe.value) ? recipe.value : 'ours',
        population: Math.round(Number(population.value)),
        generations: Math.round(Number(generations.value)),
        seed: Math.round(Number(seed.value)),
        workers: Math.round(Number(workers.value)),
        seconds: Number(seconds.value),
        untilWalker: task.value === 'walk' && untilWalker.checked,
        method: (DECODE_METHODS as readonly string[]).includes(method.value)
          ? (method.value as DecodeMethod)
          : 'hyperneat',
        search: (SEARCH_MODES as readonly string[]).includes(search.value) ? (search.value as SearchMode) : 'objective',
        supg: supg.checked,
      };
    },
    write(f) {
      if (f.task !== undefined) task.value = f.task;
      if (f.recipe !== undefined) recipe.value = f.recipe;
      if (f.population !== undefined) population.value = String(f.population);
      if (f.generations !== undefined) generations.value = String(f.generations);
      if (f.seed !== undefined) seed.value = String(f.seed);
      if (f.workers !== undefined) workers.value = String(f.workers);
      if (f.seconds !== undefined) seconds.value = String(f.seconds);
      if (f.untilWalker !== undefined) untilWalker.checked = f.untilWalker;
      if (f.method !== undefined) method.value = f.method;
      if (f.search !== undefined) search.value = f.search;
      if (f.supg !== undefined) supg.checked = f.supg;
      followTask();
    },
    setProgress(done, total) {
      progress.max = Math.max(1, total);
      progress.value = Math.min(done, total);
    },
    setStatus(text, isError = false) {
      status.textContent = text;
      status.classList.toggle('error', isError);
    },
    setRunning(s) {
      const idle = s === 'idle' || s === 'done' || s === 'error';
      buttons.get('start')!.disabled = !idle;
      buttons.get('pause')!.disabled = s !== 'running';
      buttons.get('resume')!.disabled = s !== 'paused';
      buttons.get('reset')!.disabled = s === 'idle';
      for (const el of [task, recipe, population, generations, seed, workers, seconds, method, search, supg])
        el.disabled = !idle;
      followTask();
      if (!idle) untilWalker.disabled = true;
    },
    setReplayLabel(text) {
      replayLabel.textContent = text;
    },
    setWalker(p) {
      walker.hidden = p === null;
      walkerLines.replaceChildren(
        ...(p?.lines ?? []).map((text) => {
          const line = document.createElement('p');
          line.textContent = text;
          return line;
        }),
      );
      walkerOffer.hidden = !p?.passed;
    },
    offerResume(generation, detail = '') {
      offer.hidden = generation === null;
      if (generation !== null) offerText.textContent = `A saved run is at generation ${generation}${detail}. `;
    },
  };
  controls.setRunning('idle');
  return controls;
}
