import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import {
  formatGenomeFile,
  makeGenomeFile,
  parseGenomeFile,
  type GenomeFile,
} from '../../../src/core/genome-io/genome-file';
import { parseAnyGenome } from '../../../src/core/genome-io/load-genome';
import { parseMultineatGenome } from '../../../src/core/genome-io/multineat-genome';
import { THESIS_SUBSTRATE } from '../../../src/core/hyperneat/substrate';
import { THESIS_NEAT_SETTINGS } from '../../../src/core/neat/presets';
import { Rng } from '../../../src/core/rng/rng';
import { randomCppn } from '../cppn/random-cppn';
import { problemsOf as problemsOfPlain } from './problems-of';

const walkerText = readFileSync(new URL('../../fixtures/thesis/WalkingChampion.genome', import.meta.url), 'utf8');
const walker = parseMultineatGenome(walkerText);

function walkerFile(extra: Partial<GenomeFile> = {}): GenomeFile {
  return makeGenomeFile({
    genome: walker,
    substrate: THESIS_SUBSTRATE,
    controller: { activationsPerStep: 8, recurrentState: 'flush' },
    task: { kind: 'walk', seconds: 30, nested: { a: [1, 2, { b: null }] } },
    neat: { ...THESIS_NEAT_SETTINGS, populationSize: 150 },
    seed: 7,
    provenance: {
      created: '2017-06-01T12:00:00Z',
      generation: 0,
      fitness: 2.5,
      source: 'thesis WalkingChampion',
      command: 'import',
    },
    ...extra,
  });
}

const problemsOf = (text: string) => problemsOfPlain(() => parseGenomeFile(text));

describe('genome file', () => {
  it('save → load → save is byte-identical, and load gives back the same data', () => {
    const text = formatGenomeFile(walkerFile());
    const loaded = parseGenomeFile(text);
    expect(loaded.genome).toEqual(walker);
    expect(loaded.substrate).toEqual(THESIS_SUBSTRATE);
    expect(loaded.task).toEqual(walkerFile().task);
    expect(formatGenomeFile(loaded)).toBe(text);
  });

  it('stores optional sensor settings canonically: save → load → save is byte-identical', () => {
    const text = formatGenomeFile(walkerFile({ sensors: { clockRate: 2 * Math.PI, clock: 'sin-cos' } }));
    const loaded = parseGenomeFile(text);
    expect(loaded.sensors).toEqual({ clock: 'sin-cos', clockRate: 2 * Math.PI });
    expect(formatGenomeFile(loaded)).toBe(text);
    // Canonical key order whatever order the caller wrote; the field sits after the controller.
    expect(text.indexOf('"clock"')).toBeLessThan(text.indexOf('"clockRate"'));
    expect(text.indexOf('"controller"')).toBeLessThan(text.indexOf('"sensors"'));
    expect(text.indexOf('"sensors"')).toBeLessThan(text.indexOf('"task"'));
    // Absent stays absent (older files and the thesis's sensors).
    expect('sensors' in parseGenomeFile(formatGenomeFile(walkerFile()))).toBe(false);
  });

  it("stores the controller's outputOrigin only when it is 'rest-pose', and round-trips it", () => {
    const text = formatGenomeFile(
      walkerFile({ controller: { activationsPerStep: 8, recurrentState: 'flush', outputOrigin: 'rest-pose' } }),
    );
    const loaded = parseGenomeFile(text);
    expect(loaded.controller.outputOrigin).toBe('rest-pose');
    expect(formatGenomeFile(loaded)).toBe(text);
    const midRange = formatGenomeFile(
      walkerFile({ controller: { activationsPerStep: 8, recurrentState: 'flush', outputOrigin: 'mid-range' } }),
    );
    expect(midRange).toBe(formatGenomeFile(walkerFile())); // the default leaves older files' bytes alone
    expect(midRange).not.toContain('outputOrigin');
    expect(problemsOf(text.replace('"rest-pose"', '"rest"')).join('\n')).toMatch(/controller\.outputOrigin/);
  });

  it("stores the controller's heading only when it is 'takeover', and round-trips it", () => {
    const text = formatGenomeFile(
      walkerFile({ controller: { activationsPerStep: 8, recurrentState: 'flush', heading: 'takeover' } }),
    );
    expect(parseGenomeFile(text).controller.heading).toBe('takeover');
    expect(formatGenomeFile(parseGenomeFile(text))).toBe(text);
    expect(
      formatGenomeFile(
        walkerFile({ controller: { activationsPerStep: 8, recurrentState: 'flush', heading: 'world' } }),
      ),
    ).toBe(formatGenomeFile(walkerFile()));
    expect(problemsOf(text.replace('"takeover"', '"north"')).join('\n')).toMatch(/controller\.heading/);
  });

  it("stores the controller's yawGain only when it is not 1, and round-trips it", () => {
    const text = formatGenomeFile(
      walkerFile({ controller: { activationsPerStep: 8, recurrentState: 'flush', yawGain: 2 } }),
    );
    expect(parseGenomeFile(text).controller.yawGain).toBe(2);
    expect(formatGenomeFile(parseGenomeFile(text))).toBe(text);
    expect(
      formatGenomeFile(walkerFile({ controller: { activationsPerStep: 8, recurrentState: 'flush', yawGain: 1 } })),
    ).toBe(formatGenomeFile(walkerFile()));
    expect(problemsOf(text.replace('"yawGain": 2', '"yawGain": 0')).join('\n')).toMatch(/controller\.yawGain/);
  });

  it('rejects bad sensor settings by path', () => {
    const json = JSON.parse(formatGenomeFile(walkerFile({ sensors: { clockRate: 6 } })));
    json.sensors.clockRate = -1;
    json.sensors.clock = 'fast';
    json.sensors.colour = 1;
    const problems = problemsOf(JSON.stringify(json));
    expect(problems).toHaveLength(3);
    expect(problems.some((p) => p.startsWith('sensors.clockRate: '))).toBe(true);
    expect(problems.some((p) => p.startsWith('sensors.clock: '))).toBe(true);
    expect(problems).toContain('sensors: Unrecognized key: "colour"');
  });

  it('keeps full double precision of evolved values (random genomes, optional fields absent)', () => {
    const rng = new Rng(41);
    for (let i = 0; i < 20; i++) {
      const genome = {
        ...randomCppn(rng, { inputs: 6, outputs: 2, hidden: rng.int(12), density: 0.3, cycles: rng.int(3) }),
        id: i,
      };
      const f = makeGenomeFile({
        genome,
        substrate: THESIS_SUBSTRATE,
        controller: { activationsPerStep: 4, recurrentState: 'keep' },
        provenance: { created: '2026-12-13T06:00:00.000Z', generation: i, fitness: null, source: 'test' },
      });
      const text = formatGenomeFile(f);
      const back = parseGenomeFile(text);
      expect(back.genome).toEqual(genome);
      expect(formatGenomeFile(back)).toBe(text);
      expect('seed' in back).toBe(false);
    }
  });

  it('is readable: one gene per line', () => {
    const text = formatGenomeFile(walkerFile());
    expect(text).toContain(
      '\n      {"id": 73, "type": 3, "splitY": 0.75, "activation": 8, "a": 5.75398651, "b": 0, "timeConstant": 0, "bias": -0.32738235},\n',
    );
    expect(text).toContain(
      '\n      {"innovation": 2, "from": 2, "to": 8, "weight": -1.35367774, "recurrent": false},\n',
    );
    expect(text.split('\n').every((l) => l.length <= 130)).toBe(true);
  });

  it('reports truncation and malformed JSON with line and column', () => {
    const text = formatGenomeFile(walkerFile());
    const cut = text.slice(0, 500);
    const [p] = problemsOf(cut);
    expect(p).toMatch(/^line \d+, column \d+: truncated JSON/);
    const broken = text.replace('"version": 1,', '"version": 1,,');
    expect(problemsOf(broken)[0]).toMatch(/^line 3, column 16: malformed JSON/);
    const nan = text.replace('"weight": -1.35367774', '"weight": NaN');
    expect(problemsOf(nan)[0]).toMatch(/^line 26, column 55: malformed JSON: expected a value, found "NaN, /);
  });

  it('reports unsupported versions and foreign formats before anything else', () => {
    const json = JSON.parse(formatGenomeFile(walkerFile()));
    expect(problemsOf(JSON.stringify({ ...json, version: 2, junk: 1 }))).toEqual([
      'version: unsupported version 2 (this program reads version 1)',
    ]);
    expect(problemsOf(JSON.stringify({ ...json, format: 'neat-python' }))).toEqual([
      'format: expected "spider-evolution/genome", found "neat-python"',
    ]);
  });

  it('names every schema problem by path: unknown keys, NaN weights, bad types', () => {
    const json = JSON.parse(formatGenomeFile(walkerFile()));
    json.colour = 'red';
    json.genome.links[3].weight = 'NaN';
    json.genome.neurons[2].extra = true;
    json.substrate.links.inputHidden = 1;
    json.controller.activationsPerStep = 0;
    expect(problemsOf(JSON.stringify(json))).toEqual([
      'genome.neurons[2]: Unrecognized key: "extra"',
      'genome.links[3].weight: Invalid input: expected number, received string',
      'substrate.links.inputHidden: Invalid input: expected boolean, received number',
      'controller.activationsPerStep: Too small: expected number to be >=1',
      '(root): Unrecognized key: "colour"',
    ]);
  });

  it('names dangling link ends, duplicate innovations and a CPPN that does not fit', () => {
    const json = JSON.parse(formatGenomeFile(walkerFile()));
    json.genome.links[5].to = 4242;
    json.genome.links[6].innovation = json.genome.links[0].innovation;
    expect(problemsOf(JSON.stringify(json))).toEqual([
      'genome.links[5]: link 13 ends at neuron 4242, which does not exist',
      'genome.links[6]: duplicate innovation 2',
    ]);
    const fit = JSON.parse(formatGenomeFile(walkerFile()));
    for (const layer of ['inputs', 'hidden', 'outputs'])
      fit.substrate[layer] = fit.substrate[layer].map((p: number[]) => [...p, 1]);
    expect(problemsOf(JSON.stringify(fit))).toEqual([
      'genome: the CPPN has 7 inputs (bias included); the substrate needs 9',
    ]);
  });

  it('never writes an invalid file', () => {
    const bad = walkerFile({ seed: -1 });
    expect(() => formatGenomeFile(bad)).toThrow(/seed/);
  });

  it('parseAnyGenome tells the two formats apart', () => {
    expect(parseAnyGenome(walkerText).kind).toBe('multineat');
    const loaded = parseAnyGenome(formatGenomeFile(walkerFile()));
    expect(loaded.kind).toBe('genome-file');
    expect(loaded.genome).toEqual(walker);
  });
});

describe('findJsonSyntaxError', () => {
  it('agrees with JSON.parse on what is valid, and points at the first bad character', async () => {
    const { findJsonSyntaxError } = await import('../../../src/core/genome-io/json-syntax');
    const good = ['{}', '[]', ' {"a": [1, -2.5e3, true, false, null, "x\\"y\\u00e9"]} ', '0', '"s"'];
    for (const t of good) expect(findJsonSyntaxError(t), t).toBeUndefined();
    const cases: [string, number, boolean][] = [
      ['{"a": 1,}', 8, false],
      ['{"a" 1}', 5, false],
      ['[1, 2', 5, true],
      ['{"a": "unterminated', 19, true],
      ['{"a": NaN}', 6, false],
      ['[01]', 2, false],
      ['{} x', 3, false],
    ];
    for (const [t, offset, truncated] of cases) {
      expect(() => JSON.parse(t)).toThrow();
      const e = findJsonSyntaxError(t);
      expect(e?.offset, t).toBe(offset);
      expect(e?.truncated, t).toBe(truncated);
    }
  });
});
