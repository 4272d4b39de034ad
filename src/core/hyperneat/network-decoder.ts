/**
 * One way for every caller to turn a genome into a controller network, whichever decoder a run
 * or a genome file names: the thesis's fixed substrate (`hyperneat`, decode.ts) or ES-HyperNEAT
 * (`es-hyperneat`, es-decode.ts: hidden neurons placed where the CPPN's pattern varies). A spec
 * without a method is plain HyperNEAT, so settings and files from before the switch read as before.
 */
import { compileCppn, type CppnNetwork, type CppnOptions } from '../cppn/cppn-network';
import type { GenomeData } from '../neat/genome-types';
import type { NetworkData } from '../network/network-data';
import { SubstrateDecoder } from './decode';
import { compileEsCppn, EsSubstrateDecoder } from './es-decode';
import type { EsSettingsInput } from './es-settings';
import type { Substrate } from './substrate';

export const DECODE_METHODS = ['hyperneat', 'es-hyperneat'] as const;
export type DecodeMethod = (typeof DECODE_METHODS)[number];

/** What both decoders do; a decoder owns its scratch and is reused across genomes. */
export interface NetworkDecoder {
  readonly substrate: Substrate;
  decode(genome: GenomeData, options?: CppnOptions): NetworkData;
  /** Decodes a CPPN compiled for this decoder (compileFor); a SUPG run passes a time slice of one. */
  decodeCppn(cppn: CppnNetwork): NetworkData;
}

/** The genome's CPPN compiled as this decoder's `decode` compiles it (ES-HyperNEAT: its bias takes CPPN_Bias). */
export function compileFor(decoder: NetworkDecoder, genome: GenomeData, options?: CppnOptions): CppnNetwork {
  return decoder instanceof EsSubstrateDecoder ? compileEsCppn(genome, options) : compileCppn(genome, options);
}

/** How a network is decoded, as run settings and genome files record it (absent: hyperneat). */
export interface DecoderSpec {
  method?: DecodeMethod;
  /** ES-HyperNEAT's settings (es-settings.ts); only with method 'es-hyperneat'. */
  esHyperneat?: EsSettingsInput;
}

export function makeDecoder(
  substrate: Substrate,
  method: DecodeMethod = 'hyperneat',
  esSettings: EsSettingsInput = {},
): NetworkDecoder {
  return method === 'es-hyperneat' ? new EsSubstrateDecoder(substrate, esSettings) : new SubstrateDecoder(substrate);
}

/** The decoder a run's settings or a genome file's sections name. */
export function decoderFor(substrate: Substrate, spec: DecoderSpec = {}): NetworkDecoder {
  return makeDecoder(substrate, spec.method, spec.esHyperneat);
}
