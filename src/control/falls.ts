/**
 * Falls: runs of steps with a vital part on the ground. Contact flickers while a body lies or
 * drags on the ground, so runs separated by fewer than `mergeSteps` clear steps are one fall.
 */

export interface Fall {
  /** First step with vital contact, and the step after the last one. */
  readonly start: number;
  readonly end: number;
}

/** The falls within steps [from, to) of a per-step vital-contact record. */
export function findFalls(vital: Uint8Array, from: number, to: number, mergeSteps: number): Fall[] {
  const falls: Fall[] = [];
  let start = -1;
  let last = -1;
  for (let i = from; i < to; i++) {
    if (!vital[i]) continue;
    if (start < 0) start = i;
    else if (i - last - 1 > 0 && i - last - 1 >= mergeSteps) {
      falls.push({ start, end: last + 1 });
      start = i;
    }
    last = i;
  }
  if (start >= 0) falls.push({ start, end: last + 1 });
  return falls;
}

/** Steps with vital contact in [from, to). */
export function vitalSteps(vital: Uint8Array, from: number, to: number): number {
  let n = 0;
  for (let i = from; i < to; i++) n += vital[i]!;
  return n;
}
