import { intArg } from '../args';

/** How every experiment reports: its result and wall seconds as one JSON line (--json) or as its table. */
export function runAndReport<R extends object>(
  values: Record<string, string | boolean | undefined>,
  run: () => R,
  print: (result: R, wallSeconds: number) => void,
): R {
  const started = performance.now();
  const result = run();
  const wall = (performance.now() - started) / 1000;
  if (values.json) process.stdout.write(`${JSON.stringify({ ...result, wallSeconds: wall })}\n`);
  else print(result, wall);
  return result;
}

/** --seeds N (default 10) and --first-seed S (default 1): the seeds an experiment runs. */
export function seedRange(values: Record<string, string | boolean | undefined>): { seeds: number; firstSeed: number } {
  return {
    seeds: intArg('seeds', values.seeds, 10, 1, 10_000),
    firstSeed: intArg('first-seed', values['first-seed'], 1, 0),
  };
}
