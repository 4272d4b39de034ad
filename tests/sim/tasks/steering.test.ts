import { describe, expect, it } from 'vitest';
import {
  ArcProgress,
  SpinProgress,
  SteerProgress,
  SteerSchedule,
  steerSettingsSchema,
} from '../../../src/sim/tasks/steering';
import type { TaskStepInfo } from '../../../src/sim/tasks/task';
import { WalkTask, walkSettingsSchema } from '../../../src/sim/tasks/walk';
import { FakeSpider } from './fake-spider';

const DEG = Math.PI / 180;
const settings = (o: Record<string, unknown> = {}) => steerSettingsSchema.parse(o);

describe('SteerSchedule', () => {
  it('holds straight, then turns at the set rate by a drawn size, from the seed alone', () => {
    const s = settings({ straightSeconds: [2, 2], turnDegrees: [90, 90], turnRateDegrees: 45, directions: 'left' });
    const a = new SteerSchedule(s, 7, 20);
    expect(a.at(0)).toBe(0);
    expect(a.at(1.99)).toBe(0);
    expect(a.at(3)).toBeCloseTo(45 * DEG, 12); // 1 s into a 45°/s turn
    expect(a.at(4)).toBeCloseTo(90 * DEG, 12); // turn done after 2 s
    expect(a.at(5.9)).toBeCloseTo(90 * DEG, 12); // straight again for 2 s
    expect(a.at(8)).toBeCloseTo(180 * DEG, 12); // second turn
    // going back in time (a fresh query order) gives the same values
    expect(a.at(3)).toBeCloseTo(45 * DEG, 12);
  });

  it('draws sides and sizes per seed, and the same for the same seed', () => {
    const s = settings();
    const values = (seed: number) => Array.from({ length: 40 }, (_, i) => new SteerSchedule(s, seed, 20).at(i * 0.5));
    expect(values(3)).toEqual(values(3));
    expect(values(3)).not.toEqual(values(4));
    const right = new SteerSchedule(settings({ directions: 'right' }), 3, 20);
    for (let t = 0; t < 20; t += 0.25) expect(right.at(t)).toBeLessThanOrEqual(0);
  });

  it('offsetDegrees: starts with a step to the drawn side and holds it; without it the schedule is as before', () => {
    const hold = { straightSeconds: [100, 100], turnDegrees: [0, 0] };
    const left = new SteerSchedule(settings({ ...hold, offsetDegrees: [20, 20], directions: 'left' }), 5, 30);
    expect(left.at(0)).toBeCloseTo(20 * DEG, 12);
    expect(left.at(29)).toBeCloseTo(20 * DEG, 12);
    const right = new SteerSchedule(settings({ ...hold, offsetDegrees: [20, 20], directions: 'right' }), 5, 30);
    expect(right.at(10)).toBeCloseTo(-20 * DEG, 12);
    const both = Array.from({ length: 40 }, (_, seed) =>
      new SteerSchedule(settings({ ...hold, offsetDegrees: [5, 30] }), seed, 30).at(1),
    );
    expect(both.some((h) => h > 0) && both.some((h) => h < 0)).toBe(true);
    for (const h of both) expect(Math.abs(h)).toBeGreaterThanOrEqual(5 * DEG - 1e-12);
    for (const h of both) expect(Math.abs(h)).toBeLessThanOrEqual(30 * DEG + 1e-12);
    // Turns after the step start from it; absent, the same seed gives the schedule it always did.
    const turns = { straightSeconds: [2, 2], turnDegrees: [90, 90], turnRateDegrees: 45, directions: 'left' };
    const stepped = new SteerSchedule(settings({ ...turns, offsetDegrees: [10, 10] }), 7, 20);
    expect(stepped.at(4)).toBeCloseTo(100 * DEG, 12);
    const plain = new SteerSchedule(settings(turns), 7, 20);
    expect(plain.at(0)).toBe(0);
    expect(plain.at(4)).toBeCloseTo(90 * DEG, 12);
    expect(() => settings({ offsetDegrees: [30, 10] })).toThrow(/min ≤ max/);
  });

  it("directions 'alternate': the first side from the seed, then left and right by turns", () => {
    const s = settings({
      straightSeconds: [1, 1],
      turnDegrees: [90, 90],
      turnRateDegrees: 90,
      directions: 'alternate',
    });
    const sides = (seed: number) => {
      const a = new SteerSchedule(s, seed, 12);
      return [2, 4, 6, 8].map((t) => Math.sign(a.at(t) - a.at(t - 1)));
    };
    for (const seed of [1, 2, 3, 4, 5, 6]) {
      const d = sides(seed);
      expect(d[0]).not.toBe(0);
      expect(d).toEqual([d[0], -d[0]!, d[0], -d[0]!]);
    }
    const firsts = new Set(Array.from({ length: 20 }, (_, seed) => sides(seed)[0]));
    expect(firsts).toEqual(new Set([1, -1]));
  });

  it('rejects a reversed range and unknown keys', () => {
    expect(() => settings({ turnDegrees: [90, 30] })).toThrow(/min ≤ max/);
    expect(() => settings({ turnRate: 3 })).toThrow();
  });
});

describe('SteerProgress', () => {
  const straight = settings({ straightSeconds: [100, 100] }); // no turn within the test
  it('counts displacement along the commanded direction and what went sideways of it', () => {
    const p = new SteerProgress(straight, new SteerSchedule(straight, 1, 10));
    p.begin(0, 0, 0); // facing +z
    p.record(0.5, 0.1, 1, 0); // one window: 1 along, 0.1 sideways
    p.record(1.0, 0.1, 2, 0);
    expect(p.along).toBeCloseTo(2, 12);
    expect(p.sideways).toBeCloseTo(0.1, 12);
    expect(p.distance()).toBeCloseTo(1.9, 12);
  });

  it('measures from the base heading: facing +x (yaw 90°), moving +x is forward', () => {
    const p = new SteerProgress(straight, new SteerSchedule(straight, 1, 10));
    p.begin(0, 0, 90 * DEG);
    p.record(0.5, 1, 0, 90 * DEG);
    expect(p.along).toBeCloseTo(1, 12);
    expect(p.sideways).toBeCloseTo(0, 12);
  });

  it('counts the open window in distance()', () => {
    const p = new SteerProgress(straight, new SteerSchedule(straight, 1, 10));
    p.begin(0, 0, 0);
    p.record(0.25, 0, 0.5, 0);
    expect(p.along).toBe(0);
    expect(p.distance()).toBeCloseTo(0.5, 12);
  });
});

describe('walk task with steer', () => {
  const dt = 0.1;
  const still = new Float64Array(40);
  const info = (step: number, heading = 0): TaskStepInfo => ({
    step,
    time: (step + 1) * dt,
    dt,
    anglesBefore: still,
    targets: still,
    vitalContact: false,
    vitalParts: 0,
    upness: 1,
    heading,
  });
  const steer = { straightSeconds: [1, 1], turnDegrees: [90, 90], turnRateDegrees: 90, directions: 'left' };

  /** Walks 1 unit/s along `dir(t)` and returns the fitness. */
  function walk(dir: (t: number) => number, steerSettings: Record<string, unknown> = steer): number {
    const task = new WalkTask(walkSettingsSchema.parse({ task: 'walk', seconds: 4, steer: steerSettings }));
    const spider = new FakeSpider(dt);
    task.begin(spider, undefined, 5);
    let x = 0;
    let z = 0;
    for (let k = 0; k < 40; k++) {
      const t = (k + 1) * dt;
      x += Math.sin(dir(t)) * dt;
      z += Math.cos(dir(t)) * dt;
      spider.position = { x, y: 1, z };
      task.step(spider, info(k, dir(t)));
    }
    return task.fitness();
  }

  it('scores a walker that follows the command above one that keeps straight on', () => {
    const task = new WalkTask(walkSettingsSchema.parse({ task: 'walk', seconds: 4, steer }));
    task.begin(new FakeSpider(dt), undefined, 5);
    const follow = walk((t) => task.headingCommand(t) ?? 0);
    const straightOn = walk(() => 0);
    expect(follow).toBeGreaterThan(3);
    expect(straightOn).toBeLessThan(follow - 1.5);
  });

  it('a heading step at the start: keeping straight on scores (cos − k·sin) of the step, turning to it scores it all', () => {
    const step = { straightSeconds: [100, 100], turnDegrees: [0, 0], offsetDegrees: [30, 30], directions: 'left' };
    const blind = walk(() => 0, step);
    expect(blind).toBeCloseTo(4 * (Math.cos(30 * DEG) - Math.sin(30 * DEG)), 6);
    // facing +z when the scored phase begins (the command's reference), then turned to the step
    const turned = walk((t) => (t <= dt ? 0 : 30 * DEG), step);
    expect(turned).toBeGreaterThan(3.9);
    expect(walk(() => 0, { ...step, offsetDegrees: undefined })).toBeCloseTo(4, 6);
  });

  it('commands nothing without steer settings', () => {
    const task = new WalkTask(walkSettingsSchema.parse({ task: 'walk' }));
    task.begin(new FakeSpider(dt));
    expect(task.headingCommand(3)).toBeNull();
  });
});

describe('SpinProgress', () => {
  // one left turn of 90° at 90°/s after 1 s: the command turns during [1, 2]
  const spin = settings({
    mode: 'spin',
    straightSeconds: [1, 1],
    turnDegrees: [90, 90],
    turnRateDegrees: 90,
    directions: 'left',
    lateralWeight: 1,
  });
  const schedule = () => new SteerSchedule(spin, 1, 2);

  it('scores the turn made with the command, up to what it asked, less the distance moved', () => {
    const p = new SpinProgress(spin, schedule());
    p.begin(0, 0, 0);
    let h = 0;
    for (let k = 1; k <= 40; k++) {
      const t = k * 0.05;
      if (t > 1 && t <= 2) h += 4.5 * DEG * 1.2; // turning 20 % faster than asked
      p.record(t, 0, 0.001 * k, h);
    }
    expect(p.turned).toBeCloseTo(90 * DEG, 9); // capped at what was asked
    expect(p.moved).toBeCloseTo(0.04, 9);
    expect(p.distance()).toBeCloseTo(90 * DEG - 0.04, 9);
  });

  it('gives nothing for turning the wrong way or while the command holds', () => {
    const p = new SpinProgress(spin, schedule());
    p.begin(0, 0, 0);
    for (let k = 1; k <= 40; k++) p.record(k * 0.05, 0, 0, -k * 2 * DEG);
    expect(p.turned).toBe(0);
    expect(p.distance()).toBe(0);
  });
});

describe('ArcProgress', () => {
  // the command turns left at 45°/s from 0 for 720°; one-second windows
  const arc = settings({
    mode: 'arc',
    straightSeconds: [0, 0],
    turnDegrees: [720, 720],
    turnRateDegrees: 45,
    directions: 'left',
    lateralWeight: 0.5,
    windowSeconds: 1,
  });
  /** A body moving at `speed` along its heading, which turns at `rate` (rad/s), for 4 s. */
  const drive = (rate: number, speed: number, credit?: number, cap?: number) => {
    const s = {
      ...arc,
      ...(credit === undefined ? {} : { arcStraightCredit: credit }),
      ...(cap ? { arcSpeedCap: cap } : {}),
    };
    const p = new ArcProgress(s, new SteerSchedule(s, 1, 4));
    p.begin(0, 0, 0);
    let x = 0;
    let z = 0;
    let h = 0;
    const dt = 0.05;
    for (let k = 1; k <= 80; k++) {
      h += rate * dt;
      x += speed * dt * Math.sin(h - (rate * dt) / 2);
      z += speed * dt * Math.cos(h - (rate * dt) / 2);
      p.record(k * dt, x, z, h);
    }
    return p;
  };

  it('scores the ground along the heading, whole for a body that turns as asked or faster', () => {
    const follower = drive(45 * DEG, 1);
    expect(follower.ground).toBeGreaterThan(3.85); // four 1-s chords of a 45° arc: 4 × 0.974
    expect(follower.score).toBeCloseTo(follower.ground, 12);
    expect(drive(90 * DEG, 1).score).toBeCloseTo(drive(90 * DEG, 1).ground, 12);
  });

  it('pays a straight walker only the straight credit, and a half-rate turner half the rest', () => {
    expect(drive(0, 1).score).toBeCloseTo(0.25 * 4, 9);
    expect(drive(0, 1, 0).score).toBe(0);
    expect(drive(22.5 * DEG, 1).score).toBeCloseTo((0.25 + 0.75 * 0.5) * drive(22.5 * DEG, 1).ground, 9);
    // the wrong way round: the credit only
    const wrong = drive(-45 * DEG, 1);
    expect(wrong.score).toBeCloseTo(0.25 * wrong.ground, 9);
  });

  it('arcSpeedCap: ground beyond the cap does not count, so only the turn pays above it', () => {
    expect(drive(45 * DEG, 2, undefined, 0.5).ground).toBeCloseTo(4 * 0.5, 12);
    expect(drive(45 * DEG, 0.4, undefined, 0.5).ground).toBeCloseTo(drive(45 * DEG, 0.4).ground, 12);
    expect(drive(0, 2, undefined, 0.5).score).toBeCloseTo(0.25 * 2, 9);
  });

  /** Feeds samples every 0.05 s from `step(k)` → [x, z, heading] for 4 s. */
  const feed = (step: (k: number) => [number, number, number]) => {
    const p = new ArcProgress(arc, new SteerSchedule(arc, 1, 4));
    p.begin(0, 0, 0);
    for (let k = 1; k <= 80; k++) {
      const [x, z, h] = step(k);
      p.record(k * 0.05, x, z, h);
    }
    return p;
  };

  it('pays nothing for rocking forwards while turning and back while turning back', () => {
    // 1 s forwards turning left 30°, 1 s backwards turning right 30°, twice
    const rocker = feed((k) => {
      const phase = k % 40;
      const a = phase <= 20 ? phase / 20 : (40 - phase) / 20;
      return [0, a, a * 30 * DEG];
    });
    expect(rocker.ground).toBeLessThan(0.01);
    expect(rocker.distance()).toBe(0);
  });

  it('pays a straight walk with a wobbling heading only the straight credit', () => {
    // ±20° twice a second: a gait's sway, no net turn
    const wobbler = feed((k) => [0, k * 0.05, 20 * DEG * Math.sin(2 * Math.PI * k * 0.1)]);
    expect(wobbler.distance()).toBeLessThan(0.3 * wobbler.ground);
    expect(wobbler.distance()).toBeGreaterThan(0.2 * wobbler.ground);
  });

  it('gives nothing for turning on the spot or going backwards, and counts the open window', () => {
    expect(drive(45 * DEG, 0).distance()).toBe(0);
    expect(drive(45 * DEG, -1).distance()).toBe(0);
    const p = new ArcProgress(arc, new SteerSchedule(arc, 1, 4));
    p.begin(0, 0, 0);
    p.record(0.5, 0, 0.5, 22.5 * DEG);
    expect(p.score).toBe(0);
    expect(p.distance()).toBeCloseTo(0.5 * Math.cos(11.25 * DEG) - 0.25 * Math.sin(11.25 * DEG), 9);
  });
});

describe('walk task: maxLeadDegrees', () => {
  it('keeps the command within the lead of the turn made', () => {
    const steer = {
      straightSeconds: [0, 0],
      turnDegrees: [180, 180],
      turnRateDegrees: 90,
      directions: 'left',
      maxLeadDegrees: 30,
    };
    const task = new WalkTask(walkSettingsSchema.parse({ task: 'walk', seconds: 4, steer }));
    const spider = new FakeSpider(0.1);
    task.begin(spider, undefined, 1);
    const still = new Float64Array(40);
    for (let k = 0; k < 20; k++) {
      task.step(spider, {
        step: k,
        time: (k + 1) * 0.1,
        dt: 0.1,
        anglesBefore: still,
        targets: still,
        vitalContact: false,
        vitalParts: 0,
        upness: 1,
        heading: 0,
      });
    }
    expect(task.headingCommand(2)).toBeCloseTo(30 * DEG, 12); // asked 180°, the body did not turn
  });
});
