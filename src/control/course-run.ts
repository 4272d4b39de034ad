/**
 * The course experiment: a pilot drives the spider round a course with the commands the drive
 * keys give — ↑ walk, ← / → turn while held (a HeadingCommander turning the episode's heading
 * command; a turning controller of that side drives meanwhile, when the set has one) — and, when
 * the course is done, ↓ stand. The pilot holds a turn while the next
 * waypoint's bearing is more than `deadbandDegrees` off the heading. Each seed is a pure function
 * of (controllers, course, seed, options).
 *
 * Measured per seed: whether every waypoint was reached in the time limit, falls (vital contact,
 * counted as the switching experiments count it: findFalls), leg interlocks, the largest distance
 * of the sternum from the course line, and for each turn the pilot began (a waypoint reached, the
 * next one more than 45° off) the seconds until the body had turned 90° — or as far as the turn
 * asked, when it asked for less. The pilot stands for a moment drawn from the seed before its first
 * ↑ (src/control/standing-start.ts), so that seeds differ.
 */
import { sortedMedian } from '../core/math/median';
import { Episode } from '../sim/episode';
import type { Vec3Out } from '../sim/spider-api';
import type { ControllerSpec } from '../controllers/controller-spec';
import { type ControllerSet, type Driver, driverFor, driverLabels, driverSpecs } from './drivers';
import { type Course, coursePolyline, distanceToPolyline } from './course';
import { attachSwitcher } from '../controllers/episode-switcher';
import { ScoredStepRecord } from './step-record';
import { wrapAngle } from '../core/math/angles';
import { HeadingCommander, type Turn, commanderSettingsFor } from './heading-commander';
import { IDLE } from '../controllers/scripted-controllers';
import type { ControllerSwitcher } from '../controllers/switcher';
import { standingStartSeconds } from './standing-start';

export interface CourseOptions {
  /** The pilot holds no turn while the bearing is within this many degrees of the heading. */
  readonly deadbandDegrees?: number;
  /** Leg-leg contact longer than this is an interlock (seconds). */
  readonly interlockSeconds?: number;
  /** Vital contact separated by less than this is one fall (seconds), as in the switching experiments. */
  readonly fallMergeSeconds?: number;
}

export interface CourseSeedResult {
  seed: number;
  finished: boolean;
  waypointsReached: number;
  /** Simulated seconds to the last waypoint, or the time limit. */
  seconds: number;
  falls: number;
  interlocks: number;
  maxPathError: number;
  /** Seconds from each turn command to 90° turned (or the turn asked for, if smaller). */
  turnSeconds: number[];
  /** Turns that never got there before the next waypoint or the end. */
  turnsUnfinished: number;
  /** Seconds stood before the first ↑ (drawn from the seed). */
  standSeconds: number;
  /** Mean speed along the path from the first ↑, units per simulated second. */
  speed: number;
}

const DEG = Math.PI / 180;
const byValue = (a: number, b: number) => a - b;

interface OpenTurn {
  start: number;
  heading: number;
  /** The turn the pilot wants (radians, magnitude), capped at 90°. */
  goal: number;
}

/**
 * One seed of the course, stepped like an Episode (the app runs one live: src/app/drive): the
 * pilot's command before each control step, the measures after it.
 */
export class CourseRun {
  readonly episode: Episode;
  readonly switcher: ControllerSwitcher<Driver>;
  readonly line: Float64Array;
  /** The waypoint the pilot is heading for (= waypoints.length once finished). */
  next = 0;
  private readonly deadband: number;
  /** The pilot stands until this scored time, then walks. */
  readonly standSeconds: number;
  private readonly dt: number;
  private readonly commander = new HeadingCommander();
  private readonly record: ScoredStepRecord;
  private readonly p: Vec3Out = { x: 0, y: 0, z: 0 };
  private maxPathError = 0;
  private path = 0;
  private lastX = 0;
  private lastZ = 0;
  private finishedAt = -1;
  private scoredStarted = false;
  private open: OpenTurn | null = null;
  private readonly turnSeconds: number[] = [];
  private turnsUnfinished = 0;
  /** Set when a step returned false: the run is over. */
  private ended = false;

  constructor(
    readonly course: Course,
    private readonly specs: ControllerSet,
    readonly seed: number,
    private readonly options: CourseOptions = {},
  ) {
    this.deadband = (options.deadbandDegrees ?? 10) * DEG;
    this.standSeconds = standingStartSeconds(seed);
    this.episode = new Episode(IDLE, { task: 'walk' }, seed, {
      seconds: course.timeLimitSeconds,
      ignoreTaskStop: true,
    });
    this.dt = this.episode.dt;
    this.switcher = attachSwitcher(this.episode, driverSpecs(specs) as Record<Driver, ControllerSpec>, 'stand');
    this.record = new ScoredStepRecord(
      Math.round(course.timeLimitSeconds / this.dt) + 1,
      Math.round((options.interlockSeconds ?? 0.5) / this.dt),
    );
    this.line = coursePolyline(course);
  }

  get done(): boolean {
    return this.episode.done;
  }
  get finished(): boolean {
    return this.finishedAt >= 0;
  }

  /** Advances one control step (preparation steps included); false once the run is over. */
  step(): boolean {
    const episode = this.episode;
    if (this.ended || episode.done) return this.end();
    if (episode.phase === 'scored') this.pilot();
    if (!episode.step()) return this.end();
    if (episode.phase !== 'scored') return true;
    const spider = episode.spider;
    const p = this.p;
    spider.sternumPosition(p);
    this.path += Math.hypot(p.x - this.lastX, p.z - this.lastZ);
    this.lastX = p.x;
    this.lastZ = p.z;
    this.record.record(spider, episode.scoredStepCount - 1);
    if (this.finishedAt < 0) this.followCourse();
    return episode.done ? this.end() : true;
  }

  /** Runs to the end of the course or the time limit. */
  run(): this {
    while (this.step());
    return this;
  }

  /** The figures so far (final once done). */
  result(): CourseSeedResult {
    const episode = this.episode;
    const merge = Math.round((this.options.fallMergeSeconds ?? 0.5) / this.dt);
    const falls = this.record.fallCount(0, episode.scoredStepCount, merge);
    const seconds = this.finishedAt >= 0 ? this.finishedAt : episode.scoredTime;
    return {
      seed: this.seed,
      finished: this.finishedAt >= 0,
      waypointsReached: this.next,
      seconds,
      falls,
      interlocks: this.record.interlockCount,
      maxPathError: this.maxPathError,
      turnSeconds: [...this.turnSeconds],
      // A turn still open when the run is over never got there.
      turnsUnfinished: this.turnsUnfinished + (this.open && this.ended ? 1 : 0),
      standSeconds: this.standSeconds,
      speed: seconds > this.standSeconds ? this.path / (seconds - this.standSeconds) : 0,
    };
  }

  private end(): false {
    this.ended = true;
    return false;
  }

  /** The path error, and the next waypoint once reached (the last one stands the spider and ends the run). */
  private followCourse(): void {
    const p = this.p;
    this.maxPathError = Math.max(this.maxPathError, distanceToPolyline(this.line, p.x, p.z));
    const [wx, wz] = this.course.waypoints[this.next]!;
    if (Math.hypot(wx - p.x, wz - p.z) > this.course.reachRadius) return;
    if (this.open) {
      this.turnsUnfinished++;
      this.open = null;
    }
    this.next++;
    if (this.next === this.course.waypoints.length) {
      this.finishedAt = this.episode.scoredTime;
      this.switcher.switchTo('stand');
      this.episode.stop('course finished');
    }
  }

  /** The pilot: ← / → held while the next waypoint's bearing is off the heading; the turn timer. */
  private pilot(): void {
    const episode = this.episode;
    const p = this.p;
    episode.spider.sternumPosition(p);
    const heading = episode.heading();
    const t = episode.scoredTime;
    if (!this.scoredStarted) {
      this.scoredStarted = true;
      this.commander.reset();
      this.lastX = p.x;
      this.lastZ = p.z;
    }
    if (t < this.standSeconds - 1e-9) {
      episode.headingCommand = this.commander.update(0, heading, this.dt);
      return;
    }
    let turn: Turn = 0;
    if (this.finishedAt < 0) {
      const [wx, wz] = this.course.waypoints[this.next]!;
      const error = wrapAngle(Math.atan2(wx - p.x, wz - p.z) - heading);
      turn = error > this.deadband ? 1 : error < -this.deadband ? -1 : 0;
      if (this.open === null && turn !== 0 && Math.abs(error) > 45 * DEG)
        this.open = { start: t, heading, goal: Math.min(Math.abs(error), 90 * DEG) };
    }
    const open = this.open;
    if (open && Math.abs(wrapAngle(heading - open.heading)) >= open.goal - 1e-9) {
      this.turnSeconds.push(t - open.start);
      this.open = null;
    }
    // A turning controller takes the turn when there is one: a switch is a takeover, so the command
    // restarts, moving as the incoming controller was trained to follow it.
    const driver = driverFor(this.specs, 'walk', turn);
    if (this.finishedAt < 0 && this.switcher.switchTo(driver))
      this.commander.reset(commanderSettingsFor(this.specs[driver]));
    episode.headingCommand = this.commander.update(turn, heading, this.dt);
  }
}

/** One seed of the course, run to its end. */
export function runCourse(
  course: Course,
  specs: ControllerSet,
  seed: number,
  options: CourseOptions = {},
): CourseSeedResult {
  return new CourseRun(course, specs, seed, options).run().result();
}

export interface CourseResult {
  course: string;
  /** The label of each controller the pilot had (stand, walk and the turning ones there are). */
  controllers: Partial<Record<Driver, string>>;
  runs: CourseSeedResult[];
  totals: {
    seeds: number;
    finished: number;
    falls: number;
    interlocks: number;
    maxPathError: number;
    medianTurn90Seconds: number | null;
    medianSeconds: number | null;
    medianSpeed: number | null;
  };
}

/** The course on seeds firstSeed … firstSeed + seeds − 1. */
export function runCourseExperiment(
  course: Course,
  specs: ControllerSet,
  seeds: number,
  firstSeed = 1,
  options: CourseOptions = {},
): CourseResult {
  const runs: CourseSeedResult[] = [];
  for (let s = firstSeed; s < firstSeed + seeds; s++) runs.push(runCourse(course, specs, s, options));
  const allTurns = runs.flatMap((r) => r.turnSeconds);
  const done = runs.filter((r) => r.finished);
  return {
    course: course.name,
    controllers: driverLabels(specs),
    runs,
    totals: {
      seeds: runs.length,
      finished: done.length,
      falls: runs.reduce((n, r) => n + r.falls, 0),
      interlocks: runs.reduce((n, r) => n + r.interlocks, 0),
      maxPathError: runs.reduce((m, r) => Math.max(m, r.maxPathError), 0),
      medianTurn90Seconds: sortedMedian(allTurns.sort(byValue)),
      medianSeconds: sortedMedian(done.map((r) => r.seconds).sort(byValue)),
      medianSpeed: sortedMedian(runs.map((r) => r.speed).sort(byValue)),
    },
  };
}
