/**
 * training/ is the provenance of the bundled genomes: its settings files, run through the
 * commands in training/README.md, still give exactly the settings each run used (recorded in
 * training/runs/<run>.run-settings.json, the run's checkpoint `settings`), and every settings
 * file there still loads. The golden replay (tests/sim/physics/golden-replay.test.ts) then shows
 * that those settings re-score each champion to its logged fitness.
 */
import { readdirSync, readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { parseGenomeFile } from '../../src/core/genome-io/genome-file';
import { EvolutionRun, type StageOverrides } from '../../src/evolution/evolution-run';
import { defaultRunSettings, parseRunSettings, type RunSettingsOverrides } from '../../src/evolution/run-settings';
import type { TaskName } from '../../src/sim/tasks/registry';
import { parseStagePlan } from '../../src/evolution/stages';

const ROOT = new URL('../../', import.meta.url);
const read = (path: string): string => readFileSync(new URL(path, ROOT), 'utf8');

type Segment = { controller?: { genomeFile?: unknown } };

/** A settings file as `cli train --settings` reads it: a lead-in's genomeFile path (relative to the file) read in. */
function settingsFile(path: string): RunSettingsOverrides {
  const o = JSON.parse(read(path)) as RunSettingsOverrides;
  const lead = o.evaluation?.leadIn as Segment | Segment[] | null | undefined;
  for (const segment of Array.isArray(lead) ? lead : lead ? [lead] : []) {
    const file = segment.controller?.genomeFile;
    if (typeof file !== 'string') continue;
    const url = new URL(file, new URL(path, ROOT));
    segment.controller = { genomeFile: parseGenomeFile(readFileSync(url, 'utf8'), file) };
  }
  return o;
}

/** `train --task T --population P --seed S --settings FILE`, then `--resume … --next-stage FILE` per stage. */
function compose(task: TaskName, population: number, seed: number, first: string, stages: string[] = []) {
  let run = EvolutionRun.create(defaultRunSettings(task, { ...settingsFile(first), seed, populationSize: population }));
  for (const stage of stages) run = run.nextStage(settingsFile(stage) as StageOverrides);
  return JSON.parse(JSON.stringify(run.settings));
}

const recorded = (run: string): unknown =>
  JSON.parse(JSON.stringify(parseRunSettings(JSON.parse(read(`training/runs/${run}.run-settings.json`)))));

const WALK_STAGES = [
  'training/walk-stage2-60.settings.json',
  'training/walk-stage3-robust.settings.json',
  'training/walk-stage4-switch.settings.json',
];

describe('training provenance', () => {
  it('stand-r1 (public/genomes/stand.json): the stand recipe file, population 40, seed 1', () => {
    expect(compose('stand', 40, 1, 'src/evolution/recipes/stand-rest-switch.settings.json')).toEqual(
      recorded('stand-r1'),
    );
  });

  it('walk-r8 and walk-r9 (public/genomes/walk.json): walk-rest-30, population 60, seed 2, then stages 2–4', () => {
    const first = 'training/walk-rest-30.settings.json';
    expect(compose('walk', 60, 2, first, WALK_STAGES.slice(0, 2))).toEqual(recorded('walk-r8'));
    expect(compose('walk', 60, 2, first, WALK_STAGES)).toEqual(recorded('walk-r9'));
  });

  it('every settings file in training/ and docs/data/ loads (named by its task), its lead-in files found', () => {
    const dirs = ['training/', 'docs/data/steering/', 'docs/data/levers/'];
    const files = dirs.flatMap((dir) =>
      readdirSync(new URL(dir, ROOT))
        .filter((f) => f.endsWith('.settings.json'))
        .map((f) => dir + f),
    );
    expect(files.length).toBeGreaterThan(dirs.length);
    for (const f of files) {
      // A settings file's stages are the trainer's to run (as `train` reads them); the rest are overrides.
      const { stages, ...o } = settingsFile(f) as RunSettingsOverrides & { stages?: unknown };
      const task: TaskName = f.includes('/stand') ? 'stand' : 'walk';
      expect(() => defaultRunSettings(task, o), f).not.toThrow();
      if (stages !== undefined) expect(() => parseStagePlan(stages), f).not.toThrow();
    }
  });
});
