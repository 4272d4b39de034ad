/**
 * How a run or a genome file says to rebuild a controller's network from a genome: the decoder
 * (`method`, `esHyperneat`, network-decoder.ts) and, with `supg`, the SUPG patterns painted on top
 * (docs/supg.md). Absent keys mean the fixed substrate and no SUPGs, so every run and file from
 * before the switches reads as before. Every front end decodes through `decodeGenome`.
 */
import type { GenomeData } from '../neat/genome-types';
import type { NetworkData } from '../network/network-data';
import { parseEsSettings } from './es-settings';
import type { DecoderSpec, NetworkDecoder } from './network-decoder';
import { decodeSupgGenome } from './supg-decode';
import type { SupgPatterns } from './supg-patterns';
import type { SupgSettingsInput } from './supg-settings';

export interface RebuildSpec extends DecoderSpec {
  /** SUPG settings (supg-settings.ts); absent: no SUPG layer (a plain CPPN, 7 inputs, 2 outputs). */
  supg?: SupgSettingsInput;
}

export interface DecodedGenome {
  network: NetworkData;
  /** The SUPG patterns to drive a SupgLayer with; null without SUPGs. */
  patterns: SupgPatterns | null;
}

/**
 * Decodes a genome with the run's decoder; with `supg`, links at t = 0 and the patterns tabled at
 * the control step `controlDt` (the episode's: a SUPG's timer counts its control steps).
 */
export function decodeGenome(
  decoder: NetworkDecoder,
  genome: GenomeData,
  supg: SupgSettingsInput | undefined,
  controlDt: number,
): DecodedGenome {
  if (supg === undefined) return { network: decoder.decode(genome), patterns: null };
  return decodeSupgGenome(genome, decoder, supg, controlDt);
}

/** Combinations of the switches that cannot be decoded, named by field (empty when all is well). */
export function rebuildProblems(spec: RebuildSpec): string[] {
  if (spec.supg === undefined || spec.method !== 'es-hyperneat') return [];
  // parseEsSettings throws on bad settings; those are reported by their own check.
  let leo = false;
  try {
    leo = parseEsSettings(spec.esHyperneat ?? {}).Leo;
  } catch {
    return [];
  }
  return leo
    ? ["esHyperneat.Leo: not with supg (Leo reads the CPPN's last output, which paints the SUPG patterns)"]
    : [];
}
