/**
 * The "drive a course live" session: src/control's course pilot (the same commands the keys give:
 * ↑, and ← / → held while the next waypoint is off the heading) with the drive slots' controllers,
 * stepped by the app's loop like any session. The HUD's trail draws the course line under the path.
 */
import { BUILT_IN_COURSES, type Course } from '../../control/course';
import { CourseRun, type CourseSeedResult } from '../../control/course-run';
import { type ControllerSet, type Driver, TURN_ROLES } from '../../control/drivers';
import type { Episode } from '../../sim/episode';
import type { Vec3Out } from '../../sim/spider-api';
import { describeEnd, EpisodeSession } from '../episode-session';
import type { SimSession } from '../session';
import { chooseSlot, type SlotFill, type SlotName } from './champion-slots';
import type { SwitchMark } from './drive-session';

/**
 * The pilot's controllers from the drive slots, by the slots' own rule: the slot that would serve
 * ↑ walks, and a turning slot serves its side when it is the one ↑ with that turn would choose.
 */
export function courseControllers(fills: Readonly<Record<SlotName, SlotFill>>): {
  set: ControllerSet;
  slots: Partial<Record<Driver, SlotName>>;
} {
  const slots: Partial<Record<Driver, SlotName>> = {
    stand: chooseSlot(fills, 'stand', null),
    walk: chooseSlot(fills, 'walk', null),
  };
  for (const side of TURN_ROLES) {
    const slot = chooseSlot(fills, 'walk', side === 'turn-left' ? 'left' : 'right');
    if (slot === side) slots[side] = slot;
  }
  const set: Partial<Record<Driver, SlotFill>> = {};
  for (const [driver, slot] of Object.entries(slots)) set[driver as Driver] = fills[slot];
  return { set: set as ControllerSet, slots };
}

export class CourseSession extends EpisodeSession implements SimSession {
  readonly course: Course;
  private run: CourseRun;
  private readonly controllers: ReturnType<typeof courseControllers>;
  private readonly start: Vec3Out = { x: 0, y: 0, z: 0 };
  private readonly p: Vec3Out = { x: 0, y: 0, z: 0 };
  private readonly marks: SwitchMark[] = [];
  private lastDriver: string;

  constructor(
    fills: Readonly<Record<SlotName, SlotFill>>,
    courseName = 'square',
    private readonly seed = 1,
  ) {
    super();
    const course = BUILT_IN_COURSES[courseName];
    if (!course) throw new Error(`no course '${courseName}' (${Object.keys(BUILT_IN_COURSES).join(', ')})`);
    this.course = course;
    this.controllers = courseControllers(fills);
    this.run = this.build();
    this.lastDriver = this.run.switcher.active;
  }

  private build(): CourseRun {
    const run = new CourseRun(this.course, this.controllers.set, this.seed);
    run.episode.spider.sternumPosition(this.start);
    this.marks.length = 0;
    return run;
  }

  protected get episode(): Episode {
    return this.run.episode;
  }
  /** The slot driving now (the HUD's controller line). */
  get controllerName(): SlotName {
    return this.controllers.slots[this.run.switcher.active]!;
  }
  slotLabel(slot: string): string {
    for (const [driver, s] of Object.entries(this.controllers.slots))
      if (s === slot) return this.controllers.set[driver as Driver]!.label;
    return slot;
  }
  distance(): number {
    this.run.episode.spider.sternumPosition(this.p);
    return Math.hypot(this.p.x - this.start.x, this.p.z - this.start.z);
  }
  get switches(): readonly SwitchMark[] {
    return this.marks;
  }
  /** The course line (x, z pairs) for the trail. */
  get courseLine(): Float64Array {
    return this.run.line;
  }
  get done(): boolean {
    return this.run.done;
  }
  /** The figures so far (final once done). */
  result(): CourseSeedResult {
    return this.run.result();
  }
  /** Waypoints reached so far. */
  get reached(): number {
    return this.run.next;
  }

  /** Steps the pilot (not the bare episode); a fall or the time limit is the course's result, not a failure. */
  override step(): void {
    if (this.failure) return;
    this.run.step();
    const active = this.run.switcher.active;
    if (active !== this.lastDriver) {
      this.lastDriver = active;
      this.marks.push({ time: this.time, slot: this.controllerName });
    }
    if (!this.run.episode.done) return;
    const result = this.run.episode.result();
    if (result.end === 'unhealthy' || result.end === 'controller-error') this.failure = describeEnd(result);
  }
  /** The course again from a fresh spider. */
  reset(): void {
    this.run = this.build();
    this.lastDriver = this.run.switcher.active;
    this.failure = null;
  }
}

/** The HUD's lines: progress while it runs, then the figures the CLI's course experiment reports. */
export function describeCourse(s: CourseSession): string[] {
  const r = s.result();
  const of = `${r.waypointsReached}/${s.course.waypoints.length} waypoints`;
  if (!s.done) return [`course ${s.course.name} running: ${of}, ${r.seconds.toFixed(0)} s`];
  const turns = r.turnSeconds.length ? r.turnSeconds.map((t) => t.toFixed(1)).join(', ') : '—';
  return [
    `course ${s.course.name}: ${r.finished ? `finished in ${r.seconds.toFixed(1)} s` : `not finished (${of} in ${r.seconds.toFixed(0)} s)`}`,
    `${r.falls} falls · ${r.interlocks} interlocks · path within ${r.maxPathError.toFixed(2)} of the line · speed ${r.speed.toFixed(2)} /s`,
    `turn to 90°: ${turns} s`,
  ];
}
