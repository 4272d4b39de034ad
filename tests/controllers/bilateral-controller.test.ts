import { describe, expect, it } from 'vitest';
import { mirrorInputs } from '../../src/controllers/mirror';
import { spiderNetworkController } from '../../src/controllers/network-controller';
import type { NetworkControllerSettings } from '../../src/core/hyperneat/controller-settings';
import { SubstrateDecoder } from '../../src/core/hyperneat/decode';
import { THESIS_SUBSTRATE } from '../../src/core/hyperneat/substrate';
import { BILATERAL_MISC_NAMES, miscInputName, toBilateralMisc } from '../../src/core/layout/bilateral-misc';
import { LEG_COUNT, MISC_SLOTS, SEGMENT_COUNT, SLOT_COUNT, jointSlot } from '../../src/core/layout/body-grid';
import { Rng } from '../../src/core/rng/rng';
import { randomCppn } from '../core/cppn/random-cppn';

const SETTINGS: Partial<NetworkControllerSettings> = {
  activationsPerStep: 8,
  recurrentState: 'flush',
  outputOrigin: 'rest-pose',
  heading: 'takeover',
  yawGain: 2,
  inputLayout: 'bilateral',
};

/** Sensor values as the thesis layout holds them (src/sim/sensors.ts), at clock phase `phase`. */
function sensors(rng: Rng, phase: number): Float64Array {
  const v = new Float64Array(SLOT_COUNT);
  for (let i = LEG_COUNT; i < SLOT_COUNT; i++) v[i] = rng.uniform(-0.2, 0.2); // small: outputs off saturation
  v[MISC_SLOTS.pitch] = rng.uniform(-0.2, 0.2);
  v[MISC_SLOTS.roll] = rng.uniform(-0.2, 0.2);
  v[MISC_SLOTS.yaw] = rng.uniform(-0.3, 0.3);
  v[MISC_SLOTS.sin2t] = Math.sin(phase);
  v[MISC_SLOTS.cos2t] = Math.cos(phase);
  return v;
}

/** The reflected body half a clock period later: legs swapped, roll and yaw negated, the clock negated. */
function reflectedHalfPeriodOn(v: Float64Array): Float64Array {
  const m = mirrorInputs(v, new Float64Array(SLOT_COUNT));
  m[MISC_SLOTS.sin2t] = -v[MISC_SLOTS.sin2t]!;
  m[MISC_SLOTS.cos2t] = -v[MISC_SLOTS.cos2t]!;
  return m;
}

/** Largest gap between joint outputs of `b` and the reflection of `a`. */
function reflectionGap(a: Float64Array, b: Float64Array): number {
  let gap = 0;
  for (let leg = 0; leg < LEG_COUNT; leg++)
    for (let seg = 0; seg < SEGMENT_COUNT; seg++) {
      const other = (leg + LEG_COUNT / 2) % LEG_COUNT;
      gap = Math.max(gap, Math.abs(b[jointSlot(other, seg)]! - a[jointSlot(leg, seg)]!));
    }
  return gap;
}

describe('a bilateral controller', () => {
  it('lays the misc row out in mirrored pairs', () => {
    const v = new Float64Array(SLOT_COUNT);
    v[MISC_SLOTS.pitch] = 0.1;
    v[MISC_SLOTS.roll] = 0.02;
    v[MISC_SLOTS.yaw] = -0.3;
    v[MISC_SLOTS.sin2t] = 0.6;
    v[MISC_SLOTS.cos2t] = 0.8;
    v[LEG_COUNT] = 1; // a contact stays put
    toBilateralMisc(v);
    const want = [0.12, -0.3, 0.6, 0.8, 0.08, 0.3, -0.6, -0.8, 1];
    want.forEach((x, i) => expect(v[i]).toBeCloseTo(x, 12));
    expect(BILATERAL_MISC_NAMES).toHaveLength(LEG_COUNT);
    // What the substrate view and `cli inspect` call the slots, in each layout.
    expect([miscInputName(1, true), miscInputName(5, true), miscInputName(2, false), miscInputName(4, false)]).toEqual([
      'yaw',
      '−yaw',
      'yaw',
      undefined,
    ]);
    // with turn inputs (turnInputGain) the thesis layout's free slots 4 and 5 are named; the rest as before
    expect([miscInputName(4, false, true), miscInputName(5, false, true), miscInputName(2, false, true)]).toEqual([
      'turn·sin',
      'turn·cos',
      'yaw',
    ]);
  });

  it('acts on the reflected body half a period later as the reflection of how it acts now', () => {
    const rng = new Rng(3);
    const decode = new SubstrateDecoder({ ...THESIS_SUBSTRATE, symmetry: 'bilateral' });
    let moved = 0;
    for (let trial = 0; trial < 4; trial++) {
      const net = decode.decode(randomCppn(rng, { inputs: 6, outputs: 2, hidden: 2, density: 0.3 }));
      const v = sensors(rng, rng.uniform(0, 2 * Math.PI));
      const a = new Float64Array(SLOT_COUNT);
      const b = new Float64Array(SLOT_COUNT);
      spiderNetworkController(net, SETTINGS).act(v, 0, a);
      spiderNetworkController(net, SETTINGS).act(reflectedHalfPeriodOn(v), 0.5, b);
      expect(reflectionGap(a, b)).toBeLessThan(1e-9);
      // The thesis layout on the same network is not symmetric: the pairs are what make it so.
      const plainA = new Float64Array(SLOT_COUNT);
      const plainB = new Float64Array(SLOT_COUNT);
      const plain = { ...SETTINGS, inputLayout: 'thesis' as const };
      spiderNetworkController(net, plain).act(v, 0, plainA);
      spiderNetworkController(net, plain).act(reflectedHalfPeriodOn(v), 0.5, plainB);
      moved = Math.max(moved, reflectionGap(plainA, plainB));
    }
    expect(moved).toBeGreaterThan(1e-2);
  });
});
