/**
 * Bilateral symmetry: a controller that is the body's mirror image of itself. The spider is
 * left-right symmetric (controllers/mirror.ts), but a CPPN painted over x can paint the two sides
 * differently, and then the gait curves; a population whose walkers ignore the yaw input cannot
 * straighten them (docs/benchmarks.md, "Levers, session 9"). Two switches, always together:
 *
 * - `substrate.symmetry: 'bilateral'` (substrate.ts, decode.ts): the CPPN is asked about a link
 *   with the source's |x| and the target's x on the source's side, so every link weighs what its
 *   mirror image weighs;
 * - `controller.inputLayout: 'bilateral'` (core/layout/bilateral-misc.ts): the misc row's body
 *   signals in mirrored pairs (the thesis layout has them all on one side).
 *
 * The controller then acts on the reflected body, half a clock period later, as the reflection
 * of how it acts now: its gait is symmetric and alternating, and the yaw input turns the two
 * sides' legs in opposite senses.
 */

/** The sections of a run's settings or a genome file these checks read. */
export interface BilateralSpec {
  substrate?: { symmetry?: 'bilateral' };
  controller?: { inputLayout?: 'thesis' | 'bilateral' };
  sensors?: { attitude?: string; clock?: string };
  method?: string;
  supg?: unknown;
}

/** Why these settings cannot run a bilateral network (empty when they can), by field. */
export function bilateralProblems(spec: BilateralSpec): string[] {
  const symmetric = spec.substrate?.symmetry === 'bilateral';
  const pairs = spec.controller?.inputLayout === 'bilateral';
  if (!symmetric && !pairs) return [];
  const problems: string[] = [];
  if (symmetric && !pairs)
    problems.push(
      "controller.inputLayout: must be 'bilateral' with substrate.symmetry 'bilateral' (a symmetric network reads the body's signals in mirrored pairs)",
    );
  if (pairs && !symmetric)
    problems.push("substrate.symmetry: must be 'bilateral' with controller.inputLayout 'bilateral'");
  if (spec.method === 'es-hyperneat')
    problems.push(
      'method: ES-HyperNEAT places hidden nodes of its own; the bilateral switches are for the fixed substrate',
    );
  if (spec.supg !== undefined) problems.push('supg: not with the bilateral switches (SUPG patterns are not mirrored)');
  if (spec.sensors?.attitude === 'thesis-raw')
    problems.push(
      "sensors.attitude: the bilateral inputs need 'normalised' (raw Euler angles do not flip sign in a mirror)",
    );
  if (spec.sensors?.clock === 'constant')
    problems.push("sensors.clock: the bilateral inputs need 'sin-cos' (their clock pairs assume a periodic clock)");
  return problems;
}
