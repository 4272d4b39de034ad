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
 * asked, when it asked for less.
 */
import { LEG_COUNT } from '../core/layout/body-grid';
import { sortedMedian } from '../core/math/median';
import { Episode } from '../sim/episode';
import { InterlockDetector } from '../sim/interlock';
import type { Vec3Out } from '../sim/spider-api';
import type { ControllerSpec } from '../controllers/controller-spec';
import { type ControllerSet, type Driver, driverFor, driverLabels, driverSpecs } from './drivers';
import { type Course, coursePolyline, distanceToPolyline } from './course';
import { findFalls } from './falls';
import { attachSwitcher } from '../controllers/episode-switcher';
import { wrapAngle } from '../core/math/angles';
import { DEFAULT_HEADING_COMMANDER, HeadingCommander, type Turn } from './heading-commander';
import { IDLE } from '../controllers/scripted-controllers';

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
  /** Mean speed along the path, units per simulated second. */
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

export function runCourse(
  course: Course,
  specs: ControllerSet,
  seed: number,
  options: CourseOptions = {},
): CourseSeedResult {
  const deadband = (options.deadbandDegrees ?? 10) * DEG;
  const episode = new Episode(IDLE, { task: 'walk' }, seed, {
    seconds: course.timeLimitSeconds,
    ignoreTaskStop: true,
  });
  const dt = episode.dt;
  const switcher = attachSwitcher(episode, driverSpecs(specs) as Record<Driver, ControllerSpec>, 'walk');
  const commander = new HeadingCommander(DEFAULT_HEADING_COMMANDER);
  const interlocks = new InterlockDetector(Math.round((options.interlockSeconds ?? 0.5) / dt));
  const legLeg = new Uint8Array(LEG_COUNT * LEG_COUNT);
  const vital = new Uint8Array(Math.round(course.timeLimitSeconds / dt) + 1);
  const line = coursePolyline(course);
  const p: Vec3Out = { x: 0, y: 0, z: 0 };

  let next = 0;
  let maxPathError = 0;
  let path = 0;
  let lastX = 0;
  let lastZ = 0;
  let finishedAt = -1;
  let scoredStarted = false;
  let open: OpenTurn | null = null;
  const turnSeconds: number[] = [];
  let turnsUnfinished = 0;

  while (!episode.done) {
    if (episode.phase === 'scored') {
      const spider = episode.spider;
      spider.sternumPosition(p);
      const heading = episode.heading();
      const t = episode.scoredTime;
      if (!scoredStarted) {
        scoredStarted = true;
        commander.reset();
        lastX = p.x;
        lastZ = p.z;
      }
      let turn: Turn = 0;
      if (finishedAt < 0) {
        const [wx, wz] = course.waypoints[next]!;
        const error = wrapAngle(Math.atan2(wx - p.x, wz - p.z) - heading);
        turn = error > deadband ? 1 : error < -deadband ? -1 : 0;
        if (open === null && turn !== 0 && Math.abs(error) > 45 * DEG)
          open = { start: t, heading, goal: Math.min(Math.abs(error), 90 * DEG) };
      }
      if (open && Math.abs(wrapAngle(heading - open.heading)) >= open.goal - 1e-9) {
        turnSeconds.push(t - open.start);
        open = null;
      }
      // A turning controller takes the turn when there is one: a switch is a takeover, so the command restarts.
      if (finishedAt < 0 && switcher.switchTo(driverFor(specs, 'walk', turn))) commander.reset();
      episode.headingCommand = commander.update(turn, heading, dt);
    }
    if (!episode.step()) break;
    if (episode.phase !== 'scored') continue;
    const spider = episode.spider;
    spider.sternumPosition(p);
    path += Math.hypot(p.x - lastX, p.z - lastZ);
    lastX = p.x;
    lastZ = p.z;
    vital[episode.scoredStepCount - 1] = spider.vitalContact() ? 1 : 0;
    spider.readLegLegContacts(legLeg);
    interlocks.step(legLeg);
    if (finishedAt >= 0) continue;
    maxPathError = Math.max(maxPathError, distanceToPolyline(line, p.x, p.z));
    const [wx, wz] = course.waypoints[next]!;
    if (Math.hypot(wx - p.x, wz - p.z) <= course.reachRadius) {
      if (open) {
        turnsUnfinished++;
        open = null;
      }
      next++;
      if (next === course.waypoints.length) {
        finishedAt = episode.scoredTime;
        switcher.switchTo('stand');
        episode.stop('course finished');
      }
    }
  }
  if (open) turnsUnfinished++;
  const merge = Math.round((options.fallMergeSeconds ?? 0.5) / dt);
  const falls = findFalls(vital, 0, episode.scoredStepCount, merge).length;
  const seconds = finishedAt >= 0 ? finishedAt : episode.scoredTime;
  return {
    seed,
    finished: finishedAt >= 0,
    waypointsReached: next,
    seconds,
    falls,
    interlocks: interlocks.events.length,
    maxPathError,
    turnSeconds,
    turnsUnfinished,
    speed: seconds > 0 ? path / seconds : 0,
  };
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
