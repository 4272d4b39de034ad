/**
 * Slow, obvious transcription of MultiNEAT's BuildHyperNEATPhenotype (no custom connectivity,
 * no leaky nodes, no distance input) over SlowMultineatNet, returning a plain connection list.
 */
import type { GenomeData } from '../../../src/core/neat/genome-types';
import type { Substrate } from '../../../src/core/hyperneat/substrate';
import { SlowMultineatNet } from '../cppn/random-cppn';

export interface SlowConnection {
  source: number;
  target: number;
  weight: number;
}

export function slowDecode(genome: GenomeData, s: Substrate, activationsPerQuery: number): SlowConnection[] {
  const nodes = [
    ...s.inputs.map((p) => ({ p, type: 'input' })),
    ...s.outputs.map((p) => ({ p, type: 'output' })),
    ...s.hidden.map((p) => ({ p, type: 'hidden' })),
  ];
  const maxDims = Math.max(...nodes.map((n) => n.p.length));
  const cppn = new SlowMultineatNet(genome);
  const out: SlowConnection[] = [];
  for (let i = s.inputs.length; i < nodes.length; i++) {
    for (let j = 0; j < nodes.length; j++) {
      const src = nodes[j]!.type;
      const dst = nodes[i]!.type;
      const cancel =
        (!s.links.inputHidden && src === 'input' && dst === 'hidden') ||
        (!s.links.inputOutput && src === 'input' && dst === 'output') ||
        (!s.links.hiddenHidden && src === 'hidden' && dst === 'hidden' && i !== j) ||
        (!s.links.hiddenOutput && src === 'hidden' && dst === 'output') ||
        (!s.links.outputHidden && src === 'output' && dst === 'hidden') ||
        (!s.links.outputOutput && src === 'output' && dst === 'output' && i !== j) ||
        (!s.links.loopedHidden && src === 'hidden' && dst === 'hidden' && i === j) ||
        (!s.links.loopedOutput && src === 'output' && dst === 'output' && i === j);
      if (cancel) continue;
      const inputs = new Array<number>(cppn.numInputs).fill(0);
      nodes[j]!.p.forEach((c, n) => (inputs[n] = c));
      nodes[i]!.p.forEach((c, n) => (inputs[maxDims + n] = c));
      inputs[cppn.numInputs - 1] = 1;
      const [link, weight] = cppn.query(inputs, activationsPerQuery);
      if (link! > 0) out.push({ source: j, target: i, weight: weight! * s.maxWeight });
    }
  }
  return out;
}
