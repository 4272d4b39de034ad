/**
 * `experiment turn`: the walking turn (src/control/walking-turn.ts) from the command line — walk
 * straight 4 s, then hold ← or → until 90° — per seed and side. Without controller files it
 * drives the bundled ones (public/genomes), as `experiment course` does.
 */
import type { ControllerSet } from '../../control/drivers';
import { runWalkingTurnExperiment, type TurnSide, type WalkingTurnResult } from '../../control/walking-turn';
import { numberArg, UsageError } from '../args';
import { runAndReport, seedRange } from './experiment-output';

const SIDES: Readonly<Record<string, readonly TurnSide[]>> = {
  left: ['left'],
  right: ['right'],
  both: ['left', 'right'],
};

const f = (x: number | null, digits = 2) => (x === null ? '—' : x.toFixed(digits));

function print(r: WalkingTurnResult, wall: number): void {
  const out = [
    `walking turn: ${Object.entries(r.controllers)
      .map(([role, label]) => `${role} ${label}`)
      .join(', ')}`,
    `${'seed'.padStart(5)} ${'side'.padStart(5)} ${'to 90°'.padStart(7)} ${'turned'.padStart(7)} ${'straight'.padStart(8)} ${'turning'.padStart(8)} ${'kept'.padStart(5)} ${'falls'.padStart(5)} ${'interlocks'.padStart(10)}`,
  ];
  for (const s of r.runs)
    out.push(
      `${String(s.seed).padStart(5)} ${s.side.padStart(5)} ${f(s.turn90Seconds).padStart(7)} ${`${s.turnedDegrees.toFixed(0)}°`.padStart(7)} ${f(s.straightSpeed).padStart(8)} ${f(s.turnSpeed).padStart(8)} ${f(s.relativeSpeed).padStart(5)} ${String(s.falls).padStart(5)} ${String(s.interlocks).padStart(10)}`,
    );
  const t = r.totals;
  out.push(
    `total: ${t.turned}/${t.runs} turned 90°, median ${f(t.medianTurn90Seconds)} s (slowest ${f(t.maxTurn90Seconds)}), speed kept median ${f(t.medianRelativeSpeed)} (least ${f(t.minRelativeSpeed)}), ${t.falls} falls, ${t.interlocks} interlocks`,
    `${f(wall, 1)} s wall`,
  );
  process.stdout.write(`${out.join('\n')}\n`);
}

export function runTurnCommand(
  values: Record<string, string | boolean | undefined>,
  controllers: ControllerSet,
): number {
  const side = values.side ?? 'both';
  const sides = typeof side === 'string' ? SIDES[side] : undefined;
  if (!sides) throw new UsageError(`--side: expected left, right or both, got '${String(side)}'`);
  const { seeds, firstSeed } = seedRange(values);
  runAndReport(
    values,
    () =>
      runWalkingTurnExperiment(controllers, sides, seeds, firstSeed, {
        limitSeconds: numberArg('limit', values.limit, 8, 0.1, 600),
      }),
    print,
  );
  return 0;
}
