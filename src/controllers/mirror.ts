/**
 * A controller's mirror image: the spider is left-right symmetric (L legs at +x, R legs at −x,
 * the same joint limits and rest angles, and hinge axes that are each other's reflections, so one
 * joint angle gives mirrored poses on the two sides), so a controller that turns left becomes one
 * that turns right by seeing the world reflected and acting reflected:
 *   inputs:  leg columns L_i ↔ R_i swapped (contacts and joint angles); roll and yaw negated
 *            (both flip under the reflection x → −x), pitch and the clock as they are;
 *   outputs: leg columns swapped.
 * The heading command is part of the yaw input (yaw − command), so a right turn asked of the
 * mirror is the left turn its original was evolved for. Only for the normalised attitude: the
 * thesis's raw Euler angles do not flip by sign.
 */
import { LEG_COUNT, MISC_SLOTS, ROW_COUNT, SLOT_COUNT } from '../core/layout/body-grid';
import type { Controller } from '../sim/controller';
import type { ControllerSpec } from './controller-spec';

const HALF = LEG_COUNT / 2;

/** Writes the mirror of a 56-slot vector: leg columns L_i ↔ R_i swapped in every row but misc. */
function swapLegColumns(from: Float64Array, to: Float64Array): void {
  to.set(from.subarray(0, LEG_COUNT), 0); // the misc row holds body signals, not legs
  for (let row = 1; row < ROW_COUNT; row++) {
    const base = row * LEG_COUNT;
    for (let leg = 0; leg < HALF; leg++) {
      to[base + leg] = from[base + leg + HALF]!;
      to[base + leg + HALF] = from[base + leg]!;
    }
  }
}

/** The sensor vector the mirrored body would read: legs swapped, roll and yaw negated. */
export function mirrorInputs(inputs: Float64Array, out: Float64Array): Float64Array {
  swapLegColumns(inputs, out);
  out[MISC_SLOTS.roll] = -inputs[MISC_SLOTS.roll]!;
  out[MISC_SLOTS.yaw] = -inputs[MISC_SLOTS.yaw]!;
  return out;
}

export class MirroredController implements Controller {
  private readonly inputs = new Float64Array(SLOT_COUNT);
  private readonly outputs = new Float64Array(SLOT_COUNT);

  constructor(readonly inner: Controller) {}

  reset(): void {
    this.inner.reset();
  }

  act(inputs: Float64Array, time: number, outputs: Float64Array): void {
    this.inner.act(mirrorInputs(inputs, this.inputs), time, this.outputs);
    swapLegColumns(this.outputs, outputs);
  }
}

/** The spec of a controller's mirror image (its label marked as such). */
export function mirroredSpec(spec: ControllerSpec, label = `${spec.label} (mirrored)`): ControllerSpec {
  if (spec.sensors && spec.sensors.attitude !== 'normalised')
    throw new Error(`${spec.label}: only a controller with the normalised attitude can be mirrored`);
  return { ...spec, label, create: (joints) => new MirroredController(spec.create(joints)) };
}
