/** The start-pose perturbation's targets: rest plus a seeded uniform offset per joint, clamped. */
import { Rng } from '../../core/rng/rng';
import type { JointRanges } from '../actuators';
import { ACTUATED_JOINT_COUNT } from '../spider-api';

export function drawPerturbation(seed: number, joints: JointRanges, jointAngle: number): Float64Array {
  const rng = new Rng(seed);
  const out = new Float64Array(ACTUATED_JOINT_COUNT);
  for (let j = 0; j < ACTUATED_JOINT_COUNT; j++) {
    const a = joints.restAngles[j]! + rng.uniform(-jointAngle, jointAngle);
    out[j] = Math.min(joints.upperLimits[j]!, Math.max(joints.lowerLimits[j]!, a));
  }
  return out;
}
