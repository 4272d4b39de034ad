/**
 * HyperNEAT decoding, as MultiNEAT's Genome::BuildHyperNEATPhenotype does it: for every allowed
 * link into a hidden or output node (targets outer, sources inner, in network order inputs,
 * outputs, hidden), the CPPN is queried with [source point, target point, 1] (coordinates padded
 * with zeros to the substrate's largest dimension); the link is expressed when output 0 > 0 and
 * weighs output 1 × maxWeight. The CPPN is settled fully (see cppn-network.ts). A bilateral
 * substrate (substrate.ts) queries the mirror-invariant x of both ends instead.
 *
 * A decoder owns its scratch (one CPPN input buffer, one output buffer, the query list) and is
 * reused across genomes; decoding allocates only the returned network.
 */
import { Activation } from '../cppn/activation';
import { compileCppn, type CppnNetwork, type CppnOptions } from '../cppn/cppn-network';
import type { GenomeData } from '../neat/genome-types';
import type { NetworkData } from '../network/network-data';
import {
  LINK_CLASS_NAMES,
  cppnInputCount,
  linkClassOf,
  nodeCount,
  nodePoint,
  substrateDims,
  substrateProblems,
  type Substrate,
} from './substrate';

export class SubstrateDecoder {
  readonly nodeCount: number;
  readonly inputCount: number;
  readonly outputCount: number;
  /** CPPN inputs per query: 2 · dims + 1. */
  readonly cppnInputs: number;
  /** Allowed links, i.e. CPPN queries per decode. */
  readonly queryCount: number;
  private readonly dims: number;
  private readonly points: Float64Array; // nodeCount × dims, zero-padded
  private readonly queryTarget: Int32Array; // per target node (network order): first query index
  private readonly querySource: Int32Array;
  private readonly input: Float64Array;
  private output: Float64Array;
  private readonly keptSource: Int32Array;
  private readonly keptWeight: Float64Array;
  /** Bilateral symmetry: each node's side (sign of x), else null (substrate.ts). */
  private readonly side: Float64Array | null;

  constructor(readonly substrate: Substrate) {
    const problems = substrateProblems(substrate);
    if (problems.length > 0) throw new Error(`invalid substrate: ${problems.join('; ')}`);
    const n = nodeCount(substrate);
    this.nodeCount = n;
    this.inputCount = substrate.inputs.length;
    this.outputCount = substrate.outputs.length;
    this.dims = substrateDims(substrate);
    this.cppnInputs = cppnInputCount(substrate);
    this.points = new Float64Array(n * this.dims);
    for (let v = 0; v < n; v++) nodePoint(substrate, v).forEach((c, k) => (this.points[v * this.dims + k] = c));
    const allowed = LINK_CLASS_NAMES.map((name) => substrate.links[name]);
    const sources: number[] = [];
    this.queryTarget = new Int32Array(n + 1);
    for (let t = 0; t < n; t++) {
      this.queryTarget[t] = sources.length;
      if (t < this.inputCount) continue;
      for (let s = 0; s < n; s++) if (allowed[linkClassOf(substrate, s, t)]) sources.push(s);
    }
    this.queryTarget[n] = sources.length;
    this.querySource = Int32Array.from(sources);
    this.queryCount = sources.length;
    this.input = new Float64Array(this.cppnInputs);
    this.output = new Float64Array(2);
    this.keptSource = new Int32Array(this.queryCount);
    this.keptWeight = new Float64Array(this.queryCount);
    this.side = substrate.symmetry === 'bilateral' ? new Float64Array(n) : null;
    if (this.side) for (let v = 0; v < n; v++) this.side[v] = Math.sign(this.points[v * this.dims]!);
  }

  /** Compiles the genome's CPPN and decodes it. */
  decode(genome: GenomeData, options?: CppnOptions): NetworkData {
    return this.decodeCppn(compileCppn(genome, options));
  }

  decodeCppn(cppn: CppnNetwork): NetworkData {
    if (cppn.inputCount !== this.cppnInputs) {
      throw new Error(
        `the CPPN has ${cppn.inputCount} inputs (bias included); this substrate needs ${this.cppnInputs}`,
      );
    }
    if (cppn.outputCount < 2)
      throw new Error(`the CPPN has ${cppn.outputCount} outputs; decoding needs 2 (link, weight)`);
    if (this.output.length < cppn.outputCount) this.output = new Float64Array(cppn.outputCount);
    const { input, output, points, dims, querySource, queryTarget, keptSource, keptWeight, side, nodeCount: n } = this;
    const maxWeight = this.substrate.maxWeight;
    const rowStart = new Int32Array(n + 1);
    input[2 * dims] = 1;
    let kept = 0;
    for (let t = this.inputCount; t < n; t++) {
      rowStart[t] = kept;
      for (let k = 0; k < dims; k++) input[dims + k] = points[t * dims + k]!;
      for (let q = queryTarget[t]!, end = queryTarget[t + 1]!; q < end; q++) {
        const s = querySource[q]!;
        for (let k = 0; k < dims; k++) input[k] = points[s * dims + k]!;
        if (side) {
          // Mirror-invariant: x → −x on both ends gives the same query.
          input[0] = Math.abs(input[0]!);
          input[dims] = points[t * dims]! * side[s]!;
        }
        cppn.evaluate(input, output);
        if (output[0]! > 0) {
          keptSource[kept] = s;
          keptWeight[kept] = output[1]! * maxWeight;
          kept++;
        }
      }
    }
    rowStart[n] = kept;
    return {
      inputCount: this.inputCount,
      outputCount: this.outputCount,
      nodeCount: n,
      ...this.nodeParameters(),
      rowStart,
      source: keptSource.slice(0, kept),
      weight: keptWeight.slice(0, kept),
    };
  }

  private nodeParameters(): Pick<NetworkData, 'activation' | 'slope' | 'shift'> {
    const activation = new Uint8Array(this.nodeCount);
    for (let v = 0; v < this.nodeCount; v++) {
      activation[v] =
        v < this.inputCount
          ? Activation.Linear
          : v < this.inputCount + this.outputCount
            ? this.substrate.outputActivation
            : this.substrate.hiddenActivation;
    }
    // MultiNEAT gives every substrate node slope 1 and shift 0
    return { activation, slope: new Float64Array(this.nodeCount).fill(1), shift: new Float64Array(this.nodeCount) };
  }
}

/** One-off decode (builds a decoder; reuse a SubstrateDecoder in loops). */
export function decodeGenome(genome: GenomeData, substrate: Substrate, options?: CppnOptions): NetworkData {
  return new SubstrateDecoder(substrate).decode(genome, options);
}
