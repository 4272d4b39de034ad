/**
 * The rest-pose controller: every joint output maps to the joint's rest angle, whatever the
 * inputs. The simplest thing that stands, and the baseline the stand task is measured against.
 */
import type { Controller } from '../../core/controller';
import { targetsToOutputs, type JointRanges } from '../actuators';
import { SLOT_COUNT } from '../../core/layout/body-grid';

export class RestPoseController implements Controller {
  private readonly restOutputs = new Float64Array(SLOT_COUNT);

  constructor(joints: JointRanges) {
    targetsToOutputs(joints.restAngles, joints.lowerLimits, joints.upperLimits, this.restOutputs);
  }

  reset(): void {}

  act(_inputs: Float64Array, _time: number, outputs: Float64Array): void {
    outputs.set(this.restOutputs);
  }
}
