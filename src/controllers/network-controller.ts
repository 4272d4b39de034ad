/**
 * The spider's network controller: a Controller driven by a decoded substrate network. Each
 * control step writes the 56 body-grid inputs to input nodes 0..55, activates the network k times,
 * and copies output nodes 0..55 (network nodes 56..111) to the 56 outputs. With recurrentState 'flush' every step starts from
 * zero activations, as the thesis program did (Flush() before each step); 'keep' lets the
 * recurrent links carry state from one step to the next (reset() still clears it).
 *
 * outputOrigin says what a zero output means. 'mid-range' (the thesis): the middle of each joint's
 * range, a crouch the body slowly slides out of. 'rest-pose' (ours): the network's outputs are
 * added to the outputs that hold the rest pose (`restOutputs`: spiderNetworkController gives the
 * thesis spider's, computed once from its morphology), so an untrained network already stands and
 * evolution only has to learn departures from a stable stance — as the scripted sine gait does.
 *
 * heading says what the yaw input is measured from. 'world' (the thesis): the spawn heading, so a
 * walker steers back towards it whichever way it faces. 'takeover' (ours): the heading when the
 * controller was last reset — at a switch, or when an episode hands it the body — so it treats the
 * way it faces at a takeover as forward, as it did in training, however far earlier switches
 * turned the body. It assumes the normalised attitude (yaw/π in (−1, 1]). This is the one place
 * the yaw input is re-referenced; an episode's heading command (src/sim/sensors.ts) is already
 * subtracted from the yaw it gives. yawGain then scales it (clamped to [−1, 1]): with the
 * normalised attitude a 36° heading error is an input of 0.2, which a painted weight pattern
 * hardly tells from the pitch and roll beside it.
 *
 * turnInputGain adds the turn inputs (TURN_SLOTS): u·sin ωt and u·cos ωt, u the clamped, gained
 * heading error. A reactive network adds what its inputs give, so a heading error reaches the
 * joints as an offset; the turn inputs make it a change of the gait's own rhythm instead — more
 * stride on one side, less on the other, as a wheeled robot steers — which the CPPN can paint
 * with a weight that changes sign with the leg's side.
 *
 * inputLayout 'bilateral' rewrites the misc row into mirrored pairs (core/layout/bilateral-misc.ts)
 * for a network decoded on a bilateral substrate: together they make the controller left-right
 * symmetric (core/hyperneat/bilateral.ts).
 *
 * An optional SUPG layer (docs/supg.md) writes its painted patterns over (or onto) the network's
 * outputs before the rest-pose origin is added, so under 'rest-pose' SUPGs paint departures from
 * the rest pose; its foot-contact triggers read the raw inputs. Without one nothing changes.
 */
import { parseNetworkControllerSettings, type NetworkControllerSettings } from '../core/hyperneat/controller-settings';
import { SubstrateDecoder } from '../core/hyperneat/decode';
import type { NetworkDecoder } from '../core/hyperneat/network-decoder';
import type { SupgLayer } from '../core/hyperneat/supg-layer';
import type { Substrate } from '../core/hyperneat/substrate';
import { toBilateralMisc } from '../core/layout/bilateral-misc';
import { MISC_SLOTS, SLOT_COUNT, TURN_SLOTS } from '../core/layout/body-grid';
import type { GenomeData } from '../core/neat/genome-types';
import type { NetworkData } from '../core/network/network-data';
import { RecurrentNetwork } from '../core/network/recurrent-network';
import { restPoseOutputs } from '../sim/actuators';
import type { Controller } from '../sim/controller';
import { morphologyJointRanges } from '../sim/morphology/joint-ranges';
import { THESIS_MORPHOLOGY } from '../sim/morphology/thesis';

export class NetworkController implements Controller {
  readonly network: RecurrentNetwork;
  readonly settings: Readonly<NetworkControllerSettings>;
  /** Added to every output when outputOrigin is 'rest-pose', else null. */
  private readonly origin: Float64Array | null;
  /** Scratch for the inputs as the network reads them, when that differs from the sensors' (networkInputs); else null. */
  private readonly prepared: Float64Array | null;
  private readonly bilateral: boolean;
  private readonly yawGain: number;
  /** turnInputGain, or 0 without turn inputs. */
  private readonly turnGain: number;
  /** The yaw input at the last takeover; NaN until the first act after a reset. */
  private yawAtTakeover = Number.NaN;

  /**
   * `restOutputs`: the 56 outputs that hold the rest pose, required for outputOrigin 'rest-pose'.
   * `supg`: the SUPG layer applied to the network's outputs each step (none by default).
   */
  constructor(
    network: NetworkData | RecurrentNetwork,
    settings: Partial<NetworkControllerSettings> = {},
    restOutputs?: Float64Array,
    readonly supg: SupgLayer | null = null,
  ) {
    this.network = network instanceof RecurrentNetwork ? network : new RecurrentNetwork(network);
    this.settings = Object.freeze(parseNetworkControllerSettings(settings));
    if (this.settings.outputOrigin === 'rest-pose') {
      if (!restOutputs || restOutputs.length !== SLOT_COUNT) {
        throw new Error(
          `outputOrigin 'rest-pose' needs the ${SLOT_COUNT} rest-pose outputs (build it with spiderNetworkController)`,
        );
      }
      this.origin = Float64Array.from(restOutputs);
    } else {
      this.origin = null;
    }
    this.yawGain = this.settings.yawGain ?? 1;
    this.turnGain = this.settings.turnInputGain ?? 0;
    this.bilateral = this.settings.inputLayout === 'bilateral';
    this.prepared =
      this.settings.heading === 'takeover' || this.yawGain !== 1 || this.bilateral || this.turnGain > 0
        ? new Float64Array(SLOT_COUNT)
        : null;
    const { inputCount, outputCount } = this.network;
    if (inputCount !== SLOT_COUNT || outputCount !== SLOT_COUNT) {
      throw new Error(
        `a spider controller needs ${SLOT_COUNT} inputs and outputs; this network has ${inputCount} and ${outputCount}`,
      );
    }
  }

  reset(): void {
    this.network.flush();
    this.yawAtTakeover = Number.NaN;
    this.supg?.reset();
  }

  act(inputs: Float64Array, _time: number, outputs: Float64Array): void {
    const net = this.network;
    if (this.settings.recurrentState === 'flush') net.flush();
    net.setInputs(this.prepared ? this.networkInputs(inputs, this.prepared) : inputs);
    net.activateTimes(this.settings.activationsPerStep);
    net.readOutputs(outputs);
    this.supg?.apply(inputs, outputs);
    const origin = this.origin;
    if (origin) for (let i = 0; i < SLOT_COUNT; i++) outputs[i] = outputs[i]! + origin[i]!;
  }

  /**
   * The inputs with the yaw measured from the takeover heading (wrapped to (−1, 1]) and scaled by
   * yawGain, the turn inputs from it, then with inputLayout 'bilateral' the misc row in mirrored pairs.
   */
  private networkInputs(inputs: Float64Array, out: Float64Array): Float64Array {
    let d = inputs[MISC_SLOTS.yaw]!;
    if (this.settings.heading === 'takeover') {
      if (Number.isNaN(this.yawAtTakeover)) this.yawAtTakeover = d;
      d -= this.yawAtTakeover;
      if (d > 1) d -= 2;
      else if (d <= -1) d += 2;
    }
    out.set(inputs);
    if (this.turnGain > 0) {
      const g = d * this.turnGain;
      const u = g > 1 ? 1 : g < -1 ? -1 : g;
      out[TURN_SLOTS.sin] = u * inputs[MISC_SLOTS.sin2t]!;
      out[TURN_SLOTS.cos] = u * inputs[MISC_SLOTS.cos2t]!;
    }
    if (this.yawGain !== 1) {
      const v = d * this.yawGain;
      d = v > 1 ? 1 : v < -1 ? -1 : v;
    }
    out[MISC_SLOTS.yaw] = d;
    if (this.bilateral) toBilateralMisc(out);
    return out;
  }
}

const THESIS_REST_OUTPUTS = restPoseOutputs(morphologyJointRanges(THESIS_MORPHOLOGY));

/** A NetworkController for the thesis spider, whatever its outputOrigin. */
export function spiderNetworkController(
  network: NetworkData | RecurrentNetwork,
  settings: Partial<NetworkControllerSettings> = {},
  supg: SupgLayer | null = null,
): NetworkController {
  return new NetworkController(network, settings, THESIS_REST_OUTPUTS, supg);
}

/**
 * Decodes a genome onto a substrate (a bare substrate: the fixed decoder; or any decoder, e.g.
 * network-decoder.ts's decoderFor a run's method) and wraps it as a spider controller.
 */
export function spiderControllerFromGenome(
  genome: GenomeData,
  substrate: Substrate | NetworkDecoder,
  settings: Partial<NetworkControllerSettings> = {},
): NetworkController {
  const decoder = 'decode' in substrate ? substrate : new SubstrateDecoder(substrate);
  return new NetworkController(decoder.decode(genome), settings, THESIS_REST_OUTPUTS);
}
