// Lead-in evaluation (switch robustness): settings validated by field, the lead-in's length drawn
// per trial from the evaluation seed, the same results serially and in worker threads, and the
// first trials started as a replay does when asked.
import { afterAll, describe, expect, it } from 'vitest';
import { Activation } from '../../src/core/cppn/activation';
import { makeGenomeFile, type GenomeFile } from '../../src/core/genome-io/genome-file';
import { THESIS_WALKER_CONTROLLER_SETTINGS } from '../../src/core/hyperneat/controller-settings';
import { NetworkController } from '../../src/controllers/network-controller';
import { THESIS_SUBSTRATE } from '../../src/core/hyperneat/substrate';
import type { GenomeData } from '../../src/core/neat/genome-types';
import * as genomeHandler from '../../src/evolution/evaluate-genome';
import {
  evaluateGenomeWith,
  prepareEvaluation,
  type GenomeEvaluation,
  type GenomeJob,
} from '../../src/evolution/evaluate-genome';
import { championFileText } from '../../src/evolution/champion-file';
import { parseGenomeFile } from '../../src/evolution/genome-files';
import { replayGenome } from '../../src/evolution/replay';
import { replayInputOf } from '../../src/evolution/walker-bar';
import { createNodeWorkerPool } from '../../src/evolution/node-worker-endpoint';
import { defaultRunSettings, parseRunSettings, type RunSettings } from '../../src/evolution/run-settings';
import { SerialEvaluator } from '../../src/evolution/serial-evaluator';
import type { LeadInOptions } from '../../src/sim/episode';

/** A CPPN expressing every link with one weight (bias → link output 1, bias → weight output w). */
function uniformCppn(id: number, w: number): GenomeData {
  const neuron = (nid: number, type: 1 | 2 | 4, activation: number) => ({
    id: nid,
    type,
    splitY: type === 4 ? 1 : 0,
    activation,
    a: 1,
    b: 0,
    timeConstant: 0,
    bias: 0,
  });
  return {
    id,
    neurons: [1, 2, 3, 4, 5, 6]
      .map((i) => neuron(i, 1, Activation.Linear))
      .concat([neuron(7, 2, Activation.Linear), neuron(8, 4, Activation.Linear), neuron(9, 4, Activation.Linear)]),
    links: [
      { innovation: 1, from: 7, to: 8, weight: 1, recurrent: false },
      { innovation: 2, from: 7, to: 9, weight: w, recurrent: false },
    ],
  };
}
const walkerFile: GenomeFile = makeGenomeFile({
  genome: uniformCppn(7, 0.05),
  substrate: THESIS_SUBSTRATE,
  controller: THESIS_WALKER_CONTROLLER_SETTINGS,
  sensors: { clockRate: 6 },
  provenance: { generation: 0, fitness: null, source: 'test' },
});
const TINY = { seconds: 0.25, preparationSeconds: 0.1 };
const LEAD = { minSeconds: 0.1, maxSeconds: 0.5 };
const jobs: GenomeJob[] = [1, 2, 3].map((id) => ({ id, generation: 2, genome: uniformCppn(id, 0.01 * id) }));
const evaluators: { close(): Promise<void> }[] = [];
afterAll(async () => {
  await Promise.all(evaluators.map((e) => e.close()));
});

function settingsWith(leadIn: unknown, trials = 3): RunSettings {
  return defaultRunSettings('stand', {
    seed: 11,
    task: TINY,
    evaluation: { trials, aggregate: 'min', leadIn: leadIn as never },
  });
}

describe('run settings: evaluation.leadIn', () => {
  it('defaults to none and keeps scripted and genome-file lead-ins', () => {
    expect(defaultRunSettings('walk').evaluation.leadIn).toBeNull();
    expect(settingsWith({ controller: 'sine-gait', ...LEAD }).evaluation.leadIn).toEqual({
      controller: 'sine-gait',
      ...LEAD,
    });
    const viaJson = JSON.parse(JSON.stringify({ controller: { genomeFile: walkerFile }, ...LEAD }));
    const s = settingsWith(viaJson);
    expect(s.evaluation.leadIn).toEqual({ controller: { genomeFile: walkerFile }, ...LEAD });
    // What a worker or a checkpoint gets back parses to the same settings.
    expect(parseRunSettings(JSON.parse(JSON.stringify(s)))).toEqual(s);
  });

  it('names every bad field at once', () => {
    const bad = (leadIn: unknown) => () => settingsWith(leadIn);
    expect(bad({ controller: 'walker', minSeconds: -1, maxSeconds: 2, extra: 1 })).toThrow(
      /evaluation\.leadIn\.controller: expected 'rest-pose', 'sine-gait', 'self' or \{ genomeFile[\s\S]*evaluation\.leadIn\.minSeconds[\s\S]*evaluation\.leadIn: Unrecognized key: "extra"/,
    );
    expect(bad({ controller: 'rest-pose', minSeconds: 3, maxSeconds: 1 })).toThrow(
      /evaluation\.leadIn\.maxSeconds: must be ≥ minSeconds \(3\), got 1/,
    );
    expect(bad({ controller: 'rest-pose' })).toThrow(
      /evaluation\.leadIn\.minSeconds[\s\S]*evaluation\.leadIn\.maxSeconds/,
    );
    const broken = {
      ...walkerFile,
      controller: { activationsPerStep: 0, recurrentState: 'flush' },
      provenance: undefined,
    };
    expect(bad({ controller: { genomeFile: broken }, minSeconds: 2, maxSeconds: 1 })).toThrow(
      /evaluation\.leadIn\.controller\.genomeFile\.controller\.activationsPerStep[\s\S]*evaluation\.leadIn\.controller\.genomeFile\.provenance[\s\S]*evaluation\.leadIn\.maxSeconds/,
    );
    expect(bad({ controller: { genomeFile: walkerFile, label: 'x' }, ...LEAD })).toThrow(
      /evaluation\.leadIn\.controller: expected/,
    );
  });

  it('takes a sequence of up to four segments, each checked by its index, and the candidate itself', () => {
    const seq = [
      { controller: 'self', ...LEAD },
      { controller: { genomeFile: walkerFile }, ...LEAD },
    ];
    const s = settingsWith(JSON.parse(JSON.stringify(seq)));
    expect(s.evaluation.leadIn).toEqual(seq);
    expect(parseRunSettings(JSON.parse(JSON.stringify(s)))).toEqual(s);
    expect(() =>
      settingsWith([
        { controller: 'self', ...LEAD },
        { controller: 'rest-pose', minSeconds: 2, maxSeconds: 1 },
      ]),
    ).toThrow(/evaluation\.leadIn\[1\]\.maxSeconds: must be ≥ minSeconds \(2\)/);
    expect(() => settingsWith([])).toThrow(/evaluation\.leadIn: .*(>=|at least) ?1/i);
    expect(() => settingsWith(Array(5).fill({ controller: 'self', ...LEAD }))).toThrow(
      /evaluation\.leadIn: .*(<=|at most) ?4/i,
    );
  });
});

describe('evaluate-genome with a lead-in', () => {
  it('draws each trial its own lead-in length within [min, max], deterministically', () => {
    const prep = prepareEvaluation(settingsWith({ controller: 'sine-gait', ...LEAD }, 4));
    const a = evaluateGenomeWith(prep, jobs[0]!);
    const lengths = a.trials.map((t) => t.leadInSeconds);
    expect(lengths.every((s) => s >= LEAD.minSeconds - 1e-9 && s <= LEAD.maxSeconds + 1e-9)).toBe(true);
    expect(new Set(lengths).size).toBeGreaterThan(1);
    expect(
      evaluateGenomeWith(prepareEvaluation(settingsWith({ controller: 'sine-gait', ...LEAD }, 4)), jobs[0]!),
    ).toEqual(a);
    // Another generation: other seeds, other lengths.
    const later = evaluateGenomeWith(prep, { ...jobs[0]!, generation: 3 });
    expect(later.trials.map((t) => t.leadInSeconds)).not.toEqual(lengths);
    const none = evaluateGenomeWith(prepareEvaluation(settingsWith(null, 4)), jobs[0]!);
    expect(none.trials.every((t) => t.leadInSeconds === 0)).toBe(true);
    expect(none.trials.map((t) => t.summary)).not.toEqual(a.trials.map((t) => t.summary));
  });

  it('decodes a genome-file lead-in once per prepared evaluation, with its own sensors', () => {
    const prep = prepareEvaluation(settingsWith({ controller: { genomeFile: walkerFile }, ...LEAD }));
    const lead = prep.episodes.leadIn as LeadInOptions;
    expect(lead.controller).toBeInstanceOf(NetworkController);
    expect(lead.sensors).toEqual({ clockRate: 6 });
    const r1 = evaluateGenomeWith(prep, jobs[1]!);
    expect(evaluateGenomeWith(prep, jobs[1]!)).toEqual(r1); // the shared lead-in controller is reset
    const otherClock = makeGenomeFile({ ...walkerFile, sensors: { clockRate: 12 } });
    const r2 = evaluateGenomeWith(
      prepareEvaluation(settingsWith({ controller: { genomeFile: otherClock }, ...LEAD })),
      jobs[1]!,
    );
    expect(r2.trials.map((t) => t.summary)).not.toEqual(r1.trials.map((t) => t.summary));
  });

  it("scores a walker after its own walk and another controller's stand ('self' then a genome file)", () => {
    const seq = [
      { controller: 'self', ...LEAD },
      { controller: { genomeFile: walkerFile }, ...LEAD },
    ];
    const prep = prepareEvaluation(settingsWith(JSON.parse(JSON.stringify(seq)), 2));
    const r = evaluateGenomeWith(prep, jobs[2]!);
    expect(evaluateGenomeWith(prep, jobs[2]!)).toEqual(r);
    expect(
      r.trials.every(
        (t) => t.leadInSeconds >= 2 * LEAD.minSeconds - 1e-9 && t.leadInSeconds <= 2 * LEAD.maxSeconds + 1e-9,
      ),
    ).toBe(true);
    const second = evaluateGenomeWith(
      prepareEvaluation(settingsWith(JSON.parse(JSON.stringify(seq.slice(1))), 2)),
      jobs[2]!,
    );
    expect(r.trials.map((t) => t.summary)).not.toEqual(second.trials.map((t) => t.summary));
  });

  it('gives the same results serially and in worker threads', async () => {
    // The genome-file lead-in: the settings' data is all a worker gets (scripted ones are simpler).
    const settings = settingsWith({ controller: { genomeFile: walkerFile }, ...LEAD }, 2);
    const serial = await SerialEvaluator.forHandler(genomeHandler, settings as unknown).evaluate(jobs);
    const pool = createNodeWorkerPool<GenomeJob, GenomeEvaluation, RunSettings>({
      handler: 'genome',
      context: settings,
      size: 2,
    });
    evaluators.push(pool);
    const pooled = await pool.evaluate(jobs);
    expect(pooled).toEqual(serial);
    expect([...serial.values()].every((o) => o.ok && o.result.trials.every((t) => t.leadInSeconds > 0))).toBe(true);
  });
});

describe('evaluation.trialsWithoutLeadIn', () => {
  const walkWith = (bare: number | undefined, trials = 3) =>
    defaultRunSettings('walk', {
      seed: 5,
      task: TINY,
      evaluation: {
        trials,
        aggregate: 'min',
        leadIn: { controller: 'sine-gait', ...LEAD },
        ...(bare !== undefined ? { trialsWithoutLeadIn: bare } : {}),
      },
    });

  it('starts the first trials as a replay of the genome file does, the rest after the lead-in', () => {
    const settings = walkWith(1);
    const r = evaluateGenomeWith(prepareEvaluation(settings), jobs[0]!);
    expect(r.trials.map((t) => t.leadInSeconds > 0)).toEqual([false, true, true]);
    // The trials after it are the ones a run without the setting scores.
    const led = evaluateGenomeWith(prepareEvaluation(walkWith(undefined)), jobs[0]!);
    expect(r.trials.slice(1)).toEqual(led.trials.slice(1));
    expect(r.trials[0]!.summary).not.toEqual(led.trials[0]!.summary);
    // The first is the walk bar's start: the champion file's own replay.
    const file = parseGenomeFile(
      championFileText({ genome: jobs[0]!.genome, fitness: 0, generation: 2 }, settings, { source: 'test' }),
      'test',
    );
    expect(replayGenome(replayInputOf(file), TINY.seconds).summary).toEqual(r.trials[0]!.summary);
  });

  it('is checked against trials and left out of settings that do not set it', () => {
    expect(() => walkWith(4)).toThrow(/evaluation\.trialsWithoutLeadIn: must be ≤ trials \(3\), got 4/);
    expect(() => walkWith(0)).toThrow(/evaluation\.trialsWithoutLeadIn/);
    expect(JSON.stringify(walkWith(undefined))).not.toContain('trialsWithoutLeadIn');
    const s = walkWith(2);
    expect(parseRunSettings(JSON.parse(JSON.stringify(s)))).toEqual(s);
  });
});
