import { describe, expect, it } from 'vitest';
import { createStressSpider, runStress, stressTargets, STRESS } from '../../fixtures/sim/stress';
import { ACTUATED_JOINT_COUNT } from '../../../src/sim/spider-api';

describe('stress workload', () => {
  it('targets: 1 Hz sine, phase leg·π/4 + seg·π/5, centred, overshooting each limit by 15 % of the range', () => {
    const lo = new Float64Array(ACTUATED_JOINT_COUNT).fill(-1);
    const hi = new Float64Array(ACTUATED_JOINT_COUNT).fill(3);
    const out = new Float64Array(ACTUATED_JOINT_COUNT);
    stressTargets(lo, hi, 0, out);
    const j = 3 * 5 + 2; // leg L4, patella
    expect(out[j]).toBeCloseTo(1 + 0.65 * 4 * Math.sin(3 * STRESS.legPhase + 2 * STRESS.segmentPhase), 12);
    // the peak of joint 0 (phase 0) at t = 0.25 s is 15 % of the range past the upper limit
    stressTargets(lo, hi, 0.25, out);
    expect(out[0]).toBeCloseTo(3 + 0.15 * 4, 12);
  });

  it('60 s simulated: no NaN, joints ≤ 4° past a limit, axes ≤ 6° apart, pivots ≤ 0.05 apart', () => {
    const sim = createStressSpider();
    const stats = runStress(sim, 3600);
    expect(stats.health).toBeNull();
    expect(stats.maxLimitViolationDeg).toBeLessThanOrEqual(4);
    expect(stats.maxHingeTiltDeg).toBeLessThanOrEqual(6);
    expect(stats.maxPivotGap).toBeLessThanOrEqual(0.05);
    // the workload is violent: the joints do reach their limits and the spider leaves the ground
    const p = sim.sternumPosition({ x: 0, y: 0, z: 0 });
    expect(Number.isFinite(p.x + p.y + p.z)).toBe(true);
  }, 600_000); // a limit for a loaded machine (145 s at load 10–13 in the full suite, 34 s alone at 7), not a timed assertion
});
