/**
 * A CPPN (a NEAT genome run as a network) compiled into flat typed arrays.
 *
 * Semantics follow MultiNEAT's phenotype (NeuralNetwork::Activate): a neuron's output is
 * activation(Σ weight·source), summed over its incoming links in gene order; the neuron bias is
 * NOT used; input neurons keep the value written to them; links into input neurons carry nothing.
 *
 * - Acyclic CPPN: settled fully in one pass in topological order (only the neurons that feed an
 *   output are computed). This equals MultiNEAT's `depth` synchronous activations except in two
 *   corners where MultiNEAT's depth stops short and we settle: a hidden neuron without incoming
 *   links (MultiNEAT counts it as depth 0, it needs one activation), and a CPPN without hidden
 *   neurons whose outputs feed outputs (MultiNEAT's depth is then 1).
 * - Cyclic CPPN (any cycle, self-loops included, as MultiNEAT's HasLoops): MultiNEAT cannot take a
 *   depth and activates it synchronously 8 times from a flushed state per query; so do we
 *   (`cyclicActivations`).
 * - `fixedActivations` emulates a fixed count for every query instead (MultiNEAT 0.12 exactly
 *   with `multineatActivations`, the library version the thesis pinned with 8).
 *
 * `evaluate` allocates nothing.
 */
import { activate } from './activation';
import type { GenomeData } from '../neat/genome-types';
import { buildGraph, feedingOrder, hasCycle, multineatDepth, type CppnGraph } from './cppn-graph';

export { multineatDepth } from './cppn-graph';

/** MultiNEAT activates a looped CPPN this many times per query (BuildHyperNEATPhenotype). */
export const MULTINEAT_LOOPED_ACTIVATIONS = 8;

export interface CppnOptions {
  /** Synchronous activations per query for a cyclic CPPN (default 8, as MultiNEAT). */
  cyclicActivations?: number;
  /**
   * Emulation: run every query as this many synchronous activations from a flushed state,
   * acyclic or not, instead of settling. `multineatActivations` reproduces MultiNEAT 0.12
   * exactly (its two depth corners included); 8 reproduces the library the thesis pinned.
   */
  fixedActivations?: number;
}

export interface CppnNetwork {
  /** Input and bias neurons, in gene order: the length `evaluate` reads from `inputs`. */
  readonly inputCount: number;
  /** Output neurons, in gene order: the length `evaluate` writes to `outputs`. */
  readonly outputCount: number;
  readonly acyclic: boolean;
  /**
   * MultiNEAT's depth (longest path in links from an output back to an input, bias or input-less
   * neuron; 1 without hidden neurons; 0 if no output has an incoming link); 0 when cyclic.
   */
  readonly depth: number;
  /** What MultiNEAT 0.12 runs per query: `depth` synchronous activations, or 8 when cyclic. */
  readonly multineatActivations: number;
  /** What `evaluate` runs: 'settled' (one topological pass) or that many synchronous activations. */
  readonly activations: 'settled' | number;
  /**
   * inputs[k] is the value of the k-th input/bias neuron (a bias neuron always outputs 1,
   * whatever is written); outputs[k] receives the k-th output neuron's value.
   */
  evaluate(inputs: ArrayLike<number>, outputs: Float64Array): void;
}

class CompiledCppn implements CppnNetwork {
  readonly inputCount: number;
  readonly outputCount: number;
  readonly multineatActivations: number;
  private readonly passes: number;
  private readonly values: Float64Array;
  private readonly sums: Float64Array;
  private readonly inIdx: Int32Array;
  private readonly inBias: Uint8Array;
  private readonly outIdx: Int32Array;
  /** Neurons computed per pass, in order; their activation, slope, shift and incoming span. */
  private readonly node: Int32Array;
  private readonly act: Int32Array;
  private readonly a: Float64Array;
  private readonly b: Float64Array;
  private readonly start: Int32Array; // node k's links are start[k]..start[k+1]
  private readonly src: Int32Array;
  private readonly w: Float64Array;

  constructor(
    genome: GenomeData,
    g: CppnGraph,
    nodes: number[],
    readonly acyclic: boolean,
    readonly depth: number,
    readonly activations: 'settled' | number,
  ) {
    this.multineatActivations = acyclic ? depth : MULTINEAT_LOOPED_ACTIVATIONS;
    this.passes = activations === 'settled' ? -1 : activations;
    this.inputCount = g.inputs.length;
    this.outputCount = g.outputs.length;
    this.values = new Float64Array(g.n);
    this.sums = new Float64Array(nodes.length);
    this.inIdx = Int32Array.from(g.inputs);
    this.inBias = Uint8Array.from(g.inputs, (i) => (g.isBias[i] ? 1 : 0));
    this.outIdx = Int32Array.from(g.outputs);
    const m = nodes.length;
    this.node = Int32Array.from(nodes);
    this.act = new Int32Array(m);
    this.a = new Float64Array(m);
    this.b = new Float64Array(m);
    this.start = new Int32Array(m + 1);
    let total = 0;
    for (const v of nodes) total += g.incoming[v]!.length;
    this.src = new Int32Array(total);
    this.w = new Float64Array(total);
    let e = 0;
    nodes.forEach((v, k) => {
      const gene = genome.neurons[v]!;
      this.act[k] = gene.activation;
      this.a[k] = gene.a;
      this.b[k] = gene.b;
      this.start[k] = e;
      for (const li of g.incoming[v]!) {
        this.src[e] = g.from[li]!;
        this.w[e] = genome.links[li]!.weight;
        e++;
      }
    });
    this.start[m] = e;
  }

  evaluate(inputs: ArrayLike<number>, outputs: Float64Array): void {
    const values = this.values;
    const { node, act, a, b, start, src, w } = this;
    const m = node.length;
    const passes = this.passes;
    if (passes >= 0) values.fill(0); // MultiNEAT flushes before every query
    for (let k = 0; k < this.inIdx.length; k++) values[this.inIdx[k]!] = this.inBias[k] ? 1 : inputs[k]!;
    if (passes < 0) {
      for (let k = 0; k < m; k++) {
        let sum = 0;
        for (let e = start[k]!, end = start[k + 1]!; e < end; e++) sum += values[src[e]!]! * w[e]!;
        values[node[k]!] = activate(act[k]!, sum, a[k]!, b[k]!);
      }
    } else {
      const sums = this.sums;
      for (let pass = 0; pass < passes; pass++) {
        for (let k = 0; k < m; k++) {
          let sum = 0;
          for (let e = start[k]!, end = start[k + 1]!; e < end; e++) sum += values[src[e]!]! * w[e]!;
          sums[k] = sum;
        }
        for (let k = 0; k < m; k++) values[node[k]!] = activate(act[k]!, sums[k]!, a[k]!, b[k]!);
      }
    }
    const outIdx = this.outIdx;
    for (let k = 0; k < outIdx.length; k++) outputs[k] = values[outIdx[k]!]!;
  }
}

/** Compiles a genome into a CPPN evaluator; throws on duplicate neuron ids or dangling links. */
export function compileCppn(genome: GenomeData, options: CppnOptions = {}): CppnNetwork {
  const cyclicActivations = options.cyclicActivations ?? MULTINEAT_LOOPED_ACTIVATIONS;
  const fixed = options.fixedActivations;
  if (!Number.isInteger(cyclicActivations) || cyclicActivations < 1) {
    throw new Error(`cyclicActivations must be a positive integer, got ${cyclicActivations}`);
  }
  // 0 is legal: MultiNEAT's depth is 0 when no output has an incoming link
  if (fixed !== undefined && (!Number.isInteger(fixed) || fixed < 0)) {
    throw new Error(`fixedActivations must be a non-negative integer, got ${fixed}`);
  }
  const g = buildGraph(genome);
  if (g.outputs.length === 0) throw new Error(`CPPN genome ${genome.id} has no output neuron`);
  const acyclic = !hasCycle(g);
  const depth = acyclic ? multineatDepth(genome) : 0;
  if (acyclic && fixed === undefined) return new CompiledCppn(genome, g, feedingOrder(g), true, depth, 'settled');
  // synchronous: every non-input neuron, in gene order
  const nodes: number[] = [];
  for (let v = 0; v < g.n; v++) if (!g.isInput[v]) nodes.push(v);
  return new CompiledCppn(genome, g, nodes, acyclic, depth, fixed ?? cyclicActivations);
}
