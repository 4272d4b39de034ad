/**
 * Turning by command, as the drive keys and the course pilot give it: while a turn is held the
 * commanded heading change (Episode.headingCommand, radians, counter-clockwise seen from above)
 * moves at a fixed rate, and it never runs more than `maxLead` ahead of (or behind) the heading
 * the body actually turned since the takeover — so a walker that cannot keep up is asked for "as
 * fast as you can", and letting go of the key leaves it at most `maxLead` to make up.
 * A takeover (a switch, a reset) restarts the command from 0: the controller re-references its
 * heading then (controller heading 'takeover').
 */
import { wrapAngle } from '../core/math/angles';
import type { ControllerSpec } from '../controllers/controller-spec';

export type Turn = -1 | 0 | 1;

export interface HeadingCommanderSettings {
  /** Radians per second the command moves while a turn is held. */
  readonly rate: number;
  /** Largest gap between the command and the turn actually made, radians. */
  readonly maxLead: number;
}

export const DEFAULT_HEADING_COMMANDER: HeadingCommanderSettings = Object.freeze({
  rate: Math.PI / 3, // 60°/s
  maxLead: Math.PI / 3, // 60°
});

const DEG = Math.PI / 180;

/**
 * How a held key moves the command for the controller that drives: as in the task it was evolved
 * on (ControllerSpec.command), else as the drive keys move it (DEFAULT_HEADING_COMMANDER).
 */
export function commanderSettingsFor(spec: Pick<ControllerSpec, 'command'> | undefined): HeadingCommanderSettings {
  const c = spec?.command;
  if (!c) return DEFAULT_HEADING_COMMANDER;
  return { rate: c.rateDegrees * DEG, maxLead: (c.maxLeadDegrees ?? 180) * DEG };
}

export class HeadingCommander {
  /** The command to hand the episode (radians since the takeover). */
  command = 0;
  /** The turn made since the takeover, unwrapped (radians), and the heading last seen. */
  private turned = 0;
  private last = 0;
  /** False from a reset until the first update, which takes the heading then as the start. */
  private started = false;

  private current: HeadingCommanderSettings;

  constructor(settings: HeadingCommanderSettings = DEFAULT_HEADING_COMMANDER) {
    this.current = checked(settings);
  }

  get settings(): HeadingCommanderSettings {
    return this.current;
  }

  /**
   * A takeover: the command restarts from 0 at the heading the body has now, moving from here as
   * `settings` say (the incoming controller's: commanderSettingsFor); absent: as before.
   */
  reset(settings?: HeadingCommanderSettings): void {
    if (settings) this.current = checked(settings);
    this.command = 0;
    this.started = false;
    this.turned = 0;
  }

  /** The turn made since the takeover (radians, unwrapped: two full left turns are 4π). */
  get turnedSinceTakeover(): number {
    return this.turned;
  }

  /**
   * One control step: `turn` +1 left, −1 right, 0 none; `heading` the body's world yaw now
   * (radians); returns the command for this step.
   */
  update(turn: Turn, heading: number, dt: number): number {
    if (!this.started) {
      this.started = true;
      this.last = heading;
    }
    this.turned += wrapAngle(heading - this.last);
    this.last = heading;
    const c = this.command + turn * this.current.rate * dt;
    // A held key never pushes the command past the lead, but a body that turned away from it
    // does not drag it back either; so a command left outside the band (the body turned the
    // other way after the key was let go) stays there until a key moves it back towards the body.
    const lead = this.current.maxLead;
    const upper = Math.max(this.command, this.turned + lead);
    const lower = Math.min(this.command, this.turned - lead);
    this.command = Math.min(upper, Math.max(lower, c));
    return this.command;
  }
}

function checked(settings: HeadingCommanderSettings): HeadingCommanderSettings {
  if (!(settings.rate > 0) || !(settings.maxLead > 0))
    throw new Error('heading commander: rate and maxLead must be positive');
  return settings;
}
