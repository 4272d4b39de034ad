import { describe, expect, it } from 'vitest';
import { slideDistance } from './friction-rig';

/** The spider's contacts: 0.84 per surface, combined as Bullet does (product): μ = 0.7056, i.e. 35.2°. */
const MU = 0.84 * 0.84;
const CRITICAL_DEG = (Math.atan(MU) * 180) / Math.PI;

describe('friction: a loaded foot (8 kg, a tarsus box) on a tilted plane, 2 s', () => {
  it('Coulomb model (ours): sticks 1.5° below atan(μ) = 35.2° and slides 1.5° above it', () => {
    expect(CRITICAL_DEG).toBeCloseTo(35.2, 1);
    expect(slideDistance({ angleDeg: CRITICAL_DEG - 1.5, coulomb: true, friction: MU })).toBeLessThan(0.05);
    expect(slideDistance({ angleDeg: CRITICAL_DEG + 1.5, coulomb: true, friction: MU })).toBeGreaterThan(0.3);
    // sliding obeys a = g (sin α − μ cos α): at 45° the foot covers about ½·a·t² in 2 s
    const a = 9.81 * (Math.sin(Math.PI / 4) - MU * Math.cos(Math.PI / 4));
    expect(slideDistance({ angleDeg: 45, coulomb: true, friction: MU })).toBeCloseTo(0.5 * a * 4, 0);
  });

  it("cannon-es's own model (μ·g·mass per step) holds the same foot even on a 60° slope", () => {
    expect(slideDistance({ angleDeg: 60, coulomb: false, friction: 0.84 })).toBeLessThan(0.05);
    expect(slideDistance({ angleDeg: 60, coulomb: true, friction: MU })).toBeGreaterThan(5);
  });
});
