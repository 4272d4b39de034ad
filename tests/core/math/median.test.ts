import { describe, expect, it } from 'vitest';
import { median, sortedMedian } from '../../../src/core/math/median';

describe('sortedMedian', () => {
  it('is the middle value, or the mean of the middle two, and null for none', () => {
    expect(sortedMedian([1, 2, 9])).toBe(2);
    expect(sortedMedian([1, 2, 4, 9])).toBe(3);
    expect(sortedMedian([5])).toBe(5);
    expect(sortedMedian([])).toBeNull();
  });
});

describe('median', () => {
  it('takes values in any order without reordering them; NaN for none', () => {
    const xs = [9, 1, 4, 2];
    expect(median(xs)).toBe(3);
    expect(xs).toEqual([9, 1, 4, 2]);
    expect(median([9, 1, 2])).toBe(2);
    expect(median([])).toBeNaN();
  });
});
