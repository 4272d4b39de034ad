/**
 * NEAT genome as plain, JSON-able data. The numbering of neuron types and activation functions is
 * MultiNEAT's, so that the thesis's genome files map one to one.
 */
import type { ActivationId } from '../cppn/activation';

/** MultiNEAT NeuronType: 1 input, 2 bias, 3 hidden, 4 output. */
export const NeuronType = { Input: 1, Bias: 2, Hidden: 3, Output: 4 } as const;
export type NeuronType = (typeof NeuronType)[keyof typeof NeuronType];

export interface NeuronGene {
  /** Stable genetic identity; the same id means the same structural gene across genomes. */
  id: number;
  type: NeuronType;
  /** Depth hint in [0, 1] (inputs 0, outputs 1), as MultiNEAT stores it. */
  splitY: number;
  activation: ActivationId;
  /** Activation slope A. */
  a: number;
  /** Activation shift B. */
  b: number;
  timeConstant: number;
  /** Stored and mutated, but MultiNEAT's plain activation does not use it. */
  bias: number;
}

export interface LinkGene {
  innovation: number;
  from: number;
  to: number;
  weight: number;
  recurrent: boolean;
}

export interface GenomeData {
  id: number;
  neurons: NeuronGene[];
  links: LinkGene[];
}
