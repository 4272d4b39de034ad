/**
 * Stand still (the thesis's Standing experiments). Fitness, as its program computed it:
 *
 *   stillness × lifespan × vibration
 *
 * stillness = product over scored steps of 1/(max(|v_i| − tolerance, 0)·dt + 1) for each of the
 * sternum's velocity components v_x, v_y, v_z (tolerance 0 in the thesis); its first two scored
 * steps are skipped (the program reset the product there). lifespan = scored seconds survived.
 * vibration = 1 − (joints flipping direction more than 10 times a second)/40.
 * By default the episode ends when a vital part touches the ground (which caps the lifespan).
 */
import { z } from 'zod';
import type { SpiderSim, Vec3Out } from '../spider-api';
import { VitalContactLog, baseSettingsFields, vitalContactRuleSchema } from './common';
import type { StepVerdict, Task, TaskDefinition, TaskStepInfo } from './task';
import { VibrationMeter } from './vibration';

export const standSettingsSchema = z.strictObject({
  task: z.literal('stand'),
  ...baseSettingsFields(10),
  /** 'end' (the thesis), 'penalise' (× 1/(1 + vital part-seconds/29)) or 'ignore'. */
  vitalContact: vitalContactRuleSchema.default('end'),
  vibrationHz: z.number().positive().default(10),
  /** Speed per component that costs nothing (the thesis: 0). */
  velocityTolerance: z.number().nonnegative().default(0),
  /** Scored steps at the start that the stillness product ignores (the thesis: 2). */
  settleSteps: z.number().int().nonnegative().default(2),
});
export type StandSettings = z.infer<typeof standSettingsSchema>;

/** The thesis's per-component score: 1/(max(|v| − tolerance, 0)·dt + 1). */
export function stillnessScore(v: number, dt: number, tolerance: number): number {
  return 1 / (Math.max(Math.abs(v) - tolerance, 0) * dt + 1);
}

const _v: Vec3Out = { x: 0, y: 0, z: 0 };

export class StandTask implements Task {
  readonly name = 'stand';
  readonly worstFitness = 0;
  stopReason: string | null = null;
  private stillness = 1;
  private lifespan = 0;
  private readonly vibration: VibrationMeter;
  private readonly vital = new VitalContactLog();

  constructor(readonly settings: StandSettings) {
    this.vibration = new VibrationMeter(settings.vibrationHz);
  }

  begin(_spider: SpiderSim): void {
    this.stillness = 1;
    this.lifespan = 0;
    this.stopReason = null;
    this.vibration.reset();
    this.vital.reset();
  }

  step(spider: SpiderSim, info: TaskStepInfo): StepVerdict {
    const s = this.settings;
    this.vibration.record(info.targets, info.anglesBefore);
    if (info.step >= s.settleSteps) {
      spider.sternumVelocity(_v);
      this.stillness *= stillnessScore(_v.x, info.dt, s.velocityTolerance);
      this.stillness *= stillnessScore(_v.y, info.dt, s.velocityTolerance);
      this.stillness *= stillnessScore(_v.z, info.dt, s.velocityTolerance);
    }
    this.lifespan = info.time;
    this.vital.record(info.vitalContact, info.vitalParts, info.dt);
    if (info.vitalContact && s.vitalContact === 'end') {
      this.stopReason = 'vital-contact';
      return 'stop';
    }
    return 'continue';
  }

  fitness(): number {
    const penalty = this.settings.vitalContact === 'penalise' ? this.vital.penaltyFactor() : 1;
    return this.stillness * this.lifespan * this.vibration.factor(this.lifespan) * penalty;
  }

  summary(): Record<string, number> {
    return {
      fitness: this.fitness(),
      stillness: this.stillness,
      lifespan: this.lifespan,
      vibration: this.vibration.factor(this.lifespan),
      vibratingJoints: this.vibration.vibratingJoints(this.lifespan),
      vitalContactSeconds: this.vital.contactSeconds,
      vitalPenalty: this.settings.vitalContact === 'penalise' ? this.vital.penaltyFactor() : 1,
    };
  }
}

export const standTask: TaskDefinition<StandSettings> = {
  name: 'stand',
  description: 'Stand still: stillness of the sternum × lifespan × vibration (thesis Standing experiments).',
  schema: standSettingsSchema,
  create: (settings) => new StandTask(settings),
};
