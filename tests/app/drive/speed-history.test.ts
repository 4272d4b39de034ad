import { describe, expect, it } from 'vitest';
import { SpeedHistory } from '../../../src/app/drive/speed-history';

function collect(h: SpeedHistory): [number, number][] {
  const out: [number, number][] = [];
  h.forEach((t, v) => out.push([t, v]));
  return out;
}

describe('SpeedHistory', () => {
  it('keeps the samples within its span, oldest first, and their maximum', () => {
    const h = new SpeedHistory(2, 16);
    for (let i = 0; i <= 10; i++) h.push(i * 0.5, i);
    expect(collect(h)).toEqual([
      [3, 6],
      [3.5, 7],
      [4, 8],
      [4.5, 9],
      [5, 10],
    ]);
    expect(h.max()).toBe(10);
  });

  it('skips repeated times (paused) and starts afresh when the clock goes back (reset)', () => {
    const h = new SpeedHistory(10, 8);
    h.push(1, 1);
    h.push(1, 5);
    expect(h.size).toBe(1);
    h.push(2, 2);
    h.push(0.5, 3);
    expect(collect(h)).toEqual([[0.5, 3]]);
  });

  it('overwrites the oldest samples when full', () => {
    const h = new SpeedHistory(100, 4);
    for (let i = 1; i <= 6; i++) h.push(i, i);
    expect(collect(h).map(([t]) => t)).toEqual([3, 4, 5, 6]);
  });
});
