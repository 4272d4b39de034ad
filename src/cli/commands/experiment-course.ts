/**
 * `experiment course`: the steering experiment (src/control/course-run.ts) from the command line.
 * Without --stand/--walk/--turn-left/--turn-right it drives the bundled controllers (public/genomes).
 */
import { existsSync, readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { BUILT_IN_COURSES, type Course, parseCourse } from '../../control/course';
import { type CourseResult, runCourseExperiment } from '../../control/course-run';
import { type ControllerSet, type Driver, TURN_ROLES } from '../../control/drivers';
import { numberArg, UsageError } from '../args';
import { runAndReport, seedRange } from './experiment-output';

const bundled = (role: Driver) => fileURLToPath(new URL(`../../../public/genomes/${role}.json`, import.meta.url));

/** The bundled controller files, which `--stand`/`--walk`/`--turn-left`/`--turn-right` replace (turning ones when shipped). */
export const BUNDLED_GENOMES: Readonly<Partial<Record<Driver, string>>> = {
  stand: bundled('stand'),
  walk: bundled('walk'),
  ...Object.fromEntries(TURN_ROLES.filter((r) => existsSync(bundled(r))).map((r) => [r, bundled(r)])),
};

function loadCourse(name: string): Course {
  const builtIn = BUILT_IN_COURSES[name];
  if (builtIn) return builtIn;
  let text: string;
  try {
    text = readFileSync(name, 'utf8');
  } catch (e) {
    throw new UsageError(
      `--course: '${name}' is neither ${Object.keys(BUILT_IN_COURSES).join(' nor ')} nor a readable file (${(e as NodeJS.ErrnoException).code ?? (e as Error).message})`,
    );
  }
  let raw: unknown;
  try {
    raw = JSON.parse(text);
  } catch (e) {
    throw new UsageError(`--course ${name}: not JSON (${(e as Error).message})`);
  }
  try {
    return parseCourse(raw, name);
  } catch (e) {
    throw new UsageError((e as Error).message);
  }
}

const f = (x: number | null, digits = 2) => (x === null ? '—' : x.toFixed(digits));

function print(r: CourseResult, wall: number): void {
  const out = [
    `course ${r.course}: ${Object.entries(r.controllers)
      .map(([role, label]) => `${role} ${label}`)
      .join(', ')}`,
  ];
  out.push(
    `${'seed'.padStart(5)} ${'finished'.padStart(8)} ${'waypoints'.padStart(9)} ${'seconds'.padStart(8)} ${'falls'.padStart(5)} ${'interlocks'.padStart(10)} ${'path err'.padStart(8)} ${'turn 90°'.padStart(8)}`,
  );
  for (const s of r.runs) {
    const turns = s.turnSeconds.length ? s.turnSeconds.map((t) => t.toFixed(1)).join(',') : '—';
    out.push(
      `${String(s.seed).padStart(5)} ${(s.finished ? 'yes' : 'no').padStart(8)} ${String(s.waypointsReached).padStart(9)} ${f(s.seconds, 1).padStart(8)} ${String(s.falls).padStart(5)} ${String(s.interlocks).padStart(10)} ${f(s.maxPathError).padStart(8)} ${turns.padStart(8)}`,
    );
  }
  const t = r.totals;
  out.push(
    `total: ${t.finished}/${t.seeds} finished, ${t.falls} falls, ${t.interlocks} interlocks, path within ${f(t.maxPathError)} of the course line, median turn to 90° ${f(t.medianTurn90Seconds)} s, median time ${f(t.medianSeconds, 1)} s, median speed ${f(t.medianSpeed, 3)}`,
  );
  out.push(`${f(wall, 1)} s wall`);
  process.stdout.write(`${out.join('\n')}\n`);
}

export function runCourseCommand(values: Record<string, string | boolean | undefined>, specs: ControllerSet): number {
  const name = values.course;
  if (typeof name !== 'string') throw new UsageError('experiment course needs --course square|figure8|FILE');
  const course = loadCourse(name);
  const { seeds, firstSeed } = seedRange(values);
  runAndReport(
    values,
    () =>
      runCourseExperiment(course, specs, seeds, firstSeed, {
        deadbandDegrees: numberArg('deadband', values.deadband, 10, 0, 90),
      }),
    print,
  );
  return 0;
}
