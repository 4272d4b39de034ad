/**
 * The thesis's vibration penalty. Every control step, each joint's commanded direction is
 * recorded as 1 when its target lies above its current angle, else 0; a change of that value is
 * a flip (the record starts at 0, so a first step upwards counts as one). At the end, every joint
 * that flipped more than `thresholdHz` times per scored second on average costs 1/40:
 * factor = 1 − (vibrating joints)/40. The thesis used 5 Hz for walkers and 10 Hz for standers.
 */
import { ACTUATED_JOINT_COUNT } from '../spider-api';

export class VibrationMeter {
  private readonly direction = new Uint8Array(ACTUATED_JOINT_COUNT);
  private readonly flips = new Uint32Array(ACTUATED_JOINT_COUNT);

  constructor(readonly thresholdHz: number) {}

  reset(): void {
    this.direction.fill(0);
    this.flips.fill(0);
  }

  /** Records one control step: the targets set and the angles they were set against. */
  record(targets: Float64Array, anglesBefore: Float64Array): void {
    for (let j = 0; j < ACTUATED_JOINT_COUNT; j++) {
      const dir = targets[j]! > anglesBefore[j]! ? 1 : 0;
      if (dir !== this.direction[j]) this.flips[j]!++;
      this.direction[j] = dir;
    }
  }

  /** Flips of joint j so far. */
  flipCount(j: number): number {
    return this.flips[j]!;
  }

  /** Joints whose average flip rate over `seconds` exceeds the threshold. */
  vibratingJoints(seconds: number): number {
    if (!(seconds > 0)) return 0;
    let n = 0;
    for (let j = 0; j < ACTUATED_JOINT_COUNT; j++) if (this.flips[j]! / seconds > this.thresholdHz) n++;
    return n;
  }

  /** 1 − vibrating joints / 40. */
  factor(seconds: number): number {
    return 1 - this.vibratingJoints(seconds) / ACTUATED_JOINT_COUNT;
  }
}
