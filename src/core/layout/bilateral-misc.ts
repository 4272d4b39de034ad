/**
 * The misc row of a bilateral network (substrate symmetry 'bilateral', controller inputLayout
 * 'bilateral'): the body signals in mirrored pairs, so that the network's left-right symmetry is
 * the body's. Column c and column c + 4 are each other's mirror images (LEG_X), and reflecting the
 * body (x → −x) negates roll and yaw and leaves pitch; so a pair holds a signal on one side and
 * its mirror value on the other:
 *
 *   columns 0 | 4   pitch + roll | pitch − roll   (both signals in one pair: the row has 4 pairs)
 *   columns 1 | 5   yaw          | −yaw
 *   columns 2 | 6   sin ωt       | −sin ωt
 *   columns 3 | 7   cos ωt       | −cos ωt
 *
 * The clock pairs are negated on the right too: the reflected body half a period later reads the
 * reflected inputs, so a symmetric network's gait is its own mirror image half a period on — the
 * alternating gait of a walking spider, and straight, with a yaw input that reaches the two sides
 * with opposite signs to steer by.
 */
import { LEG_COUNT, MISC_SLOTS, TURN_SLOTS } from './body-grid';

/** Names of the bilateral misc row's eight columns, in column order. */
export const BILATERAL_MISC_NAMES = ['pitch+roll', 'yaw', 'sin', 'cos', 'pitch−roll', '−yaw', '−sin', '−cos'] as const;

/** A slot map's names by column (undefined where it names none). */
const namesByColumn = (slots: Readonly<Record<string, number>>): readonly (string | undefined)[] =>
  Array.from({ length: LEG_COUNT }, (_, slot) => Object.entries(slots).find(([, at]) => at === slot)?.[0]);

const THESIS_MISC_NAMES = namesByColumn(MISC_SLOTS);
const TURN_NAMES = namesByColumn(TURN_SLOTS);

/**
 * The body signal a misc-row input slot holds, in either layout (undefined: an unused slot);
 * `turnInputs`: the controller fills the turn slots (turnInputGain).
 */
export function miscInputName(slot: number, bilateral: boolean, turnInputs = false): string | undefined {
  if (bilateral) return BILATERAL_MISC_NAMES[slot];
  const turn = turnInputs ? TURN_NAMES[slot] : undefined;
  return turn !== undefined ? `turn·${turn}` : THESIS_MISC_NAMES[slot];
}

/**
 * Rewrites the misc row of `v` (the sensors' thesis layout, MISC_SLOTS, slots 0..7) into the
 * bilateral layout, in place. Joint and contact rows are left as they are.
 */
export function toBilateralMisc(v: Float64Array): void {
  const pitch = v[MISC_SLOTS.pitch]!;
  const roll = v[MISC_SLOTS.roll]!;
  const yaw = v[MISC_SLOTS.yaw]!;
  const sin = v[MISC_SLOTS.sin2t]!;
  const cos = v[MISC_SLOTS.cos2t]!;
  const half = LEG_COUNT / 2;
  v[0] = pitch + roll;
  v[half] = pitch - roll;
  v[1] = yaw;
  v[half + 1] = -yaw;
  v[2] = sin;
  v[half + 2] = -sin;
  v[3] = cos;
  v[half + 3] = -cos;
}
