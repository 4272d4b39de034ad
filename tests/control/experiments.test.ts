// Short real switching experiments on the cannon-es spider with the scripted controllers, the
// random schedule, and the per-controller sensor adapter against an episode with those sensors.
import { describe, expect, it } from 'vitest';
import type { Controller } from '../../src/sim/controller';
import { SCRIPTED_CONTROLLERS } from '../../src/controllers/scripted-controllers';
import { runResponsiveness } from '../../src/control/responsiveness';
import { firstRegain, robustnessSchedule, runRobustness } from '../../src/control/robustness';
import { attachSwitcher } from '../../src/controllers/episode-switcher';
import { SensorAdapter } from '../../src/controllers/sensor-adapter';
import { robustnessSettings } from '../../src/control/settings';
import { summarizeRun } from '../../src/control/run-summary';
import { SwitchingRun } from '../../src/control/switching-run';
import { Episode } from '../../src/sim/episode';

const pair = { stand: SCRIPTED_CONTROLLERS['rest-pose'], walk: SCRIPTED_CONTROLLERS['sine-gait'] };
const dt = 1 / 60;

describe('responsiveness with the scripted controllers', () => {
  const r = JSON.parse(JSON.stringify(runResponsiveness(pair, { cycles: 2, phaseSeconds: 2 })));

  it('gives response times per threshold, switches, falls and interlocks as plain JSON', () => {
    expect(r.experiment).toBe('responsiveness');
    expect([r.stand, r.walk]).toEqual(['rest-pose', 'sine-gait']);
    expect(r.switches.map((w: { from: string; to: string }) => `${w.from}>${w.to}`)).toEqual([
      'walk>stand',
      'stand>walk',
      'walk>stand',
      'stand>walk',
    ]);
    expect(r.switches.map((w: { time: number }) => w.time)).toEqual([2, 4, 6, 8].map((t) => expect.closeTo(t, 9)));
    expect(
      r.thresholds.map((t: { switch: string; crossing: string; threshold: number }) => [
        t.switch,
        t.crossing,
        t.threshold,
      ]),
    ).toEqual([
      ['walk-to-stand', 'below', 1],
      ['walk-to-stand', 'below', 0.1],
      ['stand-to-walk', 'above', 0.5],
      ['stand-to-walk', 'above', 1.5],
    ]);
    for (const t of r.thresholds) {
      for (const m of [t.first, t.sustained]) {
        expect(m.times).toHaveLength(2);
        expect(m.reached + m.missed).toBe(2);
        if (m.reached > 0) expect(m.mean).toBeGreaterThan(0);
      }
    }
    expect(r.run).toMatchObject({ end: 'completed', switchCount: 4, falls: 0, interlocks: 0 });
    expect(r.run.seconds).toBeCloseTo(10, 9);
  });

  it('the walker walks and the stander stands: the stop is reached, and walking phases are far faster', () => {
    const stopped = r.thresholds.find((t: { threshold: number }) => t.threshold === 0.1);
    expect(stopped.first.reached).toBe(2);
    const speeds = (role: string) =>
      r.phaseSpeeds.filter((p: { role: string }) => p.role === role).map((p: { speed: number }) => p.speed);
    expect(speeds('walk')).toHaveLength(3);
    for (const w of speeds('walk')) for (const s of speeds('stand')) expect(w).toBeGreaterThan(5 * s);
  });
});

describe('robustness', () => {
  it('draws alternating phases of seeded random length that fill the run exactly', () => {
    const s = robustnessSettings({ minutes: 2 });
    const a = robustnessSchedule(s, 3, dt);
    expect(robustnessSchedule(s, 3, dt)).toEqual(a);
    expect(robustnessSchedule(s, 4, dt)).not.toEqual(a);
    expect(a.reduce((n, p) => n + p.steps, 0)).toBe(7200);
    a.forEach((p, i) => {
      expect(p.role).toBe(i % 2 === 0 ? 'walk' : 'stand');
      if (i < a.length - 1) {
        expect(p.steps).toBeGreaterThanOrEqual(30);
        expect(p.steps).toBeLessThanOrEqual(300);
      }
    });
    expect(a.length).toBeGreaterThan(20);
  });

  it('a short run with the scripted pair: per-seed figures and totals, a pure function of its settings', () => {
    const settings = { seeds: 1, firstSeed: 5, minutes: 0.15, soloSeconds: 3, regainMinPhaseSeconds: 2 };
    const r = runRobustness(pair, settings);
    expect(r.perSeed).toHaveLength(1);
    const p = r.perSeed[0]!;
    expect(p.seed).toBe(5);
    expect(p.soloSpeed).toBeGreaterThan(0.3);
    expect(p.run).toMatchObject({ end: 'completed', falls: 0, interlocks: 0 });
    expect(p.walkPhases.length).toBeGreaterThan(0);
    for (const w of p.walkPhases) expect(w.relativeSpeed).toBeGreaterThan(0);
    expect(r.totals).toMatchObject({ seeds: 1, falls: 0, interlocks: 0, failedRuns: 0, switches: p.run.switchCount });
    expect(r.totals.regainJudged).toBe(p.walkPhases.filter((w) => w.endRelativeSpeed !== null).length);
    expect(r.totals.regainReached).toBeGreaterThanOrEqual(r.totals.regainPassed);
    expect(r.totals.regainReached).toBeLessThanOrEqual(r.totals.regainJudged);
    expect(runRobustness(pair, settings)).toEqual(r);
  });

  it('times the regain: from the switch to the end of the first window at the target speed', () => {
    // Along +z at 0 units/s for 1 s, then 0.5, then 1, in 0.5-s windows (30 steps at 1/60 s): a
    // window ending f steps into the fast part averages 0.5 + f/60, so ≥ 0.96 first at f = 28.
    const dt = 1 / 60;
    const n = 240;
    const position = new Float64Array(3 * (n + 1));
    let z = 0;
    for (let k = 1; k <= n; k++) {
      z += (k <= 60 ? 0 : k <= 120 ? 0.5 : 1) * dt;
      position[3 * k + 2] = z;
    }
    expect(firstRegain(position, 0, n, 30, dt, 0.96)).toBeCloseTo(148 / 60, 9);
    expect(firstRegain(position, 0, n, 30, dt, 0.49)).toBeCloseTo(1.5, 9); // the first window wholly at 0.5
    expect(firstRegain(position, 0, 140, 30, dt, 0.96)).toBeNull(); // the phase ends before
    expect(firstRegain(position, 60, n, 30, dt, 0.49)).toBeCloseTo(0.5, 9); // timed from the phase's start
  });

  it('rejects bad settings naming the field', () => {
    expect(() => robustnessSettings({ minIntervalSeconds: 3, maxIntervalSeconds: 1 })).toThrow(/maxIntervalSeconds/);
    expect(() => robustnessSettings({ bogus: 1 } as never)).toThrow(/bogus|Unrecognized/);
  });
});

/** Keeps a copy of every input vector it was given. */
class Recorder implements Controller {
  readonly seen: Float64Array[] = [];
  reset(): void {}
  act(inputs: Float64Array, _t: number, outputs: Float64Array): void {
    this.seen.push(inputs.slice());
    outputs.fill(0.1);
  }
}

describe('SensorAdapter', () => {
  it('gives its controller exactly what an episode with those sensor settings would', () => {
    const sensors = { attitude: 'thesis-raw', clock: 'constant' } as const;
    const direct = new Recorder();
    const ep1 = new Episode(direct, { task: 'stand' }, 0, { seconds: 0.25, sensors });
    ep1.run();
    const inner = new Recorder();
    const plain = new Recorder();
    const ep2 = new Episode(plain, { task: 'stand' }, 0, { seconds: 0.25 });
    const adapted = new SensorAdapter(inner, sensors, ep2);
    // Both see the episode's step: the plain recorder its default inputs, the adapter's its own.
    ep2.setController({ reset: () => adapted.reset(), act: (i, t, o) => (plain.act(i, t, o), adapted.act(i, t, o)) });
    ep2.run();
    expect(inner.seen).toHaveLength(15);
    expect(inner.seen).toEqual(direct.seen);
    expect(plain.seen[3]).not.toEqual(inner.seen[3]);
  });
});

describe('attachSwitcher', () => {
  it('builds each spec for the episode, wraps those with their own sensors, and drives the episode', () => {
    const made: Recorder[] = [];
    const spec = (label: string, sensors?: { attitude: 'thesis-raw'; clock: 'constant' }) => ({
      label,
      create: () => {
        const r = new Recorder();
        made.push(r);
        return r;
      },
      ...(sensors ? { sensors } : {}),
    });
    const ep = new Episode(new Recorder(), { task: 'stand' }, 0, { seconds: Infinity, ignoreTaskStop: true });
    const sw = attachSwitcher(
      ep,
      { stand: spec('a', { attitude: 'thesis-raw', clock: 'constant' }), walk: spec('b') },
      'walk',
    );
    expect(ep.controller).toBe(sw);
    expect(sw.get('stand')).toBeInstanceOf(SensorAdapter);
    expect(sw.get('walk')).toBe(made[1]);
    while (ep.phase !== 'scored') ep.step();
    for (let i = 0; i < 5; i++) ep.step();
    sw.switchTo('stand');
    for (let i = 0; i < 3; i++) ep.step();
    expect([made[0]!.seen.length, made[1]!.seen.length]).toEqual([3, 5]);
    expect(made[0]!.seen[0]![3]).toBe(1); // the constant clock
  });
});

describe('switching with turns', () => {
  it('a robustness schedule with turns switches among stand, walk and both turns, never repeating a phase', () => {
    const s = robustnessSettings({ turns: true, minutes: 5 });
    const phases = robustnessSchedule(s, 3, 1 / 60);
    const kinds = phases.map((p) => `${p.role}${p.turn ?? 0}`);
    expect(new Set(kinds)).toEqual(new Set(['stand0', 'walk0', 'walk1', 'walk-1']));
    for (let i = 1; i < kinds.length; i++) expect(kinds[i]).not.toBe(kinds[i - 1]);
    // without turns the schedule is what it was: alternating, no turn field
    const plain = robustnessSchedule(robustnessSettings({ minutes: 5 }), 3, 1 / 60);
    expect(plain.every((p, i) => p.role === (i % 2 === 0 ? 'walk' : 'stand') && p.turn === undefined)).toBe(true);
  });

  it('a held turn moves the heading command at 60°/s, and a switch restarts it', () => {
    const pair = { stand: SCRIPTED_CONTROLLERS['rest-pose'], walk: SCRIPTED_CONTROLLERS['sine-gait'] };
    const run = new SwitchingRun(pair, [
      { role: 'walk', steps: 30, turn: 1 },
      { role: 'stand', steps: 1 },
    ]);
    while (run.stepCount < 30 && run.step());
    // 30 steps of 1/60 s at 60°/s: 30° (the gait itself barely turns, well inside the 60° lead)
    expect((run.episode.headingCommand * 180) / Math.PI).toBeCloseTo(30, 6);
    run.step();
    expect(run.episode.headingCommand).toBe(0);
  });

  it('a turning controller drives the walk phases that hold its turn: a switch, and the command restarts', () => {
    // Counting stand-ins, so that who acted is visible: the sine gait under three names.
    const acted: string[] = [];
    const counting = (name: string) => ({
      ...SCRIPTED_CONTROLLERS['sine-gait'],
      label: name,
      create: (spider: Parameters<(typeof SCRIPTED_CONTROLLERS)['sine-gait']['create']>[0]) => {
        const c = SCRIPTED_CONTROLLERS['sine-gait'].create(spider);
        return {
          ...c,
          act: (...a: Parameters<Controller['act']>) => (acted.push(name), c.act(...a)),
          reset: () => c.reset(),
        };
      },
    });
    const set = { stand: SCRIPTED_CONTROLLERS['rest-pose'], walk: counting('walk'), 'turn-left': counting('left') };
    const run = new SwitchingRun(set, [
      { role: 'walk', steps: 20 },
      { role: 'walk', steps: 20, turn: 1 },
      { role: 'walk', steps: 20, turn: -1 }, // no turn-right controller: the walker turns by the command
    ]);
    let commandAtLeftStart = Number.NaN;
    while (run.step()) if (run.stepCount === 21) commandAtLeftStart = run.episode.headingCommand;
    expect(run.phases().map((p) => p.driver)).toEqual(['walk', 'turn-left', 'walk']);
    // the takeover restarted the command: one step of 60°/s
    expect((commandAtLeftStart * 180) / Math.PI).toBeCloseTo(1, 6);
    const scored = acted.slice(-60);
    expect(scored.slice(0, 20).every((n) => n === 'walk')).toBe(true);
    expect(scored.slice(20, 40).every((n) => n === 'left')).toBe(true);
    expect(scored.slice(40).every((n) => n === 'walk')).toBe(true);
    expect(summarizeRun(run, 0.5).switchCount).toBe(2);
  });
});
