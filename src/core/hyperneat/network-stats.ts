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
  /**
   * Per input, how many of the outputs asked about (`reach.outputs`) it reaches by a path of at
   * most `reach.activations` links — what it can change within one control step. A link into a
   * node that leads nowhere is read but does nothing. Only when `reach` is given.
   */
  outputs_reached_from_input?: number[];
}

/** Which outputs matter (network node indices) and how many activations a control step runs. */
export interface ReachQuery {
  activations: number;
  outputs: readonly number[];
}

/** Per input, the outputs of `reach` it reaches within `reach.activations` links (synchronous activation). */
export function outputsReachedFromInput(net: NetworkData, inputCount: number, reach: ReachQuery): number[] {
  let now = new Uint8Array(net.nodeCount);
  let next = new Uint8Array(net.nodeCount);
  return Array.from({ length: inputCount }, (_, input) => {
    now.fill(0);
    now[input] = 1;
    for (let a = 0; a < reach.activations; a++) {
      next.set(now); // a node that carries the signal keeps it (inputs hold, and every later step re-reads)
      for (let t = 0; t < net.nodeCount; t++) {
        if (next[t]) continue;
        for (let e = net.rowStart[t]!; e < net.rowStart[t + 1]!; e++)
          if (now[net.source[e]!]) {
            next[t] = 1;
            break;
          }
      }
      [now, next] = [next, now];
    }
    return reach.outputs.reduce((n, o) => n + now[o]!, 0);
  });
}

export function networkStats(net: NetworkData, substrate: Substrate, reach?: ReachQuery): NetworkStats {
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
    ...(reach ? { outputs_reached_from_input: outputsReachedFromInput(net, substrate.inputs.length, reach) } : {}),
  };
}
