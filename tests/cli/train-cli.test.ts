// The trainer and replay commands as a user runs them: bad input stops before any work with a
// clear message; a small run writes its champion, checkpoint and log; replay prints the figures.
import { execFileSync, spawnSync } from 'node:child_process';
import { existsSync, mkdtempSync, readFileSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { beforeAll, describe, expect, it } from 'vitest';
import { Activation } from '../../src/core/cppn/activation';
import { formatGenomeFile, makeGenomeFile } from '../../src/core/genome-io/genome-file';
import { THESIS_WALKER_CONTROLLER_SETTINGS } from '../../src/core/hyperneat/controller-settings';
import { THESIS_SUBSTRATE } from '../../src/core/hyperneat/substrate';
import { recipeOverrides, recipeStages } from '../../src/evolution/recipes';
import { defaultRunSettings } from '../../src/evolution/run-settings';
import { CLI_MAIN, cliCommand } from '../fixtures/cli/cli-command';

const ROOT = new URL('../..', import.meta.url).pathname;
/** `npm run cli` exactly: the tsx binary on src/cli/main.ts (the other calls run the test bundle). */
const SHIPPED_TSX = join(ROOT, 'node_modules/.bin/tsx');
let dir = '';

type Result = { status: number | null; stdout: string; stderr: string };

function cli(...args: string[]): Result {
  const c = cliCommand(args);
  const r = spawnSync(c.file, c.args, { cwd: dir, encoding: 'utf8', timeout: 120_000 });
  return { status: r.status, stdout: r.stdout, stderr: r.stderr };
}

/** The CLI as package.json's "cli" script starts it. */
function shippedCli(...args: string[]): Result {
  const r = spawnSync(SHIPPED_TSX, [CLI_MAIN, ...args], { cwd: dir, encoding: 'utf8', timeout: 120_000 });
  return { status: r.status, stdout: r.stdout, stderr: r.stderr };
}

/** A genome file whose CPPN expresses every substrate link with weight 0.05. */
function leadInGenomeFileText(): string {
  const neuron = (id: number, type: 1 | 2 | 4) => ({
    id,
    type,
    splitY: type === 4 ? 1 : 0,
    activation: Activation.Linear,
    a: 1,
    b: 0,
    timeConstant: 0,
    bias: 0,
  });
  const genome = {
    id: 1,
    neurons: [1, 2, 3, 4, 5, 6].map((i) => neuron(i, 1)).concat([neuron(7, 2), neuron(8, 4), neuron(9, 4)]),
    links: [
      { innovation: 1, from: 7, to: 8, weight: 1, recurrent: false },
      { innovation: 2, from: 7, to: 9, weight: 0.05, recurrent: false },
    ],
  };
  const provenance = { generation: 0, fitness: null, source: 'test' };
  return formatGenomeFile(
    makeGenomeFile({ genome, substrate: THESIS_SUBSTRATE, controller: THESIS_WALKER_CONTROLLER_SETTINGS, provenance }),
  );
}

beforeAll(() => {
  dir = mkdtempSync(join(tmpdir(), 'spider-cli-'));
});

describe('train: bad arguments stop before any work', () => {
  it.each([
    [['--task', 'fly', '--out', 'x.json'], /unknown task 'fly'.*stand, walk/],
    [['--task', 'walk', '--population', '0', '--out', 'x.json'], /--population must be an integer from 2/],
    [['--task', 'walk'], /--out FILE is required/],
    [['--task', 'walk', '--out', 'x.json', '--bogus'], /Unknown option '--bogus'/],
    [['--task', 'walk', '--out', 'x.json', '--resume', 'missing.json'], /no such file 'missing.json'/],
    [['--task', 'walk', '--out', 'x.json', '--recipe', 'mine'], /unknown recipe 'mine'; known recipes: ours, thesis/],
    [
      ['--task', 'walk', '--out', 'x.json', '--recipe', 'ours', '--settings', 'a.json'],
      /--settings and --recipe are alternatives/,
    ],
  ])('%j', (args, message) => {
    const r = cli('train', ...args);
    expect(r.status).toBe(2);
    expect(r.stderr).toMatch(message);
    expect(existsSync(join(dir, 'x.json'))).toBe(false);
  });

  it('rejects a checkpoint of another version, and a truncated one, naming the problem', () => {
    writeFileSync(
      join(dir, 'old.json'),
      JSON.stringify({ format: 'spider-evolution/checkpoint', version: 99, settings: {}, population: {}, history: [] }),
    );
    expect(cli('train', '--resume', 'old.json', '--out', 'y.json').stderr).toMatch(/version/);
    writeFileSync(join(dir, 'cut.json'), '{"format": "spider-evolution/checkpoint", "vers');
    expect(cli('train', '--resume', 'cut.json', '--out', 'y.json').stderr).toMatch(/not valid JSON.*truncated/);
    expect(existsSync(join(dir, 'y.json'))).toBe(false);
  });

  it('refuses a settings file with a key it does not know, naming the file and the key', () => {
    writeFileSync(join(dir, 'typo.settings.json'), JSON.stringify({ evalution: { trials: 2 } }));
    const r = cli('train', '--task', 'walk', '--settings', 'typo.settings.json', '--out', 'x.json');
    expect(r.status).toBe(2);
    expect(r.stderr).toMatch(/--settings typo\.settings\.json: unknown setting 'evalution'; known: .*evaluation/);
    expect(existsSync(join(dir, 'x.json'))).toBe(false);
  });
});

describe('train and replay, end to end', () => {
  it('writes champion, checkpoint and log; resumes; refuses a checkpoint of another task', () => {
    // The first run through the shipped entry (tsx), so that what users start stays covered.
    const r = shippedCli(
      'train',
      '--task',
      'walk',
      '--population',
      '6',
      '--generations',
      '1',
      '--seconds',
      '0.2',
      '--workers',
      '0',
      '--out',
      'w.json',
    );
    expect(r.stderr).toMatch(/done: 1 generations/);
    expect(r.status).toBe(0);
    const champion = JSON.parse(readFileSync(join(dir, 'w.json'), 'utf8'));
    expect(champion.format).toBe('spider-evolution/genome');
    expect(champion.task.task).toBe('walk');
    const log = readFileSync(join(dir, 'w.log.jsonl'), 'utf8')
      .trim()
      .split('\n')
      .map((l) => JSON.parse(l));
    expect(log).toHaveLength(1);
    expect(log[0]).toMatchObject({ generation: 0, episodes: 6 });
    expect(log[0].evalSeconds).toBeGreaterThan(0);

    const wrong = cli(
      'train',
      '--resume',
      'w.checkpoint.json',
      '--task',
      'stand',
      '--out',
      'w.json',
      '--generations',
      '2',
    );
    expect(wrong.status).toBe(2);
    expect(wrong.stderr).toMatch(/a 'walk' run, not 'stand'/);

    const resumed = cli(
      'train',
      '--resume',
      'w.checkpoint.json',
      '--out',
      'w.json',
      '--generations',
      '2',
      '--workers',
      '0',
    );
    expect(resumed.status).toBe(0);
    const resumedLog = readFileSync(join(dir, 'w.log.jsonl'), 'utf8').trim().split('\n');
    expect(resumedLog).toHaveLength(2);
    // The generation before the resume keeps its line as logged, wall time and all.
    expect(JSON.parse(resumedLog[0]!)).toEqual(log[0]);
    expect(JSON.parse(resumedLog[1]!).evalSeconds).toBeGreaterThan(0);

    const replayCommand = cliCommand(['replay', 'w.json', '--seconds', '0.5', '--json']);
    const replay = JSON.parse(execFileSync(replayCommand.file, replayCommand.args, { cwd: dir, encoding: 'utf8' }));
    for (const key of [
      'distance_z',
      'distance_z_at_15s',
      'max_abs_x',
      'fell',
      'vital_contact_s',
      'fitness',
      'upright_s',
      'drift',
    ]) {
      expect(replay).toHaveProperty(key);
    }
    expect(replay.seconds).toBeCloseTo(0.5, 6);
  });

  it('trains with a lead-in read from a genome file path in --settings, and names a bad one', () => {
    writeFileSync(join(dir, 'lead-walker.json'), leadInGenomeFileText());
    writeFileSync(
      join(dir, 'lead.settings.json'),
      JSON.stringify({
        evaluation: {
          trials: 2,
          aggregate: 'min',
          leadIn: { controller: { genomeFile: 'lead-walker.json' }, minSeconds: 0.1, maxSeconds: 0.3 },
        },
      }),
    );
    const r = cli(
      'train',
      '--task',
      'stand',
      '--population',
      '4',
      '--generations',
      '1',
      '--seconds',
      '0.2',
      '--workers',
      '0',
      '--settings',
      'lead.settings.json',
      '--out',
      's.json',
    );
    expect(r.stderr).toMatch(/done: 1 generations/);
    expect(r.status).toBe(0);
    const checkpoint = JSON.parse(readFileSync(join(dir, 's.checkpoint.json'), 'utf8'));
    expect(checkpoint.settings.evaluation.leadIn.controller.genomeFile.format).toBe('spider-evolution/genome');
    writeFileSync(join(dir, 'broken-lead.json'), '{"format": "spider-evolution/genome", "version": 1}');
    writeFileSync(
      join(dir, 'bad-lead.settings.json'),
      JSON.stringify({
        evaluation: { leadIn: { controller: { genomeFile: 'broken-lead.json' }, minSeconds: 0.1, maxSeconds: 0.3 } },
      }),
    );
    const bad = cli(
      'train',
      '--task',
      'stand',
      '--population',
      '4',
      '--generations',
      '1',
      '--workers',
      '0',
      '--settings',
      'bad-lead.settings.json',
      '--out',
      'b.json',
    );
    expect(bad.status).toBe(2);
    expect(bad.stderr).toMatch(
      /evaluation\.leadIn\.controller\.genomeFile: .*broken-lead\.json[\s\S]*genome: Invalid input/,
    );
    expect(existsSync(join(dir, 'b.json'))).toBe(false);
  });

  it('inlines every genome file path of a lead-in sequence, naming a bad one by its index', () => {
    writeFileSync(join(dir, 'lead-walker.json'), leadInGenomeFileText());
    const seq = (file: string) => ({
      evaluation: {
        leadIn: [
          { controller: 'self', minSeconds: 0.1, maxSeconds: 0.2 },
          { controller: { genomeFile: file }, minSeconds: 0.1, maxSeconds: 0.2 },
        ],
      },
    });
    writeFileSync(join(dir, 'seq.settings.json'), JSON.stringify(seq('lead-walker.json')));
    const r = cli(
      'train',
      '--task',
      'walk',
      '--population',
      '4',
      '--generations',
      '1',
      '--seconds',
      '0.2',
      '--workers',
      '0',
      '--settings',
      'seq.settings.json',
      '--out',
      'q.json',
    );
    expect(r.status).toBe(0);
    const lead = JSON.parse(readFileSync(join(dir, 'q.checkpoint.json'), 'utf8')).settings.evaluation.leadIn;
    expect(lead[0].controller).toBe('self');
    expect(lead[1].controller.genomeFile.format).toBe('spider-evolution/genome');
    writeFileSync(join(dir, 'seq-bad.settings.json'), JSON.stringify(seq('missing.json')));
    const bad = cli(
      'train',
      '--task',
      'walk',
      '--population',
      '4',
      '--generations',
      '1',
      '--workers',
      '0',
      '--settings',
      'seq-bad.settings.json',
      '--out',
      'qb.json',
    );
    expect(bad.status).toBe(2);
    expect(bad.stderr).toMatch(/evaluation\.leadIn\.1\.controller\.genomeFile: no such file/);
  });

  it("--recipe ours trains on the recipe's overrides and stages, and cannot change a resumed run", () => {
    const r = cli(
      'train',
      '--task',
      'walk',
      '--recipe',
      'ours',
      '--population',
      '4',
      '--generations',
      '1',
      '--seconds',
      '0.2',
      '--seed',
      '3',
      '--workers',
      '0',
      '--out',
      'r.json',
    );
    expect(r.stderr).toMatch(/done: 1 generations/);
    expect(r.status).toBe(0);
    const json = recipeOverrides('walk', 'ours');
    const checkpoint = JSON.parse(readFileSync(join(dir, 'r.checkpoint.json'), 'utf8'));
    const expected = defaultRunSettings('walk', {
      ...json,
      seed: 3,
      populationSize: 4,
      task: { ...json.task, seconds: 0.2 },
    });
    expect(checkpoint.settings).toEqual(JSON.parse(JSON.stringify(expected)));
    expect(checkpoint.stages).toEqual({
      plan: JSON.parse(JSON.stringify(recipeStages('walk', 'ours'))),
      index: 0,
      enteredAt: 0,
    });
    const resumed = cli(
      'train',
      '--resume',
      'r.checkpoint.json',
      '--recipe',
      'thesis',
      '--generations',
      '2',
      '--out',
      'r.json',
    );
    expect(resumed.status).toBe(2);
    expect(resumed.stderr).toMatch(/--recipe cannot change a resumed run/);
  });

  it('--settings with stages: moves on by its rules, inlines stage lead-in paths, logs the stage; refuses --next-stage', () => {
    writeFileSync(join(dir, 'staged-lead.json'), leadInGenomeFileText());
    writeFileSync(
      join(dir, 'staged.settings.json'),
      JSON.stringify({
        task: { seconds: 0.2, preparationSeconds: 0.2 },
        stages: [
          { name: 'short', until: { maxGenerations: 1 } },
          {
            name: 'led',
            task: { seconds: 0.3 },
            evaluation: {
              leadIn: { controller: { genomeFile: 'staged-lead.json' }, minSeconds: 0.1, maxSeconds: 0.2 },
            },
            until: { maxGenerations: 5 },
          },
          { name: 'last', task: { seconds: 0.25 } },
        ],
      }),
    );
    const args = ['--population', '4', '--generations', '2', '--seed', '3', '--workers', '0', '--out', 'st.json'];
    const r = cli('train', '--task', 'walk', '--settings', 'staged.settings.json', ...args);
    expect(r.stderr).toMatch(
      /stage 1 'short' ends after generation 0 \(1 generations in the stage\); stage 2\/3 'led' begins/,
    );
    expect(r.status).toBe(0);
    const log = readFileSync(join(dir, 'st.log.jsonl'), 'utf8')
      .trim()
      .split('\n')
      .map((l) => JSON.parse(l));
    expect(log.map((l) => l.stage)).toEqual([
      { index: 0, name: 'short', ended: '1 generations in the stage' },
      { index: 1, name: 'led' },
    ]);
    expect(log[1].bestSummary.seconds).toBeCloseTo(0.3, 6);
    const checkpoint = JSON.parse(readFileSync(join(dir, 'st.checkpoint.json'), 'utf8'));
    expect(checkpoint.stages).toMatchObject({ index: 1, enteredAt: 1 });
    expect(checkpoint.settings.task.seconds).toBe(0.3);
    expect(checkpoint.stages.plan[1].evaluation.leadIn.controller.genomeFile.format).toBe('spider-evolution/genome');
    writeFileSync(join(dir, 'later.json'), JSON.stringify({ task: { seconds: 1 } }));
    const refused = cli(
      'train',
      '--resume',
      'st.checkpoint.json',
      '--next-stage',
      'later.json',
      '--generations',
      '3',
      '--out',
      'st.json',
    );
    expect(refused.status).toBe(2);
    expect(refused.stderr).toMatch(/moves through its recipe's 3 stages by itself \(it is in 'led';/);
    writeFileSync(
      join(dir, 'bad-stages.json'),
      JSON.stringify({ stages: [{ name: 'only', until: { maxGenerations: 2 } }] }),
    );
    const bad = cli('train', '--task', 'walk', '--settings', 'bad-stages.json', ...args);
    expect(bad.status).toBe(2);
    expect(bad.stderr).toMatch(/stages\[0\]\.until: the last stage has no until rule/);
  });

  it('--next-stage goes on from a checkpoint under new task and controller settings, forgetting the old champion; refuses other keys', () => {
    const r = cli(
      'train',
      '--task',
      'walk',
      '--population',
      '4',
      '--generations',
      '1',
      '--seconds',
      '0.2',
      '--seed',
      '5',
      '--workers',
      '0',
      '--out',
      'n.json',
    );
    expect(r.status).toBe(0);
    writeFileSync(
      join(dir, 'stage2.json'),
      JSON.stringify({ task: { seconds: 0.3, sidewaysWeight: 2 }, controller: { heading: 'takeover' } }),
    );
    const staged = cli(
      'train',
      '--resume',
      'n.checkpoint.json',
      '--next-stage',
      'stage2.json',
      '--generations',
      '2',
      '--workers',
      '0',
      '--out',
      'n2.json',
    );
    expect(staged.stderr).toMatch(/done: 2 generations/);
    expect(staged.status).toBe(0);
    const checkpoint = JSON.parse(readFileSync(join(dir, 'n2.checkpoint.json'), 'utf8'));
    expect(checkpoint.settings.task).toMatchObject({ task: 'walk', seconds: 0.3, sidewaysWeight: 2 });
    expect(checkpoint.settings.seed).toBe(5);
    expect(checkpoint.settings.controller).toMatchObject({ activationsPerStep: 8, heading: 'takeover' });
    const champion = JSON.parse(readFileSync(join(dir, 'n2.json'), 'utf8'));
    expect(champion.provenance.generation).toBe(1); // found under the new stage, not carried over from generation 0
    expect(champion.task).toMatchObject({ seconds: 0.3, sidewaysWeight: 2 });
    expect(champion.controller.heading).toBe('takeover');
    // A stage cannot resize the population, change the task, nor change what is not a stage's.
    for (const [bad, message] of [
      [{ neat: { populationSize: 9 } }, /stage-bad\.json: a stage cannot change neat\.populationSize \(\d+\)/],
      [{ substrate: {} }, /may change only 'task', 'evaluation', 'controller' and 'neat' \(.*\), not 'substrate'/],
      [{ task: { task: 'stand' } }, /cannot change the task/],
    ] as const) {
      writeFileSync(join(dir, 'stage-bad.json'), JSON.stringify({ task: { seconds: 1 }, ...bad }));
      const refused = cli(
        'train',
        '--resume',
        'n.checkpoint.json',
        '--next-stage',
        'stage-bad.json',
        '--generations',
        '2',
        '--workers',
        '0',
        '--out',
        'n3.json',
      );
      expect(refused.status).toBe(2);
      expect(refused.stderr).toMatch(message);
    }
    // With stages: a curriculum from the checkpoint on, moving on by its rules.
    writeFileSync(
      join(dir, 'stage-plan.json'),
      JSON.stringify({
        task: { seconds: 0.3 },
        stages: [
          { name: 'first', until: { maxGenerations: 1 } },
          { name: 'second', task: { seconds: 0.25 } },
        ],
      }),
    );
    const plan = cli(
      'train',
      '--resume',
      'n.checkpoint.json',
      '--next-stage',
      'stage-plan.json',
      '--generations',
      '3',
      '--workers',
      '0',
      '--out',
      'n4.json',
    );
    expect(plan.stderr).toMatch(/stage 1 'first' ends after generation 1 .*; stage 2\/2 'second' begins/);
    expect(plan.status).toBe(0);
    const planned = JSON.parse(readFileSync(join(dir, 'n4.checkpoint.json'), 'utf8'));
    expect(planned.stages).toMatchObject({ index: 1, enteredAt: 2 });
    expect(planned.settings.task.seconds).toBe(0.25);
    expect(planned.history.map((h: { stage?: { name: string } }) => h.stage?.name)).toEqual([
      undefined,
      'first',
      'second',
    ]);
    expect(cli('train', '--task', 'walk', '--next-stage', 'stage2.json', '--out', 'n3.json').stderr).toMatch(
      /--next-stage goes with --resume/,
    );
    expect(existsSync(join(dir, 'n3.json'))).toBe(false);
  });

  it('replay names a broken genome file and exits non-zero', () => {
    writeFileSync(join(dir, 'broken.json'), '{"format": "spider-evolution/genome", "version": 1}');
    const r = cli('replay', 'broken.json');
    expect(r.status).not.toBe(0);
    expect(r.stderr).toMatch(/genome/);
  });
});
