import { describe, expect, it } from 'vitest';
import { networkStats } from '../../../src/core/hyperneat/network-stats';
import { ALL_LINK_CLASSES, type Substrate } from '../../../src/core/hyperneat/substrate';
import { networkFromConnections } from '../../../src/core/network/network-data';

describe('networkStats', () => {
  it('counts nodes per layer, links per class (self-loops apart) and the links out of each input', () => {
    // nodes: inputs 0,1; outputs 2,3; hidden 4,5
    const s: Substrate = {
      inputs: [[0], [1]],
      outputs: [[2], [3]],
      hidden: [[4], [5]],
      links: { ...ALL_LINK_CLASSES },
      hiddenActivation: 0,
      outputActivation: 0,
      maxWeight: 1,
    };
    const pairs: [number, number][] = [
      [0, 4],
      [1, 4],
      [1, 5], // input→hidden ×3
      [0, 2], // input→output
      [5, 4], // hidden→hidden
      [4, 2],
      [5, 3], // hidden→output ×2
      [2, 5], // output→hidden
      [3, 2], // output→output
      [4, 4],
      [5, 5], // looped hidden ×2
      [3, 3], // looped output
    ];
    const node = { activation: 0, slope: 1, shift: 0 };
    const net = networkFromConnections(
      { inputCount: 2, outputCount: 2, nodeCount: 6 },
      Array(6).fill(node),
      pairs.map(([source, target]) => ({ source, target, weight: 1 })),
    );
    expect(networkStats(net, s)).toEqual({
      neurons: { input: 2, hidden: 2, output: 2 },
      connections_total: 12,
      connections_by_class: {
        input_hidden: 3,
        input_output: 1,
        hidden_hidden: 1,
        hidden_output: 2,
        output_hidden: 1,
        output_output: 1,
        looped_hidden: 2,
        looped_output: 1,
      },
      links_from_input: [2, 2], // input 0: →4, →2; input 1: →4, →5
    });
  });
});
