/**
 * The thesis's first switching experiment: walk and stand alternate every `phaseSeconds` for
 * `cycles` cycles (then one more walk phase, so each kind of switch occurs `cycles` times), the
 * sternum's speed is recorded every step, and each switch's response time is measured at the
 * thesis's thresholds: walk→stand until the speed falls below 1.0 and 0.1, stand→walk until it
 * rises above 0.5 and 1.5. Two readings per threshold: the first crossing (the thesis's) and a
 * sustained one (the threshold then holds for `holdSeconds`).
 */
import { responseTime, summarizeResponses, type Crossing, type ResponseSummary } from './response-time';
import { summarizeRun, switchesOf, type RunSummary, type SwitchRecord } from './run-summary';
import { responsivenessSettings, type ResponsivenessSettings, type ResponsivenessSettingsInput } from './settings';
import { meanWalkingSpeed, smoothedSpeed } from './speed';
import type { ControllerPair, Role } from './drivers';
import { scheduleFromSeconds, SwitchingRun } from './switching-run';
import { resolveSpiderOptions } from '../sim/physics/options';

export interface ThresholdResult {
  readonly switch: 'walk-to-stand' | 'stand-to-walk';
  readonly crossing: Crossing;
  readonly threshold: number;
  /** The thesis's measure: the first step past the threshold. */
  readonly first: ResponseSummary;
  /** Past the threshold and staying there for holdSeconds. */
  readonly sustained: ResponseSummary;
}

export interface ResponsivenessResult {
  readonly experiment: 'responsiveness';
  readonly stand: string;
  readonly walk: string;
  readonly settings: ResponsivenessSettings;
  readonly dt: number;
  readonly thresholds: readonly ThresholdResult[];
  readonly switches: readonly SwitchRecord[];
  /** Mean horizontal walking speed (1 s windows) of each phase, in run order. */
  readonly phaseSpeeds: readonly { role: Role; speed: number }[];
  readonly run: RunSummary;
}

/** The run the experiment analyses, not yet stepped (the app can step it live). */
export function responsivenessRun(
  pair: ControllerPair,
  raw: ResponsivenessSettingsInput | ResponsivenessSettings = {},
): SwitchingRun {
  const s = responsivenessSettings(raw);
  const dt = resolveSpiderOptions({}).controlDt;
  const other: Role = s.startWith === 'walk' ? 'stand' : 'walk';
  const phases: { role: Role; seconds: number }[] = [];
  for (let c = 0; c < s.cycles; c++)
    phases.push({ role: s.startWith, seconds: s.phaseSeconds }, { role: other, seconds: s.phaseSeconds });
  phases.push({ role: s.startWith, seconds: s.phaseSeconds });
  return new SwitchingRun(pair, scheduleFromSeconds(phases, dt), {
    seed: s.seed,
    interlockSteps: Math.round(s.interlockSeconds / dt),
    switcher: { incoming: s.switching.incoming, blendSteps: Math.round(s.switching.blendSeconds / dt) },
  });
}

/** Response times, falls and interlocks of a finished (or cut-short) responsiveness run. */
export function analyseResponsiveness(
  run: SwitchingRun,
  pair: ControllerPair,
  raw: ResponsivenessSettingsInput | ResponsivenessSettings = {},
): ResponsivenessResult {
  const s = responsivenessSettings(raw);
  const dt = run.dt;
  const n = run.stepCount;
  const window = Math.max(1, Math.round(s.speedWindowSeconds / dt));
  const speed = smoothedSpeed(run.velocity, n, window, s.speedKind, new Float64Array(n));
  const hold = Math.round(s.holdSeconds / dt);
  const phases = run.phases();
  const switches = switchesOf(phases, dt);
  const thresholds: ThresholdResult[] = [];
  const measure = (kind: ThresholdResult['switch'], to: Role, crossing: Crossing, values: readonly number[]) => {
    const mine = switches.filter((w) => w.to === to);
    for (const threshold of values) {
      thresholds.push({
        switch: kind,
        crossing,
        threshold,
        first: summarizeResponses(mine.map((w) => responseTime(speed, w, crossing, threshold, 0, dt))),
        sustained: summarizeResponses(mine.map((w) => responseTime(speed, w, crossing, threshold, hold, dt))),
      });
    }
  };
  measure('walk-to-stand', 'stand', 'below', s.walkToStand);
  measure('stand-to-walk', 'walk', 'above', s.standToWalk);
  const perWindow = Math.max(1, Math.round(1 / dt));
  return {
    experiment: 'responsiveness',
    stand: pair.stand.label,
    walk: pair.walk.label,
    settings: s,
    dt,
    thresholds,
    switches,
    phaseSpeeds: phases.map((p) => ({
      role: p.role,
      speed: meanWalkingSpeed(run.position, p.start, p.end, perWindow, dt),
    })),
    run: summarizeRun(run, s.fallMergeSeconds),
  };
}

/** Runs the whole experiment: a pure function of (controllers, settings). */
export function runResponsiveness(pair: ControllerPair, raw: ResponsivenessSettingsInput = {}): ResponsivenessResult {
  const s = responsivenessSettings(raw);
  return analyseResponsiveness(responsivenessRun(pair, s).run(), pair, s);
}
