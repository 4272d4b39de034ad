/**
 * A Controller driven by a decoded substrate network. Each control step writes the 56 body-grid
 * inputs to input nodes 0..55, activates the network k times, and copies output nodes 0..55
 * (network nodes 56..111) to the 56 outputs. With recurrentState 'flush' every step starts from
 * zero activations, as the thesis program did (Flush() before each step); 'keep' lets the
 * recurrent links carry state from one step to the next (reset() still clears it).
 *
 * outputOrigin says what a zero output means. 'mid-range' (the thesis): the middle of each joint's
 * range, a crouch the body slowly slides out of. 'rest-pose' (ours): the network's outputs are
 * added to the outputs that hold the rest pose (`restOutputs`, which the simulation supplies: see
 * src/sim/spider-controller.ts), so an untrained network already stands and evolution only has
 * to learn departures from a stable stance — as the scripted sine gait does.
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
export type OutputOrigin = 'mid-range' | 'rest-pose';

export interface NetworkControllerSettings {
  /** Synchronous activations per control step (a signal crosses one link per activation). */
  activationsPerStep: number;
  recurrentState: RecurrentState;
  /** What a zero output means (see the file comment); 'mid-range' when absent. */
  outputOrigin?: OutputOrigin;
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
    outputOrigin: z.enum(['mid-range', 'rest-pose']).optional(),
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
  /** Added to every output when outputOrigin is 'rest-pose', else null. */
  private readonly origin: Float64Array | null;

  /** `restOutputs`: the 56 outputs that hold the rest pose, required for outputOrigin 'rest-pose'. */
  constructor(network: NetworkData | RecurrentNetwork, settings: Partial<NetworkControllerSettings> = {}, restOutputs?: Float64Array) {
    this.network = network instanceof RecurrentNetwork ? network : new RecurrentNetwork(network);
    this.settings = Object.freeze(parseNetworkControllerSettings(settings));
    if (this.settings.outputOrigin === 'rest-pose') {
      if (!restOutputs || restOutputs.length !== SLOT_COUNT) {
        throw new Error(`outputOrigin 'rest-pose' needs the ${SLOT_COUNT} rest-pose outputs (build the controller with src/sim/spider-controller.ts)`);
      }
      this.origin = Float64Array.from(restOutputs);
    } else {
      this.origin = null;
    }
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
    const origin = this.origin;
    if (origin) for (let i = 0; i < SLOT_COUNT; i++) outputs[i] = outputs[i]! + origin[i]!;
  }
}

/** Decodes a genome onto a substrate and wraps the network as a controller. */
export function controllerFromGenome(
  genome: GenomeData,
  substrate: Substrate | SubstrateDecoder,
  settings: Partial<NetworkControllerSettings> = {},
  restOutputs?: Float64Array,
): NetworkController {
  const decoder = substrate instanceof SubstrateDecoder ? substrate : new SubstrateDecoder(substrate);
  return new NetworkController(decoder.decode(genome), settings, restOutputs);
}
