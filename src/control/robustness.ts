/**
 * The thesis's second switching experiment, which it abandoned: walk and stand alternate at random
 * intervals (uniform in [minIntervalSeconds, maxIntervalSeconds], from an Rng seeded per seed) for
 * `minutes` simulated minutes, over several seeds. Per seed: falls, leg interlocks, and each walk
 * phase's mean walking speed relative to the walker alone (the same walker, same seed and start,
 * never switched), and whether it regains `regainFraction` of that speed by the end of the phase.
 */
import { sortedMedian } from '../core/math/median';
import { Rng, mixSeed } from '../core/rng/rng';
import { resolveSpiderOptions } from '../sim/physics/options';
import type { Turn } from './heading-commander';
import { summarizeRun, type RunSummary } from './run-summary';
import { robustnessSettings, type RobustnessSettings, type RobustnessSettingsInput } from './settings';
import { meanWalkingSpeed, progressSpeed } from './speed';
import { type ControllerPair, type ControllerSet, type Role, type TurnRole, driverLabels } from './drivers';
import { SwitchingRun, type SchedulePhase, type SwitchingRunOptions } from './switching-run';

/** Seeds of the schedules are mixed with this, so they differ from other uses of the same seed. */
const SCHEDULE_STREAM = 0x5717c4;

export interface WalkPhaseResult {
  readonly time: number;
  readonly seconds: number;
  /** Mean walking speed of the phase over the solo walker's speed. */
  readonly relativeSpeed: number;
  /** Speed of the phase's last window over the solo speed; null if the phase is too short to judge. */
  readonly endRelativeSpeed: number | null;
  /**
   * Seconds from the switch to the end of the first window in which the walker covered ground at
   * regainFraction of the solo speed or more; null if it never did within the phase.
   */
  readonly regainSeconds: number | null;
}

/** A walk phase that held a turn. */
export interface TurnPhaseResult {
  readonly time: number;
  readonly seconds: number;
  readonly turn: Turn;
  /** Mean walking speed over the solo walker's straight speed. */
  readonly relativeSpeed: number;
}

/** The walker alone: the reference speed, and its own falls and interlocks as a baseline. */
export interface SoloResult {
  readonly speed: number;
  readonly seconds: number;
  readonly falls: number;
  readonly vitalSeconds: number;
  readonly interlocks: number;
}

export interface SeedResult {
  readonly seed: number;
  readonly soloSpeed: number;
  readonly solo: SoloResult;
  readonly run: RunSummary;
  /** Walk phases that follow a switch (a run that starts walking does not count its first phase). */
  readonly walkPhases: readonly WalkPhaseResult[];
  /** With `turns`: the walk phases that held a turn (not judged for regained speed). */
  readonly turnPhases: readonly TurnPhaseResult[];
  readonly meanRelativeSpeed: number | null;
  readonly minRelativeSpeed: number | null;
  readonly regainJudged: number;
  readonly regainPassed: number;
  /** Judged phases in which some window reached regainFraction (regainSeconds not null). */
  readonly regainReached: number;
}

export interface RobustnessResult {
  readonly experiment: 'robustness';
  readonly stand: string;
  readonly walk: string;
  /** The turning controllers' labels, those there are (they drive the turning phases of `turns`). */
  readonly turning: Readonly<Partial<Record<TurnRole, string>>>;
  readonly settings: RobustnessSettings;
  readonly dt: number;
  readonly totals: {
    readonly seeds: number;
    readonly switches: number;
    readonly falls: number;
    readonly seedsWithFalls: number;
    readonly interlocks: number;
    readonly seedsWithInterlocks: number;
    readonly walkPhases: number;
    readonly meanRelativeSpeed: number | null;
    readonly minRelativeSpeed: number | null;
    readonly regainJudged: number;
    readonly regainPassed: number;
    /** Judged phases that reached regainFraction at some point, and the median and longest time it took. */
    readonly regainReached: number;
    readonly medianRegainSeconds: number | null;
    readonly maxRegainSeconds: number | null;
    /** Regained ≥ regainFraction after every judged switch to walking, on every seed. */
    readonly regainedAfterEverySwitch: boolean;
    /** Runs that ended early (the body went unhealthy or a controller threw). */
    readonly failedRuns: number;
    /** With `turns`: walk phases that held a turn, and their mean speed over the solo walker's. */
    readonly turnPhases: number;
    readonly meanTurnRelativeSpeed: number | null;
  };
  readonly perSeed: readonly SeedResult[];
}

/**
 * What a phase can be with `turns`: stand, walk, walk turning left, walk turning right (driven by
 * the side's turning controller when the set has one, else by the walker following the command).
 */
const TURNING_PHASES: readonly { role: Role; turn: Turn }[] = [
  { role: 'stand', turn: 0 },
  { role: 'walk', turn: 0 },
  { role: 'walk', turn: 1 },
  { role: 'walk', turn: -1 },
];

/**
 * The random schedule of one seed, each phase a uniform random length: alternating roles, or with
 * `turns` each phase one of the other three of TURNING_PHASES, drawn after its length.
 */
export function robustnessSchedule(s: RobustnessSettings, seed: number, dt: number): SchedulePhase[] {
  const rng = new Rng(mixSeed(seed, SCHEDULE_STREAM));
  const total = Math.round((s.minutes * 60) / dt);
  const out: SchedulePhase[] = [];
  let role: Role = s.startWith;
  let kind = role === 'stand' ? 0 : 1;
  for (let used = 0; used < total; ) {
    const steps = Math.min(
      total - used,
      Math.max(1, Math.round(rng.uniform(s.minIntervalSeconds, s.maxIntervalSeconds) / dt)),
    );
    if (s.turns) {
      out.push({ ...TURNING_PHASES[kind]!, steps });
      kind = (kind + 1 + rng.int(TURNING_PHASES.length - 1)) % TURNING_PHASES.length;
    } else {
      out.push({ role, steps });
      role = role === 'walk' ? 'stand' : 'walk';
    }
    used += steps;
  }
  return out;
}

function runOptions(s: RobustnessSettings, seed: number, dt: number): SwitchingRunOptions {
  return {
    seed,
    perturbation: s.perturbation,
    interlockSteps: Math.round(s.interlockSeconds / dt),
    switcher: { incoming: s.switching.incoming, blendSteps: Math.round(s.switching.blendSeconds / dt) },
  };
}

/** The walker alone from the same start for soloSeconds: its mean walking speed, falls and interlocks. */
export function soloWalk(pair: ControllerPair, s: RobustnessSettings, seed: number): SoloResult {
  const dt = resolveSpiderOptions({}).controlDt;
  const steps = Math.round(s.soloSeconds / dt);
  const run = new SwitchingRun(pair, [{ role: 'walk', steps }], runOptions(s, seed, dt)).run();
  const summary = summarizeRun(run, s.fallMergeSeconds);
  return {
    speed: meanWalkingSpeed(run.position, 0, run.stepCount, Math.max(1, Math.round(s.speedWindowSeconds / dt)), dt),
    seconds: summary.seconds,
    falls: summary.falls,
    vitalSeconds: summary.vitalSeconds,
    interlocks: summary.interlocks,
  };
}

/** The run of one seed, not yet stepped (the app can step it live). */
export function robustnessRun(pair: ControllerSet, s: RobustnessSettings, seed: number): SwitchingRun {
  const dt = resolveSpiderOptions({}).controlDt;
  return new SwitchingRun(pair, robustnessSchedule(s, seed, dt), runOptions(s, seed, dt));
}

export function analyseRobustnessSeed(
  run: SwitchingRun,
  s: RobustnessSettings,
  seed: number,
  solo: SoloResult,
): SeedResult {
  const dt = run.dt;
  const soloSpeed = solo.speed;
  const window = Math.max(1, Math.round(s.speedWindowSeconds / dt));
  const judgeFrom = Math.max(window, Math.round(s.regainMinPhaseSeconds / dt));
  const walkPhases: WalkPhaseResult[] = [];
  const turnPhases: TurnPhaseResult[] = [];
  const phases = run.phases();
  for (let i = 1; i < phases.length; i++) {
    const p = phases[i]!;
    if (p.role !== 'walk') continue;
    if (p.turn !== 0) {
      turnPhases.push({
        time: p.start * dt,
        seconds: (p.end - p.start) * dt,
        turn: p.turn,
        relativeSpeed: meanWalkingSpeed(run.position, p.start, p.end, window, dt) / soloSpeed,
      });
      continue;
    }
    const len = p.end - p.start;
    const speed = meanWalkingSpeed(run.position, p.start, p.end, window, dt);
    walkPhases.push({
      time: p.start * dt,
      seconds: len * dt,
      relativeSpeed: speed / soloSpeed,
      endRelativeSpeed: len >= judgeFrom ? progressSpeed(run.position, p.end - window, p.end, dt) / soloSpeed : null,
      regainSeconds: firstRegain(run.position, p.start, p.end, window, dt, s.regainFraction * soloSpeed),
    });
  }
  const rel = walkPhases.map((w) => w.relativeSpeed);
  const judged = walkPhases.filter(isJudged);
  return {
    seed,
    soloSpeed,
    solo,
    run: summarizeRun(run, s.fallMergeSeconds),
    walkPhases,
    turnPhases,
    meanRelativeSpeed: rel.length ? rel.reduce((a, b) => a + b, 0) / rel.length : null,
    minRelativeSpeed: rel.length ? Math.min(...rel) : null,
    regainJudged: judged.length,
    regainPassed: judged.filter((w) => w.endRelativeSpeed! >= s.regainFraction).length,
    regainReached: judged.filter((w) => w.regainSeconds !== null).length,
  };
}

/** Seconds from `from` to the end of the first window of [from, to) at `speed` or faster; null if none. */
export function firstRegain(
  position: Float64Array,
  from: number,
  to: number,
  window: number,
  dt: number,
  speed: number,
): number | null {
  for (let end = from + window; end <= to; end++)
    if (progressSpeed(position, end - window, end, dt) >= speed) return (end - from) * dt;
  return null;
}

/** A walk phase long enough to judge whether it regained the solo speed. */
function isJudged(w: WalkPhaseResult): boolean {
  return w.endRelativeSpeed !== null;
}

export interface RobustnessProgress {
  /** Called after each seed (the CLI prints progress). */
  onSeed?(result: SeedResult, index: number, total: number): void;
}

/** Runs the whole experiment: a pure function of (controllers, settings). */
export function runRobustness(
  pair: ControllerSet,
  raw: RobustnessSettingsInput = {},
  progress: RobustnessProgress = {},
): RobustnessResult {
  const s = robustnessSettings(raw);
  const dt = resolveSpiderOptions({}).controlDt;
  // Without a perturbation every seed starts alike, so the walker alone runs once.
  let sharedSolo: SoloResult | null = null;
  const perSeed: SeedResult[] = [];
  for (let k = 0; k < s.seeds; k++) {
    const seed = s.firstSeed + k;
    if (!s.perturbation) sharedSolo ??= soloWalk(pair, s, seed);
    const solo = s.perturbation ? soloWalk(pair, s, seed) : sharedSolo!;
    const result = analyseRobustnessSeed(robustnessRun(pair, s, seed).run(), s, seed, solo);
    perSeed.push(result);
    progress.onSeed?.(result, k, s.seeds);
  }
  const { stand, walk, ...turning } = driverLabels(pair);
  return {
    experiment: 'robustness',
    stand: stand!,
    walk: walk!,
    turning,
    settings: s,
    dt,
    totals: totalsOf(perSeed),
    perSeed,
  };
}

export function totalsOf(perSeed: readonly SeedResult[]): RobustnessResult['totals'] {
  const sum = (f: (r: SeedResult) => number) => perSeed.reduce((a, r) => a + f(r), 0);
  const rel = perSeed.flatMap((r) => r.walkPhases.map((w) => w.relativeSpeed));
  const judged = sum((r) => r.regainJudged);
  const regainTimes = perSeed.flatMap((r) =>
    r.walkPhases.filter((w) => isJudged(w) && w.regainSeconds !== null).map((w) => w.regainSeconds!),
  );
  const passed = sum((r) => r.regainPassed);
  const turning = perSeed.flatMap((r) => r.turnPhases.map((w) => w.relativeSpeed));
  return {
    seeds: perSeed.length,
    switches: sum((r) => r.run.switchCount),
    falls: sum((r) => r.run.falls),
    seedsWithFalls: perSeed.filter((r) => r.run.falls > 0).length,
    interlocks: sum((r) => r.run.interlocks),
    seedsWithInterlocks: perSeed.filter((r) => r.run.interlocks > 0).length,
    walkPhases: rel.length,
    meanRelativeSpeed: rel.length ? rel.reduce((a, b) => a + b, 0) / rel.length : null,
    minRelativeSpeed: rel.length ? Math.min(...rel) : null,
    regainJudged: judged,
    regainPassed: passed,
    regainReached: sum((r) => r.regainReached),
    medianRegainSeconds: sortedMedian(regainTimes.sort((a, b) => a - b)),
    maxRegainSeconds: regainTimes.length ? Math.max(...regainTimes) : null,
    regainedAfterEverySwitch: judged > 0 && passed === judged && perSeed.every((r) => r.run.end === 'completed'),
    failedRuns: perSeed.filter((r) => r.run.end !== 'completed').length,
    turnPhases: turning.length,
    meanTurnRelativeSpeed: turning.length ? turning.reduce((a, b) => a + b, 0) / turning.length : null,
  };
}
