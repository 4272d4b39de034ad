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
import { NeuronType, type GenomeData } from '../neat/genome-types';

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

/** The genome's graph as index arrays; shared by the compiled network and the depth. */
interface Graph {
  n: number;
  inputs: number[]; // neuron indices of input and bias neurons, gene order
  outputs: number[];
  isInput: boolean[];
  isBias: boolean[];
  incoming: number[][]; // per neuron: its link indices in gene order (none for inputs)
  from: number[]; // per link: source neuron index
}

function buildGraph(genome: GenomeData): Graph {
  const n = genome.neurons.length;
  const indexOf = new Map<number, number>();
  genome.neurons.forEach((neuron, idx) => {
    if (indexOf.has(neuron.id)) throw new Error(`CPPN genome ${genome.id}: duplicate neuron id ${neuron.id}`);
    indexOf.set(neuron.id, idx);
  });
  const isInput = genome.neurons.map((g) => g.type === NeuronType.Input || g.type === NeuronType.Bias);
  const isBias = genome.neurons.map((g) => g.type === NeuronType.Bias);
  const inputs: number[] = [];
  const outputs: number[] = [];
  genome.neurons.forEach((g, idx) => {
    if (isInput[idx]) inputs.push(idx);
    else if (g.type === NeuronType.Output) outputs.push(idx);
  });
  const incoming: number[][] = Array.from({ length: n }, () => []);
  const from: number[] = [];
  genome.links.forEach((link, li) => {
    const s = indexOf.get(link.from);
    const t = indexOf.get(link.to);
    if (s === undefined || t === undefined) {
      throw new Error(`CPPN genome ${genome.id}: link ${link.innovation} (${link.from}→${link.to}) has a missing neuron`);
    }
    from.push(s);
    if (!isInput[t]) incoming[t]!.push(li);
  });
  return { n, inputs, outputs, isInput, isBias, incoming, from };
}

/** Cycle test over every link (links into inputs included), as MultiNEAT's Graph::IsCyclic. */
function hasCycle(genome: GenomeData, g: Graph): boolean {
  const indexOf = new Map<number, number>();
  genome.neurons.forEach((neuron, idx) => indexOf.set(neuron.id, idx));
  const out: number[][] = Array.from({ length: g.n }, () => []);
  for (const link of genome.links) out[indexOf.get(link.from)!]!.push(indexOf.get(link.to)!);
  const state = new Uint8Array(g.n); // 0 new, 1 on stack, 2 done
  const stack: number[] = [];
  const cursor = new Int32Array(g.n);
  for (let root = 0; root < g.n; root++) {
    if (state[root] !== 0) continue;
    stack.push(root);
    state[root] = 1;
    while (stack.length > 0) {
      const v = stack[stack.length - 1]!;
      const next = out[v]!;
      if (cursor[v]! < next.length) {
        const w = next[cursor[v]!++]!;
        if (state[w] === 1) return true;
        if (state[w] === 0) {
          state[w] = 1;
          stack.push(w);
        }
      } else {
        state[v] = 2;
        stack.pop();
      }
    }
  }
  return false;
}

/**
 * MultiNEAT's Genome::CalculateDepth for an acyclic genome: the longest path (in links) from an
 * output back to an input, bias or input-less neuron; 1 when there are no hidden neurons.
 */
export function multineatDepth(genome: GenomeData): number {
  const g = buildGraph(genome);
  if (genome.neurons.length === g.inputs.length + g.outputs.length) return 1;
  if (hasCycle(genome, g)) throw new Error('multineatDepth: the CPPN has a cycle');
  // MultiNEAT's recursion follows links into inputs too, but stops at inputs: same as ours.
  const memo = new Map<number, number>();
  const height = (v: number): number => {
    if (g.isInput[v]) return 0;
    const known = memo.get(v);
    if (known !== undefined) return known;
    let best = 0;
    for (const li of g.incoming[v]!) best = Math.max(best, 1 + height(g.from[li]!));
    memo.set(v, best);
    return best;
  };
  let depth = 0;
  for (const o of g.outputs) depth = Math.max(depth, height(o));
  return depth;
}

/** Topological order of the non-input neurons that feed an output (outputs included). */
function feedingOrder(g: Graph): number[] {
  const needed = new Uint8Array(g.n);
  const todo = [...g.outputs];
  for (const o of todo) needed[o] = 1;
  while (todo.length > 0) {
    const v = todo.pop()!;
    for (const li of g.incoming[v]!) {
      const s = g.from[li]!;
      if (!needed[s] && !g.isInput[s]) {
        needed[s] = 1;
        todo.push(s);
      }
    }
  }
  const order: number[] = [];
  const done = new Uint8Array(g.n);
  const visit = (root: number): void => {
    // iterative post-order DFS over incoming links
    const stack: [number, number][] = [[root, 0]];
    while (stack.length > 0) {
      const top = stack[stack.length - 1]!;
      const [v, k] = top;
      const inc = g.incoming[v]!;
      if (k < inc.length) {
        top[1] = k + 1;
        const s = g.from[inc[k]!]!;
        if (!g.isInput[s] && !done[s]) stack.push([s, 0]);
      } else {
        stack.pop();
        if (!done[v]) {
          done[v] = 1;
          order.push(v);
        }
      }
    }
  };
  for (let v = 0; v < g.n; v++) if (needed[v] && !done[v]) visit(v);
  return order;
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
    g: Graph,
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
  const acyclic = !hasCycle(genome, g);
  const depth = acyclic ? multineatDepth(genome) : 0;
  if (acyclic && fixed === undefined) return new CompiledCppn(genome, g, feedingOrder(g), true, depth, 'settled');
  // synchronous: every non-input neuron, in gene order
  const nodes: number[] = [];
  for (let v = 0; v < g.n; v++) if (!g.isInput[v]) nodes.push(v);
  return new CompiledCppn(genome, g, nodes, acyclic, depth, fixed ?? cyclicActivations);
}
