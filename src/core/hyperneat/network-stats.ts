/** Counts of a decoded substrate network: nodes per layer, links per class, links out of each input. */
import type { NetworkData } from '../network/network-data';
import { linkClassOf, type Substrate } from './substrate';

/** The eight link classes in report order (self-loops counted apart from hidden→hidden etc.). */
export const LINK_CLASS_KEYS = [
  'input_hidden',
  'input_output',
  'hidden_hidden',
  'hidden_output',
  'output_hidden',
  'output_output',
  'looped_hidden',
  'looped_output',
] as const;
export type LinkClassKey = (typeof LINK_CLASS_KEYS)[number];

export interface NetworkStats {
  neurons: { input: number; hidden: number; output: number };
  connections_total: number;
  connections_by_class: Record<LinkClassKey, number>;
  /**
   * Per input, in substrate order: the links that read it. An input without any is a signal the
   * network ignores (a walker whose yaw input has none cannot correct its heading, whatever gain).
   */
  links_from_input: number[];
}

export function networkStats(net: NetworkData, substrate: Substrate): NetworkStats {
  const counts = new Array<number>(LINK_CLASS_KEYS.length).fill(0);
  const fromInput = new Array<number>(substrate.inputs.length).fill(0);
  for (let t = 0; t < net.nodeCount; t++) {
    for (let e = net.rowStart[t]!; e < net.rowStart[t + 1]!; e++) {
      const source = net.source[e]!;
      counts[linkClassOf(substrate, source, t)]!++;
      if (source < fromInput.length) fromInput[source]!++;
    }
  }
  return {
    // the network's own hidden count: ES-HyperNEAT's varies per genome (the fixed decoder's is the grid)
    neurons: {
      input: substrate.inputs.length,
      hidden: net.nodeCount - substrate.inputs.length - substrate.outputs.length,
      output: substrate.outputs.length,
    },
    connections_total: net.rowStart[net.nodeCount]!,
    connections_by_class: Object.fromEntries(LINK_CLASS_KEYS.map((k, i) => [k, counts[i]!])) as Record<
      LinkClassKey,
      number
    >,
    links_from_input: fromInput,
  };
}
