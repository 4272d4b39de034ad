// The population view's lanes: a streamed evaluation takes a free lane and keeps it; a finished
// one's lane goes to the next evaluation; eight busy lanes turn a ninth away; poses blend between
// frames as they arrive and sit at their lane's origin; a new trial jumps instead of blending.
import { describe, expect, it } from 'vitest';
import { LANE_OFFSETS, MAX_LANES, PopulationLanes } from '../../../src/app/evolve/population-lanes';
import { labelText } from '../../../src/app/evolve/population-watch';
import type { PoseFrame } from '../../../src/evolution/evaluation-stream';

const BODIES = 2;
function frame(x: number, over: Partial<PoseFrame> = {}): PoseFrame {
  const poses = new Float32Array(BODIES * 7);
  for (let b = 0; b < BODIES; b++) poses.set([x + b, 1, 0, 0, 0, 0, 1], b * 7);
  return { trial: 0, time: x, phase: 'scored', score: x / 10, done: false, poses, ...over };
}

describe('PopulationLanes', () => {
  it('gives each evaluation a lane, reuses finished lanes and turns away a ninth busy one', () => {
    const lanes = new PopulationLanes(BODIES);
    lanes.generation(new Map([[100, 7]]));
    for (let id = 100; id < 100 + MAX_LANES; id++) lanes.frame(id, frame(1), 0);
    expect(lanes.infos().map((l) => l?.id)).toEqual([100, 101, 102, 103, 104, 105, 106, 107]);
    expect(lanes.infos()[0]!.species).toBe(7);
    lanes.frame(200, frame(1), 1);
    expect(lanes.infos().some((l) => l?.id === 200)).toBe(false);
    lanes.frame(103, frame(2, { done: true }), 1);
    lanes.frame(200, frame(1), 1.1);
    expect(lanes.infos()[3]!.id).toBe(200);
    // A silent lane (a paused or crashed worker's) is given away after a while.
    lanes.frame(300, frame(1), 10);
    expect(lanes.infos().filter((l) => l?.id === 300)).toHaveLength(1);
    lanes.clear();
    expect(lanes.infos().every((l) => l === null)).toBe(true);
  });

  it('blends between the two latest frames over the gap between them, at the lane origin', () => {
    const lanes = new PopulationLanes(BODIES);
    const out = new Float64Array(BODIES * 7);
    lanes.frame(5, frame(0), 10);
    lanes.frame(5, frame(1), 10.1);
    const [dx, dz] = LANE_OFFSETS[0]!;
    expect(lanes.posesAt(0, 10.15, out)).toBe(true);
    expect(out[0]).toBeCloseTo(0.5 + dx, 9);
    expect(out[2]).toBeCloseTo(dz, 9);
    expect(lanes.moving(0, 10.15)).toBe(true);
    lanes.posesAt(0, 11, out);
    expect(out[0]).toBeCloseTo(1 + dx, 9);
    expect(lanes.moving(0, 11)).toBe(false);
    // The next trial starts over: no blend from the last trial's end.
    lanes.frame(5, frame(0.2, { trial: 1 }), 11.1);
    lanes.posesAt(0, 11.12, out);
    expect(out[0]).toBeCloseTo(0.2 + dx, 6);
    expect(lanes.posesAt(1, 11.12, out)).toBe(false);
  });

  it('labels a lane with its genome, species and running score', () => {
    const lanes = new PopulationLanes(BODIES);
    lanes.generation(new Map([[9, 2]]));
    lanes.frame(9, frame(0, { score: null, phase: 'preparation' }), 0);
    expect(labelText(lanes.infos()[0]!)).toBe('#9 · sp 2 · preparing');
    lanes.frame(9, frame(12.345, { done: true }), 0.1);
    expect(labelText(lanes.infos()[0]!)).toBe('#9 · sp 2 · 1.23 ✓');
  });
});
