import { describe, expect, it } from 'vitest';
import { networkStats, outputsReachedFromInput } from '../../../src/core/hyperneat/network-stats';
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

  it('says which outputs each input reaches within k activations; a link into a dead end reaches none', () => {
    // inputs 0, 1, 2; outputs 3, 4; hidden 5, 6
    const node = { activation: 0, slope: 1, shift: 0 };
    const links: [number, number][] = [
      [0, 5],
      [5, 6],
      [6, 3], // input 0 reaches output 3 in 3 activations
      [1, 4], // input 1 reaches output 4 in 1
      [2, 5], // input 2 reaches output 3 in 3, through 5 and 6
      [5, 5], // a loop changes nothing
    ];
    const net = networkFromConnections(
      { inputCount: 3, outputCount: 2, nodeCount: 7 },
      Array(7).fill(node),
      links.map(([source, target]) => ({ source, target, weight: 1 })),
    );
    expect(outputsReachedFromInput(net, 3, { activations: 3, outputs: [3, 4] })).toEqual([1, 1, 1]);
    expect(outputsReachedFromInput(net, 3, { activations: 2, outputs: [3, 4] })).toEqual([0, 1, 0]);
    expect(outputsReachedFromInput(net, 3, { activations: 8, outputs: [3] })).toEqual([1, 0, 1]);
    // Read (a link out of it) but reaching nothing: a dead-end hidden node.
    const dead = networkFromConnections({ inputCount: 1, outputCount: 1, nodeCount: 3 }, Array(3).fill(node), [
      { source: 0, target: 2, weight: 1 },
    ]);
    expect(outputsReachedFromInput(dead, 1, { activations: 8, outputs: [1] })).toEqual([0]);
  });
});
