/**
 * Can this CPPN be decoded onto this substrate, to finite weights? Every loader asks before a
 * genome is accepted, so that no NaN or infinite weight reaches a network. The answer usually
 * comes from a bound on the CPPN's weight output (cppn-bound.ts, microseconds); only when the
 * bound proves nothing is the genome decoded and every weight looked at.
 */
import { cppnOutputBounds } from '../cppn/cppn-bound';
import { parseEsSettings } from '../hyperneat/es-settings';
import { decodeGenome, rebuildProblems, type RebuildSpec } from '../hyperneat/genome-network';
import { decoderFor } from '../hyperneat/network-decoder';
import { SUPG_CPPN_OUTPUT } from '../hyperneat/supg-cppn';
import { parseSupgSettings } from '../hyperneat/supg-settings';
import { cppnInputCount, layerOf, Layer, type Substrate } from '../hyperneat/substrate';
import { NeuronType, type GenomeData } from '../neat/genome-types';
import { GenomeFileError } from './errors';

/** Does the CPPN have the inputs and outputs this substrate's queries need (a SUPG run's: docs/supg.md)? */
export function cppnFitProblems(genome: GenomeData, substrate: Substrate, at = 'genome', supg = false): string[] {
  const inputs = genome.neurons.filter((n) => n.type === NeuronType.Input || n.type === NeuronType.Bias).length;
  const outputs = genome.neurons.filter((n) => n.type === NeuronType.Output).length;
  const need = cppnInputCount(substrate) + (supg ? 1 : 0);
  const problems: string[] = [];
  if (inputs !== need)
    problems.push(
      `${at}: the CPPN has ${inputs} inputs (bias included); ${supg ? 'a SUPG run on ' : ''}the substrate needs ${need}`,
    );
  if (supg && outputs <= SUPG_CPPN_OUTPUT)
    problems.push(
      `${at}: the CPPN has ${outputs} outputs; a SUPG run needs ${SUPG_CPPN_OUTPUT + 1} (link, weight, SUPG)`,
    );
  else if (outputs < 2) problems.push(`${at}: the CPPN has ${outputs} outputs; decoding needs 2 (link, weight)`);
  return problems;
}

/** The control step SUPG patterns are checked at when no bound proves them finite (the thesis's). */
const CHECK_CONTROL_DT = 1 / 60;

/** `inputs[3]`, `hidden[0]`: a node of the decoded network (inputs, outputs, hidden) by its layer. */
function nodeName(s: Substrate, node: number): string {
  const layer = layerOf(s, node);
  if (layer === Layer.Input) return `inputs[${node}]`;
  if (layer === Layer.Output) return `outputs[${node - s.inputs.length}]`;
  return `hidden[${node - s.inputs.length - s.outputs.length}]`;
}

/**
 * Every reason the genome does not decode onto the substrate to finite weights (empty when it
 * does), naming `at` (the genome's place in the file) and the substrate link of a bad weight.
 * Assumes a genome and substrate that passed their own checks.
 */
export function decodingProblems(
  genome: GenomeData,
  substrate: Substrate,
  at = 'genome',
  spec: RebuildSpec = {},
): string[] {
  const combination = rebuildProblems(spec);
  if (combination.length > 0) return combination;
  const fit = cppnFitProblems(genome, substrate, at, spec.supg !== undefined);
  if (fit.length > 0) return fit;
  let coordinate = 0;
  for (const layer of [substrate.inputs, substrate.hidden, substrate.outputs])
    for (const p of layer) for (const c of p) coordinate = Math.max(coordinate, Math.abs(c));
  if (spec.method === 'es-hyperneat') {
    // ES-HyperNEAT's hidden points lie in its quadtree's root square; its bias slot holds CPPN_Bias.
    const es = parseEsSettings(spec.esHyperneat ?? {});
    coordinate = Math.max(
      coordinate,
      Math.abs(es.Qtree_X) + es.Width,
      Math.abs(es.Qtree_Y) + es.Height,
      Math.abs(es.CPPN_Bias),
    );
  }
  // A SUPG query's time input runs from 0 to timeScale (its bias slot holds 1).
  const supg = spec.supg === undefined ? null : parseSupgSettings(spec.supg);
  if (supg) coordinate = Math.max(coordinate, supg.timeScale, 1);
  // The fixed decoder weighs a link by output 1, ES-HyperNEAT by output 0.
  const weightOutput = spec.method === 'es-hyperneat' ? 0 : 1;
  const bounds = cppnOutputBounds(genome, coordinate);
  const weightBound = bounds[weightOutput]! * substrate.maxWeight;
  if (weightBound <= 1e300 && (!supg || bounds[SUPG_CPPN_OUTPUT]! <= 1e300)) return [];
  const { network: net, patterns } = decodeGenome(decoderFor(substrate, spec), genome, spec.supg, CHECK_CONTROL_DT);
  if (patterns && !patterns.table.every(Number.isFinite))
    return [`${at}: the CPPN's SUPG output is not finite (its values overflow; are its weights far too large?)`];
  for (let t = 0; t < net.nodeCount; t++) {
    for (let k = net.rowStart[t]!; k < net.rowStart[t + 1]!; k++) {
      const w = net.weight[k]!;
      if (Number.isFinite(w)) continue;
      return [
        `${at}: the CPPN gives the substrate link ${nodeName(substrate, net.source[k]!)} → ${nodeName(substrate, t)} ` +
          `the weight ${w} (its values overflow; are its weights, slopes or shifts far too large?)`,
      ];
    }
  }
  return [];
}

/** Throws a GenomeFileError naming `file` when the genome does not decode to finite weights. */
export function assertDecodes(genome: GenomeData, substrate: Substrate, file: string, spec: RebuildSpec = {}): void {
  const problems = decodingProblems(genome, substrate, 'genome', spec);
  if (problems.length > 0) throw new GenomeFileError(file, problems);
}
