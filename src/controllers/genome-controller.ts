/**
 * A genome decoded once, as its run or genome file says (the decoder, and SUPGs when `supg` is set:
 * docs/supg.md), with `create` giving a fresh spider controller over it: its own network state
 * and, with SUPGs, its own leg timers. Every place that builds a controller from a genome — the
 * evaluator, replays, lead-ins, the page's slots and replays — comes here, so a controller is
 * rebuilt the way it was scored.
 */
import type { NetworkControllerSettings } from '../core/hyperneat/controller-settings';
import { decodeGenome, type RebuildSpec } from '../core/hyperneat/genome-network';
import type { NetworkDecoder } from '../core/hyperneat/network-decoder';
import { SupgLayer } from '../core/hyperneat/supg-layer';
import type { SupgPatterns } from '../core/hyperneat/supg-patterns';
import type { GenomeData } from '../core/neat/genome-types';
import type { NetworkData } from '../core/network/network-data';
import { resolveSpiderOptions } from '../sim/physics/options';
import { type NetworkController, spiderNetworkController } from './network-controller';

/** The spider's default control step, which SUPG patterns are tabled at where no run says otherwise. */
export const DEFAULT_CONTROL_DT = resolveSpiderOptions().controlDt;

export interface DecodedController {
  readonly network: NetworkData;
  /** The SUPG patterns (null without SUPGs). */
  readonly patterns: SupgPatterns | null;
  create(): NetworkController;
}

export function decodedController(
  decoder: NetworkDecoder,
  genome: GenomeData,
  spec: Pick<RebuildSpec, 'supg'>,
  settings: Partial<NetworkControllerSettings>,
  controlDt = DEFAULT_CONTROL_DT,
): DecodedController {
  const { network, patterns } = decodeGenome(decoder, genome, spec.supg, controlDt);
  return {
    network,
    patterns,
    create: () => spiderNetworkController(network, settings, patterns ? new SupgLayer(patterns) : null),
  };
}
