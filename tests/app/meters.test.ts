import { describe, expect, it } from 'vitest';
import { FrameStats, quantile, RealtimeMeter, SpeedMeter } from '../../src/app/meters';

describe('RealtimeMeter', () => {
  it('reads simulated seconds per wall second over its window', () => {
    const m = new RealtimeMeter(1);
    expect(m.value).toBe(0);
    // 3 wall seconds at 60 frames/s; the simulation runs at half speed for the last 1.5 s.
    let sim = 0;
    for (let i = 0; i <= 180; i++) {
      const wall = i / 60;
      if (i > 0) sim += i > 90 ? 0.5 / 60 : 1 / 60;
      m.sample(wall, sim);
    }
    expect(m.value).toBeCloseTo(0.5, 6);
  });

  it('starts afresh when the simulation clock goes back (a reset)', () => {
    const m = new RealtimeMeter(1);
    for (let i = 0; i <= 60; i++) m.sample(i / 60, (i / 60) * 2);
    expect(m.value).toBeCloseTo(2, 6);
    m.sample(61 / 60, 0);
    expect(m.value).toBe(0);
    m.sample(62 / 60, 1 / 60);
    expect(m.value).toBeCloseTo(1, 6);
  });

  it('reads 0 while the simulation clock stands still', () => {
    const m = new RealtimeMeter(1);
    for (let i = 0; i <= 120; i++) m.sample(i / 60, 5);
    expect(m.value).toBe(0);
  });
});

describe('SpeedMeter', () => {
  it('is the horizontal speed over the window, ignoring height', () => {
    const m = new SpeedMeter(0.5);
    // 3 units/s along a 3-4-5 direction: x speed 1.8, z speed 2.4.
    for (let i = 0; i <= 120; i++) {
      const t = i / 60;
      m.sample(t, 1.8 * t, 2.4 * t);
    }
    expect(m.value).toBeCloseTo(3, 9);
  });

  it('averages a back-and-forth wobble over the window', () => {
    const m = new SpeedMeter(0.5);
    // Oscillates with period 0.5 s about a fixed point: no net motion over a full window.
    for (let i = 0; i <= 120; i++) {
      const t = i / 60;
      m.sample(t, 0, 0.3 * Math.sin(4 * Math.PI * t));
    }
    expect(m.value).toBeLessThan(1e-9);
  });

  it('restarts when time does not increase', () => {
    const m = new SpeedMeter(0.5);
    for (let i = 0; i <= 60; i++) m.sample(i / 60, 0, i / 60);
    m.sample(0, 0, 0);
    expect(m.value).toBe(0);
  });
});

describe('FrameStats', () => {
  it('reports median, p95 and max of the recorded frames (nearest rank)', () => {
    const f = new FrameStats(100);
    for (let i = 1; i <= 100; i++) f.record(101 - i); // 100 .. 1
    const s = f.summary();
    expect(s).toEqual({ frames: 100, medianMs: 50, p95Ms: 95, maxMs: 100 });
  });

  it('keeps only the newest `capacity` frames', () => {
    const f = new FrameStats(10);
    for (let i = 0; i < 10; i++) f.record(1000);
    for (let i = 0; i < 10; i++) f.record(1);
    expect(f.summary().maxMs).toBe(1);
  });

  it('quantile of an empty list is 0', () => {
    expect(quantile([], 0.5)).toBe(0);
    expect(new FrameStats().summary().frames).toBe(0);
  });
});
