/**
 * Our ES-HyperNEAT decoder against networks recorded from the real MultiNEAT 0.12
 * (tests/reference/make_es_reference.py; regenerate by hand, see its header).
 *
 * Neurons are compared by identity, not index: input k, output k, or a hidden neuron by its
 * coordinates (MultiNEAT numbers its hidden neurons in hash-map order, ours in order of discovery;
 * the fixture holds the coordinates of each of its indices). Its links are de-duplicated first
 * (from IterationLevel 3 it explores every neuron again and adds each link twice).
 * With queryLayout 'multineat' and 8 CPPN activations per query, two comparisons per case, both of
 * one exploration (the decoder's prune is keepInputOutputPaths on what it found):
 * - everything we find (prune: false), cleaned as MultiNEAT's Clean_Net cleans, against its whole
 *   network: every hidden neuron it found (linked or not) and every link it kept;
 * - what the decoder returns (links on input-to-output paths) against MultiNEAT's links reduced to
 *   those paths (its Clean_Net also keeps dead-end cycles, which the paper drops).
 * Hidden points must be equal exactly (both sides halve the same doubles); weights within 1e-9
 * relative: our CPPN's exp and sin are not libm's to the last ulp (the largest difference here is 7e-15).
 */
import { readFileSync } from 'node:fs';
import { gunzipSync } from 'fflate';
import { describe, expect, it } from 'vitest';
import {
  MULTINEAT_ES_ACTIVATIONS,
  EsSubstrateDecoder,
  keepInputOutputPaths,
  type EsNetworkData,
} from '../../../src/core/hyperneat/es-decode';
import { parseEsSettings, type EsSettingsInput } from '../../../src/core/hyperneat/es-settings';
import type { Substrate } from '../../../src/core/hyperneat/substrate';
import type { GenomeData } from '../../../src/core/neat/genome-types';
import { connectionCount, networkProblems } from '../../../src/core/network/network-data';

interface Case {
  name: string;
  genome: GenomeData;
  substrate: Substrate;
  params: EsSettingsInput;
  multineat: {
    hidden: number;
    listed_coordinates_match_indices: boolean;
    hidden_points: string;
    links: { count: number; distinct: number; source: string; target: string; weight: string };
  };
}

const doc = JSON.parse(
  new TextDecoder().decode(
    gunzipSync(readFileSync(new URL('../../fixtures/es-hyperneat/multineat-es-reference.json.gz', import.meta.url))),
  ),
) as { multineat: string; cppn_activations: number; defaults: Record<string, unknown>; cases: Case[] };

function typed<T>(b64: string, make: (b: ArrayBuffer) => T): T {
  const buf = Buffer.from(b64, 'base64');
  return make(buf.buffer.slice(buf.byteOffset, buf.byteOffset + buf.byteLength));
}

/** A link between two neurons named by identity: i<k>, o<k> or h(x,y,z). */
interface Link {
  s: string;
  t: string;
  w: number;
}
/** A network by identity: "source>target" → link, and its hidden neurons. */
interface Keyed {
  links: Map<string, Link>;
  hidden: Set<string>;
}

const pointKey = (p: ArrayLike<number>, at: number): string => `h(${p[at]},${p[at + 1]},${p[at + 2]})`;
const isHidden = (n: string): boolean => n.startsWith('h');

/** MultiNEAT's network by identity (each link once: duplicates must agree exactly). */
function multineatKeyed(c: Case): Keyed & { duplicates: number } {
  const ni = c.substrate.inputs.length;
  const no = c.substrate.outputs.length;
  const points = typed(c.multineat.hidden_points, (b) => new Float64Array(b));
  const name = (v: number): string =>
    v < ni ? `i${v}` : v < ni + no ? `o${v - ni}` : pointKey(points, 3 * (v - ni - no));
  const source = typed(c.multineat.links.source, (b) => new Int16Array(b));
  const target = typed(c.multineat.links.target, (b) => new Int16Array(b));
  const weight = typed(c.multineat.links.weight, (b) => new Float64Array(b));
  const links = new Map<string, Link>();
  let duplicates = 0;
  const unequal: string[] = [];
  source.forEach((s, e) => {
    const key = `${name(s)}>${name(target[e]!)}`;
    const seen = links.get(key);
    if (seen) {
      duplicates++;
      if (seen.w !== weight[e]) unequal.push(key);
    } else links.set(key, { s: name(s), t: name(target[e]!), w: weight[e]! });
  });
  expect(unequal, `${c.name}: duplicate links with other weights`).toEqual([]);
  const hidden = new Set(Array.from({ length: c.multineat.hidden }, (_, h) => pointKey(points, 3 * h)));
  expect(hidden.size, `${c.name}: hidden points are distinct`).toBe(c.multineat.hidden);
  return { links, hidden, duplicates };
}

/** The links on input-to-output paths and the hidden neurons they touch. */
function onPaths(net: Keyed): Keyed {
  const fwd = closure(net.links, (n) => n.startsWith('i'), true);
  const bwd = closure(net.links, (n) => n.startsWith('o'), false);
  const links = new Map([...net.links].filter(([, l]) => fwd.has(l.s) && bwd.has(l.t)));
  const hidden = new Set([...links.values()].flatMap((l) => [l.s, l.t]).filter(isHidden));
  return { links, hidden };
}

/** Nodes reachable from the start nodes, along the links (forward) or against them. */
function closure(links: Map<string, Link>, start: (n: string) => boolean, forward: boolean): Set<string> {
  const next = new Map<string, string[]>();
  const seen = new Set<string>();
  for (const { s, t } of links.values()) {
    const [a, b] = forward ? [s, t] : [t, s];
    const list = next.get(a);
    if (list) list.push(b);
    else next.set(a, [b]);
    for (const n of [s, t]) if (start(n)) seen.add(n);
  }
  const stack = [...seen];
  while (stack.length > 0) {
    for (const b of next.get(stack.pop()!) ?? []) {
      if (!seen.has(b)) {
        seen.add(b);
        stack.push(b);
      }
    }
  }
  return seen;
}

/**
 * MultiNEAT's Clean_Net, as its Genome.cpp describes it: until nothing changes, drop the links into
 * a neuron without outgoing links or out of a neuron without incoming ones (self-links do not
 * count; inputs and outputs always pass). Neurons stay.
 */
function cleanNet(net: Keyed): Keyed {
  let links = [...net.links];
  for (;;) {
    const hasOut = new Set<string>();
    const hasIn = new Set<string>();
    for (const [, l] of links) {
      if (l.s === l.t) continue;
      hasOut.add(l.s);
      hasIn.add(l.t);
    }
    const kept = links.filter(([, l]) => (!isHidden(l.t) || hasOut.has(l.t)) && (!isHidden(l.s) || hasIn.has(l.s)));
    if (kept.length === links.length) return { links: new Map(kept), hidden: net.hidden };
    links = kept;
  }
}

function oursKeyed(net: EsNetworkData): Keyed {
  expect(net.dims).toBe(3);
  const { inputCount: ni, outputCount: no } = net;
  const name = (v: number): string => (v < ni ? `i${v}` : v < ni + no ? `o${v - ni}` : pointKey(net.points, 3 * v));
  const links = new Map<string, Link>();
  for (let t = 0; t < net.nodeCount; t++) {
    for (let e = net.rowStart[t]!; e < net.rowStart[t + 1]!; e++) {
      const l = { s: name(net.source[e]!), t: name(t), w: net.weight[e]! };
      links.set(`${l.s}>${l.t}`, l);
    }
  }
  expect(links.size, 'each link once').toBe(net.rowStart[net.nodeCount]);
  const hidden = new Set<string>();
  for (let v = ni + no; v < net.nodeCount; v++) hidden.add(name(v));
  expect(hidden.size, 'each hidden point once').toBe(net.nodeCount - ni - no);
  return { links, hidden };
}

/** Same hidden neurons, same links, weights within 1e-9 relative; returns the largest difference. */
function expectSame(ours: Keyed, theirs: Keyed, what: string): number {
  expect([...ours.hidden].sort(), what).toEqual([...theirs.hidden].sort());
  expect([...ours.links.keys()].sort(), what).toEqual([...theirs.links.keys()].sort());
  let worst = 0;
  for (const [key, l] of theirs.links)
    worst = Math.max(worst, Math.abs(ours.links.get(key)!.w - l.w) / Math.max(1, Math.abs(l.w)));
  expect(worst, what).toBeLessThanOrEqual(1e-9);
  return worst;
}

function emulated(c: Case, prune = true): EsNetworkData {
  const dec = new EsSubstrateDecoder(c.substrate, { ...c.params, queryLayout: 'multineat' });
  return dec.decode(c.genome, { fixedActivations: MULTINEAT_ES_ACTIVATIONS }, { prune });
}

describe(`ES-HyperNEAT against MultiNEAT ${doc.multineat}`, () => {
  it('our settings’ defaults are MultiNEAT’s', () => {
    const ours = parseEsSettings({});
    for (const [k, v] of Object.entries(doc.defaults)) expect(ours[k as keyof typeof ours], k).toBe(v);
    expect(ours.LinkThreshold).toBe(0.2); // hard-coded in MultiNEAT's BuildESHyperNEATPhenotype
    expect(doc.cppn_activations).toBe(MULTINEAT_ES_ACTIVATIONS);
  });

  it('holds the cases the script promises, with MultiNEAT’s quirks on show', () => {
    const names = doc.cases.map((c) => c.name);
    for (const n of ['thesis-walking', 'thesis-standing', 'thesis-walking-iteration-3', 'thesis-walking-leo'])
      expect(names).toContain(n);
    expect(doc.cases.length).toBeGreaterThanOrEqual(20);
    // hash-map order: the coordinates MultiNEAT lists are not those of the neurons its links number
    const walker = doc.cases.find((c) => c.name === 'thesis-walking')!;
    expect(walker.multineat.listed_coordinates_match_indices).toBe(false);
    const thrice = doc.cases.find((c) => c.name === 'thesis-walking-iteration-3')!;
    expect(thrice.multineat.links.distinct).toBeLessThan(thrice.multineat.links.count);
  });

  it('every case: the same hidden neurons at the same points and the same links, weights within 1e-9', () => {
    let linksCompared = 0;
    let offPath = 0;
    for (const c of doc.cases) {
      const theirs = multineatKeyed(c);
      // everything found, cleaned as MultiNEAT cleans
      const all = emulated(c, false);
      expect(networkProblems(all), c.name).toEqual([]);
      expectSame(cleanNet(oursKeyed(all)), theirs, `${c.name} (unpruned, Clean_Net)`);
      // what the decoder returns: input-to-output paths only (step 4 on the same exploration)
      const net = keepInputOutputPaths(all);
      expect(networkProblems(net), c.name).toEqual([]);
      const paths = onPaths(theirs);
      expectSame(oursKeyed(net), paths, c.name);
      linksCompared += theirs.links.size;
      offPath += theirs.links.size - paths.links.size;
    }
    expect(linksCompared).toBeGreaterThan(50_000);
    expect(offPath).toBeGreaterThan(0); // some case has dead-end cycles that MultiNEAT keeps
  }, 600_000); // 8 synchronous CPPN activations per query: slow on a busy machine

  it('the thesis champions: MultiNEAT’s links, all on input-to-output paths (the counts docs/es-hyperneat.md gives)', () => {
    for (const [name, hidden, links, listed] of [
      ['thesis-walking', 52, 4175, 52],
      ['thesis-standing', 73, 3890, 74],
    ] as const) {
      const c = doc.cases.find((x) => x.name === name)!;
      const net = emulated(c);
      const theirs = onPaths(multineatKeyed(c));
      expect(net.nodeCount - net.inputCount - net.outputCount, name).toBe(hidden);
      expect(theirs.hidden.size, name).toBe(hidden);
      expect(c.multineat.hidden, `${name}: neurons MultiNEAT lists`).toBe(listed);
      expect(connectionCount(net), name).toBe(links);
      expect(c.multineat.links.count, name).toBe(links);
      expect(theirs.links.size, name).toBe(links);
    }
  });

  it('the default (consistent) layout and a settled CPPN give another network than MultiNEAT’s', () => {
    const c = doc.cases.find((x) => x.name === 'thesis-walking')!;
    const ours = oursKeyed(new EsSubstrateDecoder(c.substrate, c.params).decode(c.genome));
    const theirs = onPaths(multineatKeyed(c));
    expect([...ours.links.keys()].sort()).not.toEqual([...theirs.links.keys()].sort());
  });
});
