/**
 * A recurrent network activated as MultiNEAT's NeuralNetwork::Activate does: a synchronous,
 * two-phase update. Every node's input sum uses the activations left by the previous call, then
 * every non-input node passes its sum through its activation function. Input nodes keep what
 * was written; there is no bias term. A signal moves one link per call, so a controller calls
 * `activate` k times per control step. Nothing here allocates after construction.
 */
import { activate } from '../cppn/activation';
import { networkProblems, type NetworkData } from './network-data';

export class RecurrentNetwork {
  readonly inputCount: number;
  readonly outputCount: number;
  readonly nodeCount: number;
  /** Current activation of every node (inputs, outputs, hidden). */
  readonly values: Float64Array;
  private readonly sums: Float64Array;
  private readonly act: Uint8Array;
  private readonly slope: Float64Array;
  private readonly shift: Float64Array;
  private readonly rowStart: Int32Array;
  private readonly source: Int32Array;
  private readonly weight: Float64Array;

  constructor(readonly data: NetworkData) {
    const problems = networkProblems(data);
    if (problems.length > 0) throw new Error(`invalid network: ${problems.join('; ')}`);
    this.inputCount = data.inputCount;
    this.outputCount = data.outputCount;
    this.nodeCount = data.nodeCount;
    this.values = new Float64Array(data.nodeCount);
    this.sums = new Float64Array(data.nodeCount);
    this.act = data.activation;
    this.slope = data.slope;
    this.shift = data.shift;
    this.rowStart = data.rowStart;
    this.source = data.source;
    this.weight = data.weight;
  }

  get connectionCount(): number {
    return this.rowStart[this.nodeCount]!;
  }

  /** Zeroes every activation (MultiNEAT's Flush). */
  flush(): void {
    this.values.fill(0);
  }

  /** Writes the input nodes (the first inputCount values of `inputs`). */
  setInputs(inputs: ArrayLike<number>): void {
    const values = this.values;
    for (let i = 0; i < this.inputCount; i++) values[i] = inputs[i]!;
  }

  /** One synchronous update of every non-input node. */
  activate(): void {
    const { values, sums, rowStart, source, weight, nodeCount } = this;
    const first = this.inputCount;
    for (let t = first; t < nodeCount; t++) {
      let sum = 0;
      for (let e = rowStart[t]!, end = rowStart[t + 1]!; e < end; e++) sum += values[source[e]!]! * weight[e]!;
      sums[t] = sum;
    }
    const { act, slope, shift } = this;
    for (let t = first; t < nodeCount; t++) values[t] = activate(act[t]!, sums[t]!, slope[t]!, shift[t]!);
  }

  /** `times` synchronous updates. */
  activateTimes(times: number): void {
    for (let k = 0; k < times; k++) this.activate();
  }

  /** Copies the output nodes' activations into `out`. */
  readOutputs(out: Float64Array): void {
    const values = this.values;
    const first = this.inputCount;
    for (let o = 0; o < this.outputCount; o++) out[o] = values[first + o]!;
  }
}
