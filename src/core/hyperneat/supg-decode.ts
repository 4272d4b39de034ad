/**
 * Decoding a SUPG genome (docs/supg.md): the substrate's links from the CPPN at t = 0 (either
 * decoder, unchanged, through the time slice), and every SUPG's pattern tabled at the control
 * step. Done once per genome; the layer then costs a table read per SUPG per step.
 */
import type { CppnOptions } from '../cppn/cppn-network';
import type { GenomeData } from '../neat/genome-types';
import type { NetworkData } from '../network/network-data';
import { SubstrateDecoder } from './decode';
import { compileFor, type NetworkDecoder } from './network-decoder';
import { timeSliceCppn } from './supg-cppn';
import { SupgPatterns } from './supg-patterns';
import { parseSupgSettings, type SupgSettingsInput } from './supg-settings';
import type { Substrate } from './substrate';

export interface SupgDecode {
  network: NetworkData;
  patterns: SupgPatterns;
}

export function decodeSupgGenome(
  genome: GenomeData,
  substrate: Substrate | NetworkDecoder,
  supg: SupgSettingsInput,
  controlDt: number,
  options?: CppnOptions,
): SupgDecode {
  // A bare substrate: the fixed decoder; an ES-HyperNEAT decoder places the hidden neurons as it would.
  const decoder = 'decodeCppn' in substrate ? substrate : new SubstrateDecoder(substrate);
  const cppn = compileFor(decoder, genome, options);
  const network = decoder.decodeCppn(timeSliceCppn(cppn, decoder.substrate));
  return { network, patterns: new SupgPatterns(cppn, decoder.substrate, parseSupgSettings(supg), controlDt) };
}
