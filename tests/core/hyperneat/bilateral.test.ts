import { describe, expect, it } from 'vitest';
import {
  formatGenomeFile,
  genomeFileFromJson,
  makeGenomeFile,
  parseGenomeFile,
} from '../../../src/core/genome-io/genome-file';
import { bilateralProblems } from '../../../src/core/hyperneat/bilateral';
import { SubstrateDecoder } from '../../../src/core/hyperneat/decode';
import { EsSubstrateDecoder } from '../../../src/core/hyperneat/es-decode';
import { THESIS_SUBSTRATE, substrateProblems, type Substrate } from '../../../src/core/hyperneat/substrate';
import { LEG_COUNT } from '../../../src/core/layout/body-grid';
import type { NetworkData } from '../../../src/core/network/network-data';
import { Rng } from '../../../src/core/rng/rng';
import { defaultRunSettings } from '../../../src/evolution/run-settings';
import { randomCppn } from '../cppn/random-cppn';

const BILATERAL: Substrate = { ...THESIS_SUBSTRATE, symmetry: 'bilateral' };

/** A node's mirror image on the thesis grid: the same row and layer, the other side's column. */
function mirrorNode(v: number): number {
  const slot = v % 56;
  const col = slot % LEG_COUNT;
  return v - col + ((col + LEG_COUNT / 2) % LEG_COUNT);
}

/** Every link as "source>target" → weight. */
function links(net: NetworkData): Map<string, number> {
  const m = new Map<string, number>();
  for (let t = 0; t < net.nodeCount; t++)
    for (let k = net.rowStart[t]!; k < net.rowStart[t + 1]!; k++) m.set(`${net.source[k]}>${t}`, net.weight[k]!);
  return m;
}

/** Links whose mirror image is missing or weighs differently. */
function asymmetric(net: NetworkData): number {
  const all = links(net);
  let n = 0;
  for (const [key, w] of all) {
    const [s, t] = key.split('>').map(Number) as [number, number];
    if (all.get(`${mirrorNode(s)}>${mirrorNode(t)}`) !== w) n++;
  }
  return n;
}

describe('a bilateral substrate', () => {
  it('weighs every link as its mirror image, exactly, for any CPPN', () => {
    const rng = new Rng(5);
    const sym = new SubstrateDecoder(BILATERAL);
    const plain = new SubstrateDecoder(THESIS_SUBSTRATE);
    let expressed = 0;
    let plainAsymmetric = 0;
    for (let trial = 0; trial < 6; trial++) {
      const genome = randomCppn(rng, { inputs: 6, outputs: 2, hidden: rng.intBetween(0, 6), density: 0.4 });
      const net = sym.decode(genome);
      expressed += net.source.length;
      expect(asymmetric(net)).toBe(0);
      plainAsymmetric += asymmetric(plain.decode(genome));
    }
    expect(expressed).toBeGreaterThan(1000); // links were made
    expect(plainAsymmetric).toBeGreaterThan(100); // and the plain query does not give this by itself
  });

  it('is the plain query for links out of the right side (x > 0), and its mirror image for the rest', () => {
    const genome = randomCppn(new Rng(9), { inputs: 6, outputs: 2, hidden: 4, density: 0.5 });
    const sym = links(new SubstrateDecoder(BILATERAL).decode(genome));
    const plain = links(new SubstrateDecoder(THESIS_SUBSTRATE).decode(genome));
    let compared = 0;
    for (const [key, w] of plain) {
      const [s, t] = key.split('>').map(Number) as [number, number];
      if ((s % 56) % LEG_COUNT >= LEG_COUNT / 2) {
        expect(sym.get(key)).toBe(w); // sources at x > 0: |x| = x and x_t · 1 = x_t
        compared++;
      } else expect(sym.get(`${mirrorNode(s)}>${mirrorNode(t)}`)).toBe(w);
    }
    expect(compared).toBeGreaterThan(0);
  });

  it('needs every node off the midline and its mirror image in the same layer', () => {
    expect(substrateProblems(BILATERAL)).toEqual([]);
    const odd: Substrate = {
      ...BILATERAL,
      inputs: [
        [0, 1, -1],
        [0.5, 1, -1],
      ],
      hidden: [],
      outputs: [
        [-0.5, 0, 1],
        [0.5, 0.2, 1],
      ],
    };
    const problems = substrateProblems(odd);
    expect(problems).toContainEqual(expect.stringMatching(/^inputs\[0\]: on the midline/));
    expect(problems).toContainEqual(expect.stringMatching(/^inputs\[1\]: no mirror image \(x = -0.5\)/));
    expect(problems).toContainEqual(expect.stringMatching(/^outputs\[0\]: no mirror image/));
    expect(() => new SubstrateDecoder(odd)).toThrow(/midline/);
    expect(() => new EsSubstrateDecoder(BILATERAL)).toThrow(/ES-HyperNEAT places hidden nodes of its own/);
  });

  it('goes with the bilateral input layout, the fixed substrate and the normalised sin-cos sensors', () => {
    const both = { substrate: { symmetry: 'bilateral' as const }, controller: { inputLayout: 'bilateral' as const } };
    expect(bilateralProblems(both)).toEqual([]);
    expect(bilateralProblems({})).toEqual([]);
    expect(bilateralProblems({ substrate: both.substrate })).toEqual([
      expect.stringMatching(/^controller\.inputLayout: must be 'bilateral'/),
    ]);
    expect(bilateralProblems({ controller: both.controller })).toEqual([
      expect.stringMatching(/^substrate\.symmetry: must be 'bilateral'/),
    ]);
    const wrong = bilateralProblems({
      ...both,
      method: 'es-hyperneat',
      supg: {},
      sensors: { attitude: 'thesis-raw', clock: 'constant' },
    });
    expect(wrong.map((p) => p.split(':')[0])).toEqual(['method', 'supg', 'sensors.attitude', 'sensors.clock']);
    // Run settings say so before a run starts.
    expect(() => defaultRunSettings('walk', { substrate: { symmetry: 'bilateral' } })).toThrow(
      /controller\.inputLayout: must be 'bilateral'/,
    );
    const ok = defaultRunSettings('walk', { substrate: both.substrate, controller: both.controller });
    expect([ok.substrate.symmetry, ok.controller.inputLayout]).toEqual(['bilateral', 'bilateral']);
  });
});

describe('a bilateral genome file', () => {
  const genome = randomCppn(new Rng(2), { inputs: 6, outputs: 2, hidden: 2, density: 0.5 });
  const file = makeGenomeFile({
    genome,
    substrate: BILATERAL,
    controller: { activationsPerStep: 8, recurrentState: 'flush', inputLayout: 'bilateral' },
    provenance: { generation: 3, fitness: 1, source: 'test' },
  });

  it('keeps both switches through save and load', () => {
    const back = parseGenomeFile(formatGenomeFile(file), 'w.json');
    expect(back.substrate.symmetry).toBe('bilateral');
    expect(back.controller.inputLayout).toBe('bilateral');
  });

  it('is refused, naming the field, with one switch and not the other', () => {
    const json = JSON.parse(formatGenomeFile(file));
    delete json.controller.inputLayout;
    expect(() => genomeFileFromJson(json, 'w.json')).toThrow(/w\.json.*controller\.inputLayout: must be 'bilateral'/s);
  });
});
