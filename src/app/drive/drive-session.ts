/**
 * Drive mode's simulation: one open-ended live Episode whose controller the driver switches
 * between the slots (stand, steer, turn-left, turn-right, walk). A switch keeps the body where it
 * is (same spider, same clock) and starts the incoming controller from a clean state; the switch log feeds the HUD's
 * speed chart marks. Reset builds a fresh spider with the active slot's controller. The switching
 * itself is src/controllers' ControllerSwitcher (the same strategy the switching experiments
 * measure). Turning: while a turn is held the episode's heading command moves (HeadingCommander,
 * as in the course and robustness experiments), restarting from 0 at every takeover.
 */
import type { Controller } from '../../sim/controller';
import { attachSwitcher, episodeController } from '../../controllers/episode-switcher';
import { IDLE } from '../../controllers/scripted-controllers';
import type { ControllerSwitcher, IncomingState } from '../../controllers/switcher';
import { HeadingCommander, type Turn, commanderSettingsFor } from '../../control/heading-commander';
import { Episode } from '../../sim/episode';
import { createSpider, type SpiderPhysics } from '../../sim/physics/spider';
import type { Vec3Out } from '../../sim/spider-api';
import { EpisodeSession } from '../episode-session';
import type { SimSession } from '../session';
import {
  isSlotName,
  mirroredFill,
  SLOT_NAMES,
  scriptedFill,
  type SlotFill,
  type SlotName,
  turningTwin,
} from './champion-slots';

/** Fixed: a reset replays the same run. */
const DRIVE_SEED = 1;

export interface SwitchMark {
  /** Simulated seconds at the switch. */
  time: number;
  slot: SlotName;
}

export class DriveSession extends EpisodeSession implements SimSession {
  readonly controllerNames: readonly string[] = SLOT_NAMES;
  private readonly fills: Record<SlotName, SlotFill>;
  private active: SlotName;
  protected episode!: Episode;
  private spider!: SpiderPhysics;
  private switcher!: ControllerSwitcher<SlotName>;
  private incomingState: IncomingState;
  private readonly start: Vec3Out = { x: 0, y: 0, z: 0 };
  private readonly scratch: Vec3Out = { x: 0, y: 0, z: 0 };
  private readonly marks: SwitchMark[] = [];
  private commander = new HeadingCommander();
  private turnNow: Turn = 0;
  /** Bumped on every switch, assignment and reset, so views know to redraw. */
  revision = 0;

  /** Slots left out hold their stand-in (or nothing). */
  constructor(
    fills: Partial<Record<SlotName, SlotFill>>,
    initial: SlotName = 'stand',
    incoming: IncomingState = 'reset',
  ) {
    super();
    this.fills = Object.fromEntries(SLOT_NAMES.map((s) => [s, fills[s] ?? scriptedFill(s)])) as Record<
      SlotName,
      SlotFill
    >;
    for (const slot of SLOT_NAMES) this.fills[slot] = mirroredFill(this.fills, slot) ?? this.fills[slot];
    this.active = initial;
    this.incomingState = incoming;
    this.build();
  }

  get controllerName(): string {
    return this.active;
  }
  get morphology(): SpiderPhysics['morphology'] {
    return this.spider.morphology;
  }
  /** What fills each slot now. */
  fill(slot: SlotName): SlotFill {
    return this.fills[slot];
  }
  slotLabel(slot: string): string {
    return isSlotName(slot) ? this.fills[slot].label : slot;
  }
  /** What fills every slot now. */
  get allFills(): Record<SlotName, SlotFill> {
    return { ...this.fills };
  }
  /** Switches since the last reset, oldest first. */
  get switches(): readonly SwitchMark[] {
    return this.marks;
  }
  /** The controller moving the spider now (the substrate view reads its network). */
  get activeController(): Controller {
    return this.switcher.activeController;
  }
  /** What the incoming controller's recurrent state does at a switch: 'reset' or 'carry'. */
  get incoming(): IncomingState {
    return this.incomingState;
  }
  set incoming(mode: IncomingState) {
    if (mode === this.incomingState) return;
    this.incomingState = mode;
    this.switcher.configure({ incoming: mode });
  }
  /** The episode's last sensor inputs and controller outputs (for live activations). */
  get io(): { inputs: Float64Array; outputs: Float64Array } {
    return { inputs: this.episode.inputs, outputs: this.episode.outputs };
  }

  /** The turn held now: +1 left, −1 right, 0 none (the heading command moves while it is held). */
  get turn(): Turn {
    return this.turnNow;
  }
  set turn(turn: Turn) {
    this.turnNow = turn;
  }
  /**
   * The world heading the controller is asked for (radians, counter-clockwise): the takeover
   * heading plus the command; null while nothing is asked beyond what the body has turned.
   */
  get commandedHeading(): number | null {
    const lag = this.episode.headingCommand - this.commander.turnedSinceTakeover;
    if (this.turnNow === 0 && Math.abs(lag) < Math.PI / 180) return null;
    return this.heading() + lag;
  }

  /** One control step; in the scored phase the held turn moves the heading command first. */
  override step(): void {
    if (this.episode.phase === 'scored') {
      this.episode.headingCommand = this.commander.update(this.turnNow, this.heading(), this.controlDt);
    }
    super.step();
  }

  /** Horizontal distance from where the spider stood after the reset. */
  distance(): number {
    this.spider.sternumPosition(this.scratch);
    return Math.hypot(this.scratch.x - this.start.x, this.scratch.z - this.start.z);
  }

  /** Switch slot; the body keeps its state (see `incoming` for the network's). No-op if active. */
  setController(name: string): void {
    if (!isSlotName(name)) throw new Error(`unknown drive slot '${name}'; known: ${SLOT_NAMES.join(', ')}`);
    if (this.fills[name].origin === 'empty') throw new Error(`the ${name} slot is empty: put a genome into it first`);
    if (!this.switcher.switchTo(name)) return;
    this.active = name;
    this.takeover();
    this.marks.push({ time: this.time, slot: name });
    this.revision++;
  }

  /** Puts another controller into a slot (takes over at once if that slot is active). */
  assign(slot: SlotName, fill: SlotFill): void {
    this.put(slot, fill);
    // A turning slot without a genome of its own follows its twin's (mirrored), or empties with it.
    const twin = turningTwin(slot);
    if (twin)
      for (const s of [twin, slot]) {
        const mirrored = mirroredFill(this.fills, s);
        if (mirrored) this.put(s, mirrored);
      }
    this.revision++;
  }

  private put(slot: SlotName, fill: SlotFill): void {
    this.fills[slot] = fill;
    this.switcher.replace(slot, episodeController(this.episode, fill));
    if (slot === this.active) this.takeover();
  }

  /**
   * A new controller drives: it re-references its heading, so the command starts again from 0,
   * moving as that controller was trained to follow it.
   */
  private takeover(): void {
    this.commander.reset(commanderSettingsFor(this.fills[this.active]));
    this.episode.headingCommand = 0;
  }

  reset(): void {
    this.build();
  }

  private build(): void {
    const spider = createSpider({});
    this.spider = spider;
    this.episode = new Episode(IDLE, { task: 'walk' }, DRIVE_SEED, {
      seconds: Infinity,
      ignoreTaskStop: true,
      spiderFactory: () => spider,
    });
    // The episode is built with IDLE; the switcher over the slots replaces it before any step.
    this.switcher = attachSwitcher(this.episode, this.fills, this.active, { incoming: this.incomingState });
    spider.sternumPosition(this.start);
    this.commander = new HeadingCommander(commanderSettingsFor(this.fills[this.active]));
    this.failure = null;
    this.marks.length = 0;
    this.revision++;
  }
}
