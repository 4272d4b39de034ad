/**
 * Physics benchmark: the stress workload (tests/fixtures/sim/stress.ts) at 60 Hz control, as the pybullet
 * anchor runs it (../shared/anchors/pybullet_spider_stress.py): per run a fresh spider, 60 warm-up
 * control steps, then `--steps` timed control steps; a timed step is what a controller pays (read
 * the 40 angles, compute targets, set them, step). Median over `--runs` runs.
 *
 *   npm run --silent bench:sim -- --json       one JSON line
 *   npm run --silent bench:sim                  a table
 *   options: --steps 900 --runs 5 --warmup 60 --iterations N --substeps N
 */
import { parseArgs } from 'node:util';
import { createStressSpider, measureHinges, runStress, stressTargets, type StressStats } from '../fixtures/sim/stress';
import { ACTUATED_JOINT_COUNT } from '../../src/sim/spider-api';
import type { SpiderOptions } from '../../src/sim/physics/spider';
import { median } from '../../src/core/math/median';

const { values } = parseArgs({
  options: {
    json: { type: 'boolean', default: false },
    steps: { type: 'string', default: '900' },
    runs: { type: 'string', default: '5' },
    warmup: { type: 'string', default: '60' },
    iterations: { type: 'string' },
    substeps: { type: 'string' },
  },
  strict: true,
});

const steps = Number(values.steps);
const runs = Number(values.runs);
const warmup = Number(values.warmup);
const options: SpiderOptions = {};
if (values.iterations !== undefined) options.solverIterations = Number(values.iterations);
if (values.substeps !== undefined) options.substeps = Number(values.substeps);

/** One timed run; returns control steps per second and the worst limit excursion it read. */
function timedRun(): { sps: number; violationDeg: number } {
  const sim = createStressSpider(options);
  const angles = new Float64Array(ACTUATED_JOINT_COUNT);
  const targets = new Float64Array(ACTUATED_JOINT_COUNT);
  let worst = 0;
  const step = () => {
    sim.readAngles(angles);
    for (let j = 0; j < ACTUATED_JOINT_COUNT; j++) {
      const past = Math.max(sim.lowerLimits[j]! - angles[j]!, angles[j]! - sim.upperLimits[j]!);
      if (!(past <= worst)) worst = past;
    }
    stressTargets(sim.lowerLimits, sim.upperLimits, sim.time, targets);
    sim.setTargets(targets);
    sim.stepControl();
  };
  for (let k = 0; k < warmup; k++) step();
  const t0 = performance.now();
  for (let k = 0; k < steps; k++) step();
  const t1 = performance.now();
  return { sps: steps / ((t1 - t0) / 1000), violationDeg: (worst * 180) / Math.PI };
}

/** Untimed run over the same steps measuring every hinge (held ones too): limits, tilt, pivots. */
function qualityRun(): StressStats {
  const sim = createStressSpider(options);
  const stats = runStress(sim, warmup + steps, true);
  measureHinges(sim, stats);
  return stats;
}

const quality = qualityRun();
const results = Array.from({ length: runs }, timedRun);
const sps = median(results.map((r) => r.sps));
const settings = createStressSpider(options).settings;
const out = {
  engine: 'cannon-es',
  steps_per_s: Math.round(sps * 100) / 100,
  ms_per_step: Math.round((1000 / sps) * 10000) / 10000,
  realtime_factor: Math.round(sps * settings.controlDt * 1000) / 1000,
  max_limit_violation_deg:
    Math.round(Math.max(quality.maxLimitViolationDeg, ...results.map((r) => r.violationDeg)) * 1000) / 1000,
  max_hinge_tilt_deg: Math.round(quality.maxHingeTiltDeg * 1000) / 1000,
  solver_iterations: settings.solverIterations,
  steps,
  // diagnostics
  runs,
  warmup,
  substeps: settings.substeps,
  max_pivot_gap: Math.round(quality.maxPivotGap * 1e5) / 1e5,
  healthy: quality.health === null,
  steps_per_s_runs: results.map((r) => Math.round(r.sps * 10) / 10),
};

if (values.json) {
  console.log(JSON.stringify(out));
} else {
  console.log(`stress workload, ${runs} runs × (${warmup} warm-up + ${steps} timed) control steps at 60 Hz`);
  for (const [k, v] of Object.entries(out))
    console.log(`  ${k.padEnd(26)} ${Array.isArray(v) ? v.join(', ') : String(v)}`);
}
