/**
 * A Controller driven by a decoded substrate network. Each control step writes the 56 body-grid
 * inputs to input nodes 0..55, activates the network k times, and copies output nodes 0..55
 * (network nodes 56..111) to the 56 outputs. With recurrentState 'flush' every step starts from
 * zero activations, as the thesis program did (Flush() before each step); 'keep' lets the
 * recurrent links carry state from one step to the next (reset() still clears it).
 */
import { z } from 'zod';
import type { Controller } from '../controller';
import { SLOT_COUNT } from '../layout/body-grid';
import type { GenomeData } from '../neat/genome-types';
import type { NetworkData } from '../network/network-data';
import { RecurrentNetwork } from '../network/recurrent-network';
import { SubstrateDecoder } from './decode';
import type { Substrate } from './substrate';

export type RecurrentState = 'flush' | 'keep';

export interface NetworkControllerSettings {
  /** Synchronous activations per control step (a signal crosses one link per activation). */
  activationsPerStep: number;
  recurrentState: RecurrentState;
}

export const DEFAULT_NETWORK_CONTROLLER_SETTINGS: Readonly<NetworkControllerSettings> = Object.freeze({
  activationsPerStep: 4,
  recurrentState: 'flush',
});

/** What the thesis's walking champion was evolved with. */
export const THESIS_WALKER_CONTROLLER_SETTINGS: Readonly<NetworkControllerSettings> = Object.freeze({
  activationsPerStep: 8,
  recurrentState: 'flush',
});

export const networkControllerSettingsSchema = z
  .object({
    activationsPerStep: z.number().int().min(1).max(1000),
    recurrentState: z.enum(['flush', 'keep']),
  })
  .strict();

/** Validates settings (missing keys take the defaults); lists every problem by key. */
export function parseNetworkControllerSettings(raw: unknown): NetworkControllerSettings {
  // keys left out (or undefined) take the defaults
  const given = raw !== null && typeof raw === 'object' && !Array.isArray(raw) ? Object.entries(raw).filter(([, v]) => v !== undefined) : undefined;
  const base = given ? { ...DEFAULT_NETWORK_CONTROLLER_SETTINGS, ...Object.fromEntries(given) } : raw;
  const parsed = networkControllerSettingsSchema.safeParse(base);
  if (!parsed.success) {
    const problems = parsed.error.issues.map((i) => `${i.path.join('.') || '(settings)'}: ${i.message}`);
    throw new Error(`invalid controller settings: ${problems.join('; ')}`);
  }
  return parsed.data;
}

export class NetworkController implements Controller {
  readonly network: RecurrentNetwork;
  readonly settings: Readonly<NetworkControllerSettings>;

  constructor(network: NetworkData | RecurrentNetwork, settings: Partial<NetworkControllerSettings> = {}) {
    this.network = network instanceof RecurrentNetwork ? network : new RecurrentNetwork(network);
    this.settings = Object.freeze(parseNetworkControllerSettings(settings));
    const { inputCount, outputCount } = this.network;
    if (inputCount !== SLOT_COUNT || outputCount !== SLOT_COUNT) {
      throw new Error(`a spider controller needs ${SLOT_COUNT} inputs and outputs; this network has ${inputCount} and ${outputCount}`);
    }
  }

  reset(): void {
    this.network.flush();
  }

  act(inputs: Float64Array, _time: number, outputs: Float64Array): void {
    const net = this.network;
    if (this.settings.recurrentState === 'flush') net.flush();
    net.setInputs(inputs);
    net.activateTimes(this.settings.activationsPerStep);
    net.readOutputs(outputs);
  }
}

/** Decodes a genome onto a substrate and wraps the network as a controller. */
export function controllerFromGenome(
  genome: GenomeData,
  substrate: Substrate | SubstrateDecoder,
  settings: Partial<NetworkControllerSettings> = {},
): NetworkController {
  const decoder = substrate instanceof SubstrateDecoder ? substrate : new SubstrateDecoder(substrate);
  return new NetworkController(decoder.decode(genome), settings);
}
