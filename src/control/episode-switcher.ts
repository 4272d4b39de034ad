/**
 * A switcher over controller specs, built for one live episode: each spec's controller is made for
 * the episode's spider, and one evolved with other sensor settings than the episode's gets them
 * through a SensorAdapter. What the app's drive mode and the experiments both use.
 */
import type { Controller } from '../core/controller';
import type { JointRanges } from '../sim/actuators';
import type { SensorSettings } from '../sim/sensors';
import { SensorAdapter, type SensorSource } from './sensor-adapter';
import { ControllerSwitcher, type SwitcherSettings } from './switcher';

/** How to build a controller for one episode's spider (each episode gets fresh controllers). */
export interface ControllerSpec {
  /** What it is, for reports: 'rest-pose', 'sine-gait', a file name. */
  readonly label: string;
  create(joints: JointRanges): Controller;
  /** The sensor settings it was evolved with; absent: the episode's own. */
  readonly sensors?: SensorSettings;
}

/** An episode as the switcher needs it: its spider and the state it reads before every act. */
export interface SwitchableEpisode extends SensorSource {
  setController(controller: Controller, reset?: boolean): void;
}

/**
 * Builds the switcher, installs it as the episode's controller (resetting it) and returns it.
 * Switch with `switcher.switchTo(name)` between steps.
 */
export function attachSwitcher<N extends string>(
  episode: SwitchableEpisode,
  specs: Readonly<Record<N, ControllerSpec>>,
  initial: NoInfer<N>,
  settings: Partial<SwitcherSettings> = {},
): ControllerSwitcher<N> {
  const controllers = {} as Record<N, Controller>;
  for (const name of Object.keys(specs) as N[]) {
    const spec = specs[name];
    const c = spec.create(episode.spider);
    controllers[name] = spec.sensors ? new SensorAdapter(c, spec.sensors, episode) : c;
  }
  const switcher = new ControllerSwitcher<N>(controllers, initial, settings);
  episode.setController(switcher, true);
  return switcher;
}
