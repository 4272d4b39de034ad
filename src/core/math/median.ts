/** The median of values sorted ascending (the mean of the middle two for an even count); null when there are none. */
export function sortedMedian(sorted: readonly number[]): number | null {
  const n = sorted.length;
  if (n === 0) return null;
  const mid = n >> 1;
  return n % 2 === 1 ? sorted[mid]! : (sorted[mid - 1]! + sorted[mid]!) / 2;
}

/** The median of values in any order (a sorted copy); NaN when there are none. */
export function median(values: readonly number[]): number {
  return sortedMedian([...values].sort((a, b) => a - b)) ?? Number.NaN;
}
