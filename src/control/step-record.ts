/**
 * What the control experiments (switching runs, the course pilot, the walking turn) record of
 * every scored step, in one place so that they count alike: the sternum's position, whether a
 * vital part touched the ground, and the leg-leg contacts fed to an interlock detector. Falls
 * are read from the vital record by findFalls. Allocated once per run; recording allocates nothing.
 */
import { LEG_COUNT } from '../core/layout/body-grid';
import { InterlockDetector } from '../sim/interlock';
import type { SpiderSim, Vec3Out } from '../sim/spider-api';
import { findFalls } from './falls';

type RecordedSpider = Pick<SpiderSim, 'sternumPosition' | 'vitalContact' | 'readLegLegContacts'>;

export class ScoredStepRecord {
  /** Position sample k (3 values each) = the sternum after k scored steps; sample 0 the start. */
  readonly position: Float64Array;
  /** Per scored step: 1 when a vital part touched the ground. */
  readonly vital: Uint8Array;
  readonly interlocks: InterlockDetector;
  private readonly legLeg = new Uint8Array(LEG_COUNT * LEG_COUNT);
  private readonly p: Vec3Out = { x: 0, y: 0, z: 0 };

  /** Room for `steps` scored steps; a leg-leg contact longer than `interlockSteps` is an interlock. */
  constructor(steps: number, interlockSteps: number) {
    this.position = new Float64Array(3 * (steps + 1));
    this.vital = new Uint8Array(steps);
    this.interlocks = new InterlockDetector(interlockSteps);
  }

  /** Position sample 0: where the scored phase begins. */
  start(spider: RecordedSpider): void {
    this.writePosition(spider, 0);
  }

  /** Scored step `k` (0-based) is done: its vital contact, its leg contacts, position sample k + 1. */
  record(spider: RecordedSpider, k: number): void {
    this.vital[k] = spider.vitalContact() ? 1 : 0;
    spider.readLegLegContacts(this.legLeg);
    this.interlocks.step(this.legLeg);
    this.writePosition(spider, k + 1);
  }

  /** Falls within scored steps [from, to), runs closer than `mergeSteps` counted as one. */
  fallCount(from: number, to: number, mergeSteps: number): number {
    return findFalls(this.vital, from, to, mergeSteps).length;
  }

  get interlockCount(): number {
    return this.interlocks.events.length;
  }

  private writePosition(spider: RecordedSpider, sample: number): void {
    spider.sternumPosition(this.p);
    this.position[3 * sample] = this.p.x;
    this.position[3 * sample + 1] = this.p.y;
    this.position[3 * sample + 2] = this.p.z;
  }
}
