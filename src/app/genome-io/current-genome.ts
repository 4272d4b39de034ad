/**
 * The app's selected genome: what the substrate and CPPN views show, what "download" and "share"
 * give, and what drive mode can put into a slot. It comes from a file, a drop, a share link, the
 * test hook or the evolution's champion. A bad load never reaches here: only validated files do,
 * so a failed load leaves the selection as it was.
 */
import type { GenomeFile } from '../../core/genome-io/genome-file';
import { decodeGenome } from '../../core/hyperneat/genome-network';
import { decoderFor } from '../../core/hyperneat/network-decoder';
import { DEFAULT_CONTROL_DT } from '../../controllers/genome-controller';
import { connectionCount, type NetworkData } from '../../core/network/network-data';

export interface SelectedGenome {
  file: GenomeFile;
  /** Canonical genome-file text (what download and share give). */
  text: string;
  /** Where it came from ("walk.json", "share link", "champion of generation 3"). */
  source: string;
  /** The decoded substrate network and its connection count. */
  network: NetworkData;
  connections: number;
}

export type GenomeListener = (genome: SelectedGenome | null) => void;

export class CurrentGenome {
  private selected: SelectedGenome | null = null;
  private readonly listeners: GenomeListener[] = [];

  get value(): SelectedGenome | null {
    return this.selected;
  }

  /** Selects a validated genome file (decodes it once; throws only if decoding itself fails). */
  set(file: GenomeFile, text: string, source: string): SelectedGenome {
    // Rebuilt with the method the file records (absent: the fixed substrate); a SUPG genome's links at t = 0.
    const { network } = decodeGenome(decoderFor(file.substrate, file), file.genome, file.supg, DEFAULT_CONTROL_DT);
    const g: SelectedGenome = { file, text, source, network, connections: connectionCount(network) };
    this.selected = g;
    for (const l of this.listeners) l(g);
    return g;
  }

  onChange(listener: GenomeListener): void {
    this.listeners.push(listener);
  }
}
