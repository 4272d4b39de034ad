/**
 * How a network controller runs (src/controllers/network-controller.ts holds the controller): a
 * genome file's `controller` section and the run settings' `controller`, validated by one schema.
 *
 * outputOrigin says what a zero output means: 'mid-range' (the thesis), the middle of each joint's
 * range; 'rest-pose' (ours), the rest pose. heading says what the yaw input is measured from:
 * 'world' (the thesis), the spawn heading; 'takeover' (ours), the heading when the controller was
 * last reset. The controller's file says why. yawGain (ours) scales the yaw input, clamped to
 * [−1, 1], so that a small heading error is not a small input among 55 others. turnInputGain
 * (ours) adds the turn inputs: the heading error times the clock (core/layout/body-grid.ts
 * TURN_SLOTS), a signal that scales the gait's own rhythm on one side against the other.
 */
import { z } from 'zod';
import { formatIssues } from '../validation/issues';

export type RecurrentState = 'flush' | 'keep';
export type OutputOrigin = 'mid-range' | 'rest-pose';
export type HeadingReference = 'world' | 'takeover';
export type InputLayout = 'thesis' | 'bilateral';

export interface NetworkControllerSettings {
  /** Synchronous activations per control step (a signal crosses one link per activation). */
  activationsPerStep: number;
  recurrentState: RecurrentState;
  /** What a zero output means (see the file comment); 'mid-range' when absent. */
  outputOrigin?: OutputOrigin;
  /** What the yaw input is measured from (see the file comment); 'world' when absent. */
  heading?: HeadingReference;
  /** The yaw input × this, clamped to [−1, 1], after the heading reference; 1 when absent. */
  yawGain?: number;
  /**
   * 'bilateral' (ours): the misc row's body signals in mirrored pairs (core/layout/bilateral-misc.ts),
   * for a network on a bilateral substrate; 'thesis' when absent (the sensors' own layout).
   */
  inputLayout?: InputLayout;
  /**
   * Turn inputs (ours; absent: none, the slots stay 0): misc slots TURN_SLOTS.sin / .cos carry
   * u·sin ωt and u·cos ωt, u = clamp(turnInputGain × the heading error / π, −1, 1), the error as
   * the yaw input has it after the heading reference, before yawGain. With the thesis layout only.
   */
  turnInputGain?: number;
}

export const DEFAULT_NETWORK_CONTROLLER_SETTINGS: Readonly<NetworkControllerSettings> = Object.freeze({
  activationsPerStep: 4,
  recurrentState: 'flush',
});

/** What the thesis's walking champion was evolved with. */
export const THESIS_WALKER_CONTROLLER_SETTINGS: Readonly<NetworkControllerSettings> = Object.freeze({
  activationsPerStep: 8,
  recurrentState: 'flush',
});

export const networkControllerSettingsSchema = z
  .object({
    activationsPerStep: z.number().int().min(1).max(1000),
    recurrentState: z.enum(['flush', 'keep']),
    outputOrigin: z.enum(['mid-range', 'rest-pose']).optional(),
    heading: z.enum(['world', 'takeover']).optional(),
    yawGain: z.number().positive().max(100).optional(),
    inputLayout: z.enum(['thesis', 'bilateral']).optional(),
    turnInputGain: z.number().positive().max(100).optional(),
  })
  .strict()
  .refine((s) => s.turnInputGain === undefined || s.inputLayout !== 'bilateral', {
    message: 'turnInputGain needs the thesis input layout (the bilateral misc row has no free slot)',
    path: ['turnInputGain'],
  });

/** Validates settings (missing keys take the defaults); lists every problem by key. */
export function parseNetworkControllerSettings(raw: unknown): NetworkControllerSettings {
  // keys left out (or undefined) take the defaults
  const given =
    raw !== null && typeof raw === 'object' && !Array.isArray(raw)
      ? Object.entries(raw).filter(([, v]) => v !== undefined)
      : undefined;
  const base = given ? { ...DEFAULT_NETWORK_CONTROLLER_SETTINGS, ...Object.fromEntries(given) } : raw;
  const parsed = networkControllerSettingsSchema.safeParse(base);
  if (!parsed.success) {
    const problems = formatIssues(parsed.error, '', { root: '(settings)' });
    throw new Error(`invalid controller settings: ${problems.join('; ')}`);
  }
  return parsed.data;
}
