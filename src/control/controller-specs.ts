/**
 * How the thesis program ran its champions, for the switching experiments over MultiNEAT genomes:
 * raw Euler angles for the attitude, sin 2t / cos 2t for the walker and a constant clock for the
 * stander; 8 activations per step for the walker, 4 for the stander; a flushed network every step.
 */
import type { NetworkControllerSettings } from '../core/hyperneat/controller-settings';
import type { SensorSettings } from '../sim/sensors';
import type { Role } from './drivers';

export function thesisSensors(role: Role): SensorSettings {
  return { attitude: 'thesis-raw', clock: role === 'walk' ? 'sin-cos' : 'constant' };
}
export function thesisControllerSettings(role: Role): NetworkControllerSettings {
  return { activationsPerStep: role === 'walk' ? 8 : 4, recurrentState: 'flush' };
}
