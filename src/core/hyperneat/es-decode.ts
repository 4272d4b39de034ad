/**
 * ES-HyperNEAT decoding (Risi & Stanley, Artificial Life 18(4), 2012; Algorithm 3), checked
 * against MultiNEAT 0.12's Genome::BuildESHyperNEATPhenotype (tests/core/hyperneat/es-reference):
 * only the substrate's inputs and outputs are given; hidden neurons are placed on the plane of
 * the quadtree (z = 0) where the CPPN's pattern says so.
 *
 * 1. From each input (substrate order), the quadtree of its outgoing weights is built and its
 *    expressed points become hidden neurons (each point once, numbered in order of discovery)
 *    linked from the input.
 * 2. IterationLevel times, the same from each hidden neuron found in the previous round, in
 *    order of discovery: links to new or known hidden neurons (self-links included).
 * 3. From each output, the quadtree of its incoming weights: links from the expressed points
 *    that are already hidden neurons; no neuron is added here.
 * A link is made when |output 0 · maxWeight| ≥ LinkThreshold and weighs output 0 · maxWeight.
 * 4. Only links on some input-to-output path are kept (source reachable from an input, an output
 *    reachable from the target), and only the hidden neurons they touch.
 *
 * Where MultiNEAT 0.12 differs, by what the reference check shows:
 * - its hidden neurons' coordinates are listed in hash-map order while its links number them in
 *   order of discovery, so its network's coordinates do not belong to its neurons; ours do;
 * - it explores round 2's hidden neurons in hash-map order (the same links, other numbers), and
 *   from round 3 on it explores every hidden neuron again, doubling links (ours: each link once);
 * - its clean-up keeps dead-end cycles (links with an incoming and an outgoing link that lead to
 *   no output); step 4 drops them, as the paper asks;
 * - its query vectors (queryLayout 'multineat'), and its CPPN runs 8 synchronous activations per
 *   query, settled or not (emulate with { fixedActivations: MULTINEAT_ES_ACTIVATIONS }).
 * The substrate's hidden points and link-class switches are not used: ES-HyperNEAT makes
 * input→hidden, hidden→hidden and hidden→output links only.
 *
 * A decoder owns its scratch (quadtree, query buffers, link list) and is reused across genomes.
 */
import { Activation } from '../cppn/activation';
import { compileCppn, type CppnNetwork, type CppnOptions } from '../cppn/cppn-network';
import { NeuronType, type GenomeData } from '../neat/genome-types';
import type { NetworkData } from '../network/network-data';
import { EsQuadtree } from './es-quadtree';
import { CppnSampler } from './es-sampler';
import { parseEsSettings, type EsSettings, type EsSettingsInput } from './es-settings';
import { cppnInputCount, substrateDims, substrateProblems, type Substrate } from './substrate';

/** MultiNEAT 0.12's ES-HyperNEAT runs every CPPN query as this many synchronous activations. */
export const MULTINEAT_ES_ACTIVATIONS = 8;

/** A decoded network with every node's position (hidden neurons where the quadtree put them). */
export interface EsNetworkData extends NetworkData {
  /** Coordinates per node. */
  readonly dims: number;
  /** nodeCount × dims, network order (inputs, outputs, hidden), zero-padded; hidden at (x, y, 0, …). */
  readonly points: Float64Array;
}

/** The CPPN as MultiNEAT runs it here: its bias neuron takes what the query writes (CPPN_Bias). */
export function compileEsCppn(genome: GenomeData, options?: CppnOptions): CppnNetwork {
  const neurons = genome.neurons.map((n) => (n.type === NeuronType.Bias ? { ...n, type: NeuronType.Input } : n));
  return compileCppn({ ...genome, neurons }, options);
}

export interface EsDecodeOptions {
  /** false: every link and every hidden neuron found, before step 4 (for inspection and checks). */
  prune?: boolean;
}

/** Links as they are found, node ids: inputs, outputs, then hidden in order of discovery. */
class LinkList {
  source = new Int32Array(256);
  target = new Int32Array(256);
  weight = new Float64Array(256);
  count = 0;

  push(s: number, t: number, w: number): void {
    if (this.count === this.source.length) {
      const grow = <T extends Int32Array | Float64Array>(a: T, make: (n: number) => T): T => {
        const b = make(2 * a.length);
        b.set(a);
        return b;
      };
      this.source = grow(this.source, (n) => new Int32Array(n));
      this.target = grow(this.target, (n) => new Int32Array(n));
      this.weight = grow(this.weight, (n) => new Float64Array(n));
    }
    this.source[this.count] = s;
    this.target[this.count] = t;
    this.weight[this.count] = w;
    this.count++;
  }
}

export class EsSubstrateDecoder {
  readonly settings: EsSettings;
  readonly inputCount: number;
  readonly outputCount: number;
  readonly dims: number;
  readonly cppnInputs: number;
  /** CPPN queries of the latest decode. */
  lastQueryCount = 0;
  private readonly tree: EsQuadtree;
  private readonly sampler: CppnSampler;
  /** Per tree key: hidden neuron index, or −1. */
  private readonly hiddenOfKey: Int32Array;
  private hiddenKey = new Int32Array(64);
  private hiddenXY = new Float64Array(128);
  private hiddenCount = 0;
  private readonly links = new LinkList();
  private readonly nodeCoords: Float64Array; // inputs then outputs, each padded to maxLength
  private readonly nodeLength: Int32Array;
  private readonly maxLength: number;
  private readonly hiddenVec = new Float64Array(3);

  constructor(
    readonly substrate: Substrate,
    settings: EsSettingsInput = {},
  ) {
    this.settings = parseEsSettings(settings);
    const problems = substrateProblems(substrate);
    if (substrate.symmetry !== undefined)
      problems.push(`symmetry '${substrate.symmetry}': ES-HyperNEAT places hidden nodes of its own (bilateral.ts)`);
    this.dims = substrateDims(substrate);
    if (this.dims < 2) problems.push('the hidden plane needs a substrate of at least 2 dimensions');
    const io = [...substrate.inputs, ...substrate.outputs];
    if (this.settings.queryLayout === 'multineat') {
      substrate.outputs.forEach((p, i) => {
        if (p.length < 3) problems.push(`outputs[${i}]: queryLayout 'multineat' reads 3 coordinates of an output`);
      });
    }
    if (problems.length > 0) throw new Error(`invalid substrate: ${problems.join('; ')}`);
    this.inputCount = substrate.inputs.length;
    this.outputCount = substrate.outputs.length;
    this.cppnInputs = cppnInputCount(substrate);
    this.maxLength = Math.max(3, ...io.map((p) => p.length));
    this.nodeCoords = new Float64Array(io.length * this.maxLength);
    this.nodeLength = Int32Array.from(io, (p) => p.length);
    io.forEach((p, v) => this.nodeCoords.set(p, v * this.maxLength));
    this.tree = new EsQuadtree(this.settings);
    this.sampler = new CppnSampler(this.dims, this.maxLength, this.settings);
    this.hiddenOfKey = new Int32Array(this.tree.capacity).fill(-1);
  }

  /** Compiles the genome's CPPN (see compileEsCppn) and decodes it. */
  decode(genome: GenomeData, options?: CppnOptions, decodeOptions?: EsDecodeOptions): EsNetworkData {
    return this.decodeCppn(compileEsCppn(genome, options), decodeOptions);
  }

  /** Decodes a CPPN compiled by compileEsCppn. */
  decodeCppn(cppn: CppnNetwork, { prune = true }: EsDecodeOptions = {}): EsNetworkData {
    if (cppn.inputCount !== this.cppnInputs) {
      throw new Error(
        `the CPPN has ${cppn.inputCount} inputs (bias included); this substrate needs ${this.cppnInputs}`,
      );
    }
    if (this.settings.Leo && cppn.outputCount < 2)
      throw new Error('Leo reads the CPPN’s last output; this CPPN has only the weight output');
    const { sampler, tree, links, settings, inputCount: ni, outputCount: no } = this;
    const firstHidden = ni + no;
    const queriesBefore = sampler.queries;
    sampler.setCppn(cppn);
    links.count = 0;
    this.hiddenCount = 0;
    const maxWeight = this.substrate.maxWeight;
    for (let i = 0; i < ni; i++) {
      sampler.setNode(this.nodeCoords, i * this.maxLength, this.nodeLength[i]!, true);
      this.grow(i, firstHidden, maxWeight);
    }
    let from = 0;
    for (let round = 0; round < settings.IterationLevel && from < this.hiddenCount; round++) {
      const to = this.hiddenCount;
      for (let h = from; h < to; h++) {
        this.setHiddenNode(h);
        this.grow(firstHidden + h, firstHidden, maxWeight);
      }
      from = to;
    }
    for (let o = 0; o < no; o++) {
      sampler.setNode(this.nodeCoords, (ni + o) * this.maxLength, this.nodeLength[ni + o]!, false);
      tree.build(sampler);
      const n = tree.express(sampler);
      for (let k = 0; k < n; k++) {
        const c = tree.expressed[k]!;
        const w = tree.weight[c]! * maxWeight;
        if (Math.abs(w) < settings.LinkThreshold) continue;
        const h = this.hiddenOfKey[tree.key[c]!]!;
        if (h >= 0) links.push(firstHidden + h, ni + o, w);
      }
    }
    this.lastQueryCount = sampler.queries - queriesBefore;
    const net = this.assemble();
    for (let h = 0; h < this.hiddenCount; h++) this.hiddenOfKey[this.hiddenKey[h]!] = -1;
    return prune ? keepInputOutputPaths(net) : net;
  }

  /** Builds and expresses the current node's outgoing tree; links `source` to each point. */
  private grow(source: number, firstHidden: number, maxWeight: number): void {
    const { tree, sampler, links } = this;
    tree.build(sampler);
    const n = tree.express(sampler);
    for (let k = 0; k < n; k++) {
      const c = tree.expressed[k]!;
      const w = tree.weight[c]! * maxWeight;
      if (Math.abs(w) < this.settings.LinkThreshold) continue;
      links.push(source, firstHidden + this.hiddenAt(c), w);
    }
  }

  /** The hidden neuron at tree node c, added if new. */
  private hiddenAt(c: number): number {
    const key = this.tree.key[c]!;
    const known = this.hiddenOfKey[key]!;
    if (known >= 0) return known;
    const h = this.hiddenCount++;
    if (h === this.hiddenKey.length) {
      const keys = new Int32Array(2 * h);
      keys.set(this.hiddenKey);
      this.hiddenKey = keys;
      const xy = new Float64Array(4 * h);
      xy.set(this.hiddenXY);
      this.hiddenXY = xy;
    }
    this.hiddenKey[h] = key;
    this.hiddenXY[2 * h] = this.tree.x[c]!;
    this.hiddenXY[2 * h + 1] = this.tree.y[c]!;
    this.hiddenOfKey[key] = h;
    return h;
  }

  private setHiddenNode(h: number): void {
    const v = this.hiddenVec; // MultiNEAT's hidden coordinates: (x, y, 0)
    v[0] = this.hiddenXY[2 * h]!;
    v[1] = this.hiddenXY[2 * h + 1]!;
    v[2] = 0;
    this.sampler.setNode(v, 0, 3, true);
  }

  /** Every link and hidden neuron found (before step 4), hidden neurons in order of discovery. */
  private assemble(): EsNetworkData {
    const { links, inputCount: ni, outputCount: no, dims } = this;
    const firstHidden = ni + no;
    const nodeCount = firstHidden + this.hiddenCount;
    const m = links.count;
    const rowStart = new Int32Array(nodeCount + 1);
    for (let e = 0; e < m; e++) rowStart[links.target[e]! + 1]!++;
    for (let t = 0; t < nodeCount; t++) rowStart[t + 1]! += rowStart[t]!;
    const fill = rowStart.slice(0, nodeCount);
    const source = new Int32Array(m);
    const weight = new Float64Array(m);
    for (let e = 0; e < m; e++) {
      const at = fill[links.target[e]!]!++;
      source[at] = links.source[e]!;
      weight[at] = links.weight[e]!;
    }
    const points = new Float64Array(nodeCount * dims);
    for (let v = 0; v < firstHidden; v++) {
      const len = Math.min(this.nodeLength[v]!, dims);
      for (let k = 0; k < len; k++) points[v * dims + k] = this.nodeCoords[v * this.maxLength + k]!;
    }
    for (let h = 0; h < this.hiddenCount; h++) {
      points[(firstHidden + h) * dims] = this.hiddenXY[2 * h]!;
      points[(firstHidden + h) * dims + 1] = this.hiddenXY[2 * h + 1]!;
    }
    const activation = new Uint8Array(nodeCount);
    for (let v = ni; v < nodeCount; v++)
      activation[v] = v < firstHidden ? this.substrate.outputActivation : this.substrate.hiddenActivation;
    activation.fill(Activation.Linear, 0, ni);
    return {
      inputCount: ni,
      outputCount: no,
      nodeCount,
      // MultiNEAT gives every substrate node slope 1 and shift 0
      activation,
      slope: new Float64Array(nodeCount).fill(1),
      shift: new Float64Array(nodeCount),
      rowStart,
      source,
      weight,
      dims,
      points,
    };
  }
}

/**
 * Step 4 on a decoded network: keeps the links on some input-to-output path (source reachable
 * from an input, an output reachable from the target) and the hidden neurons they touch, in their
 * order; each row keeps its links' order, so activations sum in the same order.
 */
export function keepInputOutputPaths(net: EsNetworkData): EsNetworkData {
  const { inputCount: ni, outputCount: no, nodeCount: total, dims } = net;
  const firstHidden = ni + no;
  const m = net.rowStart[total]!;
  const target = new Int32Array(m);
  for (let t = 0; t < total; t++) target.fill(t, net.rowStart[t]!, net.rowStart[t + 1]!);
  const forward = reach(total, m, net.source, target, (v) => v < ni);
  const backward = reach(total, m, target, net.source, (v) => v >= ni && v < firstHidden);
  const index = new Int32Array(total).fill(-1);
  let nodeCount = firstHidden;
  for (let v = 0; v < total; v++) {
    if (v < firstHidden) index[v] = v;
    else if (forward[v] && backward[v]) index[v] = nodeCount++;
  }
  const on = (e: number): boolean => forward[net.source[e]!] === 1 && backward[target[e]!] === 1;
  const rowStart = new Int32Array(nodeCount + 1);
  let kept = 0;
  for (let e = 0; e < m; e++) {
    if (!on(e)) continue;
    rowStart[index[target[e]!]! + 1]!++;
    kept++;
  }
  for (let t = 0; t < nodeCount; t++) rowStart[t + 1]! += rowStart[t]!;
  const source = new Int32Array(kept);
  const weight = new Float64Array(kept);
  for (let e = 0, at = 0; e < m; e++) {
    if (!on(e)) continue;
    source[at] = index[net.source[e]!]!;
    weight[at++] = net.weight[e]!;
  }
  const points = new Float64Array(nodeCount * dims);
  const activation = new Uint8Array(nodeCount);
  const slope = new Float64Array(nodeCount);
  const shift = new Float64Array(nodeCount);
  for (let v = 0; v < total; v++) {
    const w = index[v]!;
    if (w < 0) continue;
    points.set(net.points.subarray(v * dims, (v + 1) * dims), w * dims);
    activation[w] = net.activation[v]!;
    slope[w] = net.slope[v]!;
    shift[w] = net.shift[v]!;
  }
  return {
    inputCount: ni,
    outputCount: no,
    nodeCount,
    activation,
    slope,
    shift,
    rowStart,
    source,
    weight,
    dims,
    points,
  };
}

/** Nodes reachable from the `start` nodes along from[e] → to[e]. */
function reach(n: number, m: number, from: Int32Array, to: Int32Array, start: (v: number) => boolean): Uint8Array {
  const head = new Int32Array(n + 1);
  for (let e = 0; e < m; e++) head[from[e]! + 1]!++;
  for (let v = 0; v < n; v++) head[v + 1]! += head[v]!;
  const fill = head.slice(0, n);
  const next = new Int32Array(m);
  for (let e = 0; e < m; e++) next[fill[from[e]!]!++] = to[e]!;
  const seen = new Uint8Array(n);
  const stack = new Int32Array(n);
  let top = 0;
  for (let v = 0; v < n; v++) {
    if (start(v)) {
      seen[v] = 1;
      stack[top++] = v;
    }
  }
  while (top > 0) {
    const v = stack[--top]!;
    for (let k = head[v]!; k < head[v + 1]!; k++) {
      const w = next[k]!;
      if (!seen[w]) {
        seen[w] = 1;
        stack[top++] = w;
      }
    }
  }
  return seen;
}

/** One-off decode (builds a decoder; reuse an EsSubstrateDecoder in loops). */
export function decodeEsGenome(
  genome: GenomeData,
  substrate: Substrate,
  settings?: EsSettingsInput,
  options?: CppnOptions,
): EsNetworkData {
  return new EsSubstrateDecoder(substrate, settings).decode(genome, options);
}
