/**
 * Test helpers: random CPPN genomes, and a slow, obvious transcription of MultiNEAT's
 * NeuralNetwork (Flush, Input, Activate, Output) to check the compiled CPPN against.
 */
import { activate, ACTIVATION_COUNT } from '../../../src/core/cppn/activation';
import { NeuronType, type GenomeData, type NeuronGene, type LinkGene } from '../../../src/core/neat/genome-types';
import type { Rng } from '../../../src/core/rng/rng';

export interface RandomCppnOptions {
  inputs: number; // input neurons, the bias not included
  outputs: number;
  hidden: number;
  /** Probability of each forward link (in a random total order of the non-input neurons). */
  density: number;
  /** Number of extra backward links and self-loops (0: acyclic). */
  cycles?: number;
  /** Every hidden and output neuron gets at least one incoming link (default true). */
  noDeadEnds?: boolean;
  activations?: readonly number[];
}

export function randomCppn(rng: Rng, opt: RandomCppnOptions): GenomeData {
  const acts = opt.activations ?? Array.from({ length: ACTIVATION_COUNT }, (_, i) => i);
  const neurons: NeuronGene[] = [];
  const gene = (id: number, type: NeuronGene['type'], splitY: number, activation: number): NeuronGene => ({
    id,
    type,
    splitY,
    activation,
    a: type === NeuronType.Input || type === NeuronType.Bias ? 0 : rng.uniform(0.2, 3),
    b: rng.chance(0.3) ? rng.uniform(-0.5, 0.5) : 0,
    timeConstant: 0,
    bias: rng.uniform(-1, 1), // must be ignored
  });
  let id = 1;
  for (let i = 0; i < opt.inputs; i++) neurons.push(gene(id++, NeuronType.Input, 0, 11));
  neurons.push(gene(id++, NeuronType.Bias, 0, 11));
  const nIn = neurons.length;
  for (let i = 0; i < opt.outputs; i++) neurons.push(gene(id++, NeuronType.Output, 1, rng.pick(acts)));
  for (let i = 0; i < opt.hidden; i++) neurons.push(gene(100 + id++, NeuronType.Hidden, rng.next(), rng.pick(acts)));
  // a random total order of the non-input neurons; forward links follow it
  const rest = neurons.slice(nIn).map((_, k) => nIn + k);
  rng.shuffle(rest);
  const links: LinkGene[] = [];
  const has = new Set<string>();
  const link = (s: number, t: number): void => {
    const key = `${s}:${t}`;
    if (has.has(key)) return;
    has.add(key);
    links.push({
      innovation: 0,
      from: neurons[s]!.id,
      to: neurons[t]!.id,
      weight: rng.uniform(-3, 3),
      recurrent: false,
    });
  };
  rest.forEach((t, pos) => {
    const earlier = [...Array.from({ length: nIn }, (_, i) => i), ...rest.slice(0, pos)];
    for (const s of earlier) if (rng.chance(opt.density)) link(s, t);
    if (opt.noDeadEnds !== false && !links.some((l) => l.to === neurons[t]!.id)) link(rng.pick(earlier), t);
  });
  for (let c = 0; c < (opt.cycles ?? 0); c++) {
    const pos = rng.int(rest.length);
    const back = rng.int(pos + 1); // pos itself: a self-loop
    link(rest[back]!, rest[pos]!); // forward (no-op if present or a self-loop) ...
    const l0 = links.length;
    link(rest[pos]!, rest[back]!); // ... and back: a cycle
    if (links.length > l0) links[links.length - 1]!.recurrent = true;
  }
  rng.shuffle(links); // gene order is not topological order
  links.forEach((l, i) => (l.innovation = i + 1));
  return { id: 1, neurons, links };
}

/** MultiNEAT's NeuralNetwork, transcribed as plainly as possible. */
export class SlowMultineatNet {
  private readonly act: number[];
  private readonly activesum: number[];
  private readonly conns: { s: number; t: number; w: number }[];
  readonly numInputs: number;
  readonly numOutputs: number;

  constructor(private readonly genome: GenomeData) {
    const idx = new Map(genome.neurons.map((n, i) => [n.id, i]));
    this.conns = genome.links.map((l) => ({ s: idx.get(l.from)!, t: idx.get(l.to)!, w: l.weight }));
    this.act = genome.neurons.map(() => 0);
    this.activesum = genome.neurons.map(() => 0);
    this.numInputs = genome.neurons.filter((n) => n.type === NeuronType.Input || n.type === NeuronType.Bias).length;
    this.numOutputs = genome.neurons.filter((n) => n.type === NeuronType.Output).length;
  }

  flush(): void {
    this.act.fill(0);
    this.activesum.fill(0);
  }

  input(values: readonly number[]): void {
    for (let i = 0; i < this.numInputs; i++) this.act[i] = values[i]!;
  }

  activate(): void {
    const signals = this.conns.map((c) => this.act[c.s]! * c.w);
    this.conns.forEach((c, i) => (this.activesum[c.t]! += signals[i]!));
    for (let i = this.numInputs; i < this.act.length; i++) {
      const n = this.genome.neurons[i]!;
      const x = this.activesum[i]!;
      this.activesum[i] = 0;
      this.act[i] = activate(n.activation, x, n.a, n.b);
    }
  }

  output(): number[] {
    return this.act.slice(this.numInputs, this.numInputs + this.numOutputs);
  }

  /** One MultiNEAT HyperNEAT query: flush, input, activate `times` times. */
  query(values: readonly number[], times: number): number[] {
    this.flush();
    this.input(values);
    for (let k = 0; k < times; k++) this.activate();
    return this.output();
  }
}
