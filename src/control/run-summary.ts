/** What both experiments report about a switching run: its switches, falls and interlocks. */
import { findFalls, vitalSteps } from './falls';
import { interlockLabel } from '../sim/interlock';
import type { Driver } from './drivers';
import type { RunPhase, SwitchingRun } from './switching-run';

export interface SwitchRecord {
  /** First step driven by the incoming controller, and its time in scored seconds. */
  readonly step: number;
  readonly time: number;
  readonly from: Driver;
  readonly to: Driver;
  /** End (exclusive) of the phase it starts. */
  readonly end: number;
}

export interface FallRecord {
  readonly time: number;
  readonly seconds: number;
  /** Who was driving when it began. */
  readonly role: Driver;
}

export interface InterlockRecord {
  readonly legs: string;
  readonly time: number;
  readonly seconds: number;
  readonly role: Driver;
}

export interface RunSummary {
  /** Simulated scored seconds actually run. */
  readonly seconds: number;
  readonly end: string | null;
  readonly reason: string | null;
  readonly switchCount: number;
  readonly falls: number;
  readonly fallList: readonly FallRecord[];
  /** Seconds with a vital part on the ground. */
  readonly vitalSeconds: number;
  readonly interlocks: number;
  readonly interlockList: readonly InterlockRecord[];
}

/** Changes of the driving controller (a turn held by the same walker is not a switch). */
export function switchesOf(phases: readonly RunPhase[], dt: number): SwitchRecord[] {
  const out: SwitchRecord[] = [];
  for (let i = 1; i < phases.length; i++) {
    const p = phases[i]!;
    if (p.driver !== phases[i - 1]!.driver)
      out.push({ step: p.start, time: p.start * dt, from: phases[i - 1]!.driver, to: p.driver, end: p.end });
  }
  return out;
}

function driverAt(phases: readonly RunPhase[], step: number): Driver {
  for (const p of phases) if (step >= p.start && step < p.end) return p.driver;
  return phases[phases.length - 1]!.driver;
}

export function summarizeRun(run: SwitchingRun, fallMergeSeconds: number): RunSummary {
  const dt = run.dt;
  const phases = run.phases();
  const n = run.stepCount;
  const falls = findFalls(run.vital, 0, n, Math.round(fallMergeSeconds / dt));
  const interlocks = run.interlocks.events;
  return {
    seconds: n * dt,
    end: run.end,
    reason: run.reason,
    switchCount: switchesOf(phases, dt).length,
    falls: falls.length,
    fallList: falls.map((f) => ({
      time: f.start * dt,
      seconds: (f.end - f.start) * dt,
      role: driverAt(phases, f.start),
    })),
    vitalSeconds: vitalSteps(run.vital, 0, n) * dt,
    interlocks: interlocks.length,
    interlockList: interlocks.map((e) => ({
      legs: interlockLabel(e),
      time: e.startStep * dt,
      seconds: e.steps * dt,
      role: driverAt(phases, e.startStep),
    })),
  };
}
