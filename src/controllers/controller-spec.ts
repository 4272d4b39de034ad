/**
 * How to build a controller for one episode's spider: what the switcher, the switching experiments,
 * the drive mode's slots and the CLI all pass around. Scripted controllers come from
 * scripted-controllers.ts; an evolved one from genomeSpec / genomeFileSpec, which decode the
 * genome once so that every `create` is a fresh NetworkController (its own state) over one network.
 */
import type { Controller } from '../sim/controller';
import type { GenomeFile } from '../core/genome-io/genome-file';
import type { RebuildSpec } from '../core/hyperneat/genome-network';
import { decoderFor } from '../core/hyperneat/network-decoder';
import type { NetworkControllerSettings } from '../core/hyperneat/controller-settings';
import type { Substrate } from '../core/hyperneat/substrate';
import type { GenomeData } from '../core/neat/genome-types';
import { connectionCount } from '../core/network/network-data';
import type { JointRanges } from '../sim/actuators';
import { DEFAULT_SENSOR_SETTINGS, type SensorSettings } from '../sim/sensors';
import { decodedController } from './genome-controller';

export interface ControllerSpec {
  /** What it is, for reports and read-outs: 'rest-pose', 'sine-gait', a file name. */
  readonly label: string;
  /** A fresh controller for this spider (networks hold state: one per episode or slot). */
  create(joints: JointRanges): Controller;
  /** The sensor settings it was evolved with; absent: the episode's own. */
  readonly sensors?: SensorSettings;
  /** How the heading command moved in the task it was evolved on; absent: it was not evolved to one. */
  readonly command?: TrainedCommand;
}

/**
 * The heading command a controller was evolved to follow (its walk task's `steer` schedule): the
 * rate, degrees per second, and the most it ran ahead of the turn made. A turning controller sees
 * its heading error through the yaw input, so it is commanded as it was trained: one evolved at
 * 24°/s with the command at most 60° ahead may turn the wrong way when asked for 60° at once.
 */
export interface TrainedCommand {
  readonly rateDegrees: number;
  readonly maxLeadDegrees?: number;
}

/** The command a genome file's task trained it to (its `steer` block), or none. */
function trainedCommand(task: Record<string, unknown> | undefined): TrainedCommand | undefined {
  const steer = task?.steer as { turnRateDegrees?: unknown; maxLeadDegrees?: unknown } | undefined;
  if (typeof steer?.turnRateDegrees !== 'number') return undefined;
  return {
    rateDegrees: steer.turnRateDegrees,
    ...(typeof steer.maxLeadDegrees === 'number' ? { maxLeadDegrees: steer.maxLeadDegrees } : {}),
  };
}

/** A spec over an evolved network, with the size of the decoded network. */
export interface GenomeSpec extends ControllerSpec {
  /** Substrate connections of the decoded network. */
  readonly connections: number;
}

export function genomeSpec(
  label: string,
  genome: GenomeData,
  substrate: Substrate,
  controller: Partial<NetworkControllerSettings>,
  sensors?: SensorSettings,
  method: RebuildSpec = {},
): GenomeSpec {
  // SUPG patterns tabled at the spider's default control step (what drive mode and experiments run).
  const decoded = decodedController(decoderFor(substrate, method), genome, method, controller);
  return {
    label,
    connections: connectionCount(decoded.network),
    create: decoded.create,
    ...(sensors ? { sensors } : {}),
  };
}

/** A genome file's controller: its settings (with overrides), and its sensors when it records them. */
export function genomeFileSpec(
  label: string,
  file: Pick<
    GenomeFile,
    'genome' | 'substrate' | 'controller' | 'sensors' | 'method' | 'esHyperneat' | 'supg' | 'task'
  >,
  overrides: Partial<NetworkControllerSettings> = {},
): GenomeSpec {
  // A file's sensors (when it records them) fill in the defaults it was evolved with.
  const sensors = file.sensors ? { ...DEFAULT_SENSOR_SETTINGS, ...file.sensors } : undefined;
  // Rebuilt with the method and SUPGs the file records (absent: the fixed substrate, none).
  const spec = genomeSpec(label, file.genome, file.substrate, { ...file.controller, ...overrides }, sensors, file);
  const command = trainedCommand(file.task);
  return command ? { ...spec, command } : spec;
}
