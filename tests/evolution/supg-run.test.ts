// SUPG as a run setting (docs/supg.md), beside ES-HyperNEAT and novelty search: the switch is
// validated and absent by default (so every other run keeps its bytes), the run's CPPNs get the
// time input and the SUPG output, and a champion file of a run with each option — and with all
// three — records how to rebuild its controller, saves byte-identically, passes the checkpoint's
// checks and replays from the file alone to the fitness it was scored with.
import { describe, expect, it } from 'vitest';
import { genomeFileSpec } from '../../src/controllers/controller-spec';
import { formatGenomeFile } from '../../src/core/genome-io/genome-file';
import { parseSupgSettings } from '../../src/core/hyperneat/supg-settings';
import { THESIS_SUBSTRATE } from '../../src/core/hyperneat/substrate';
import { NeuronType } from '../../src/core/neat/genome-types';
import { championFileText } from '../../src/evolution/champion-file';
import { makeCheckpoint, restoreCheckpoint } from '../../src/evolution/checkpoint';
import * as genomeHandler from '../../src/evolution/evaluate-genome';
import { EvolutionRun, evolve } from '../../src/evolution/evolution-run';
import { parseGenomeFile } from '../../src/evolution/genome-files';
import { replayGenome } from '../../src/evolution/replay';
import {
  cppnGenomeInit,
  defaultRunSettings,
  parseRunSettings,
  type RunSettingsOverrides,
} from '../../src/evolution/run-settings';
import { SerialEvaluator } from '../../src/evolution/serial-evaluator';
import { replayInputOf } from '../../src/evolution/walker-bar';

const SHORT = { seconds: 0.5, preparationSeconds: 0.25 };
const NOVELTY = { behaviour: { samples: 5, intervalSeconds: 0.1 }, k: 3, pMin: 0.05, pMinMin: 0.005 };

const BASE = defaultRunSettings('walk') as unknown as Record<string, unknown>;
const parse = (input: Record<string, unknown>) => () => parseRunSettings({ ...BASE, ...input });

describe('run settings: supg', () => {
  it('is absent by default and when false; true fills in the SUPG defaults (foot-contact trigger)', () => {
    const plain = defaultRunSettings('walk');
    expect(Object.keys(plain)).not.toContain('supg');
    expect(defaultRunSettings('walk', { supg: false })).toEqual(plain);
    const on = defaultRunSettings('walk', { supg: true });
    expect(on.supg).toEqual(parseSupgSettings({}));
    expect(on.supg?.trigger).toBe('foot-contact');
    expect(defaultRunSettings('walk', { supg: { periodSeconds: 0.5 } }).supg).toEqual(
      parseSupgSettings({ periodSeconds: 0.5 }),
    );
    expect(parseRunSettings(JSON.parse(JSON.stringify(on)))).toEqual(on);
  });

  it('names every problem, and the one combination that cannot work', () => {
    expect(parse({ supg: 3 })).toThrow(/supg: expected true, false or an object of SUPG settings, got 3/);
    expect(parse({ supg: { period: 1, periodSeconds: 0 } })).toThrow(/supg\.period: unknown setting/);
    expect(parse({ supg: { period: 1, periodSeconds: 0 } })).toThrow(/supg\.periodSeconds: Too small/);
    expect(parse({ supg: { trigger: 'heel' } })).toThrow(/supg\.trigger/);
    expect(parse({ supg: true, method: 'es-hyperneat', esHyperneat: { Leo: true } })).toThrow(
      /esHyperneat\.Leo: not with supg/,
    );
    expect(parse({ supg: true, method: 'es-hyperneat', esHyperneat: {} })).not.toThrow();
  });

  it("gives the run's CPPNs the time input and the SUPG output", () => {
    expect(cppnGenomeInit(THESIS_SUBSTRATE)).toMatchObject({ numInputs: 7, numOutputs: 2 });
    const on = defaultRunSettings('walk', { supg: true, populationSize: 4 });
    expect(cppnGenomeInit(on.substrate, on)).toMatchObject({ numInputs: 8, numOutputs: 3 });
    const g = EvolutionRun.create(on).genomes[0]!;
    const count = (...types: NeuronType[]) => g.neurons.filter((n) => types.includes(n.type)).length;
    expect([count(NeuronType.Input, NeuronType.Bias), count(NeuronType.Output)]).toEqual([8, 3]);
  });
});

const OPTIONS: [string, RunSettingsOverrides][] = [
  ['es-hyperneat', { method: 'es-hyperneat' }],
  ['novelty', { search: 'novelty', novelty: NOVELTY }],
  ['supg', { supg: true }],
  ['all three', { method: 'es-hyperneat', search: 'novelty', novelty: NOVELTY, supg: true }],
];

describe.each(OPTIONS)('a genome file of a run with %s', (name, options) => {
  const settings = defaultRunSettings('walk', { seed: 11, populationSize: 6, task: SHORT, ...options });

  it('saves, loads and replays identically: same bytes, same controller, the recorded fitness', async () => {
    const run = EvolutionRun.create(settings);
    await evolve(run, SerialEvaluator.forHandler(genomeHandler, settings as unknown), { untilGeneration: 1 });
    const champion = run.champion()!;
    const text = championFileText(champion, run.settings, { source: 'test' });
    const file = parseGenomeFile(text);
    expect(formatGenomeFile(file)).toBe(text);
    // The file says how to rebuild its controller, and only what the run used.
    expect(file.method).toBe(settings.method);
    expect(file.esHyperneat).toEqual(settings.esHyperneat);
    expect(file.supg).toEqual(settings.supg);
    expect(Object.keys(JSON.parse(text))).toEqual(
      expect.arrayContaining([...(settings.supg ? ['supg'] : []), ...(settings.method ? ['method'] : [])]),
    );
    if (!settings.supg) expect(text).not.toMatch(/"supg"/);
    // Replayed from the file alone (what `cli replay` runs), twice, and re-scored by the evaluator.
    const replay = replayGenome(replayInputOf(file), SHORT.seconds);
    expect(replay.fitness, name).toBe(champion.fitness);
    expect(replayGenome(replayInputOf(file), SHORT.seconds).summary).toEqual(replay.summary);
    const job = { id: champion.genome.id, generation: champion.generation, genome: file.genome };
    const rescored = genomeHandler.evaluateGenomeWith(genomeHandler.prepareEvaluation(run.settings), job);
    expect(rescored.fitness).toBe(champion.fitness);
    // Drive mode's slots build it from the file with the same network.
    expect(genomeFileSpec('f', file).connections).toBe(rescored.connections);
    // The checkpoint decodes its population as the run does, and carries the switch.
    const restored = restoreCheckpoint(JSON.stringify(makeCheckpoint(run)), 'checkpoint');
    expect(restored.settings).toEqual(run.settings);
  });
});

describe('the SUPG settings a file records are the ones its replay uses', () => {
  it('another trigger or period replays differently; the recorded ones replay the recorded fitness', async () => {
    const settings = defaultRunSettings('walk', { seed: 3, populationSize: 4, task: SHORT, supg: true });
    const run = EvolutionRun.create(settings);
    await evolve(run, SerialEvaluator.forHandler(genomeHandler, settings as unknown), { untilGeneration: 1 });
    const file = parseGenomeFile(championFileText(run.champion()!, run.settings, { source: 'test' }));
    const input = replayInputOf(file);
    const recorded = replayGenome(input, SHORT.seconds);
    expect(recorded.fitness).toBe(run.champion()!.fitness);
    const other = replayGenome(
      { ...input, supg: { ...file.supg, trigger: 'fixed-period', periodSeconds: 0.1 } },
      SHORT.seconds,
    );
    expect(other.summary).not.toEqual(recorded.summary);
  });
});
