/**
 * The population view's bookkeeping, without the DOM or three.js: up to 8 lanes, each showing one
 * streamed evaluation (its genome, species, trial, running score) with its two latest poses, blended
 * between frames as they arrive so the ghosts move smoothly whatever the frame and stream rates.
 * A new evaluation takes a free lane, else the lane of the evaluation that finished longest ago,
 * else one that has sent nothing for a while (a crashed or paused worker's); otherwise it is not
 * shown. Lanes sit in two rows of four behind the champion replay (which walks from the origin
 * along +z), so they neither hide it nor each other.
 */
import type { PoseFrame } from '../../evolution/evaluation-stream';
import { PoseBuffer, type PoseSource } from '../pose-buffer';

export const MAX_LANES = 8;
/** Lane origins (x, z): columns 7 apart (a leg span), rows 6.5 apart, behind the replay. */
export const LANE_OFFSETS: readonly (readonly [number, number])[] = Array.from({ length: MAX_LANES }, (_, i) => [
  -10.5 + 7 * (i % 4),
  -7 - 6.5 * Math.floor(i / 4),
]);
/** A lane silent this long (wall seconds) may be given to another evaluation. */
const STALE_SECONDS = 3;

/** What a lane shows, for the labels and the test hook. */
export interface LaneInfo {
  lane: number;
  id: number;
  species: number | null;
  trial: number;
  /** Simulated seconds of the trial's episode. */
  time: number;
  phase: string;
  score: number | null;
  /** The trial's episode has ended (its last frame). */
  done: boolean;
}

interface Lane {
  info: LaneInfo;
  readonly buffer: PoseBuffer;
  /** Wall seconds of the latest frame and the gap before it (what a blend spreads over). */
  arrived: number;
  gap: number;
}

export class PopulationLanes {
  private readonly lanes: (Lane | null)[] = Array.from({ length: MAX_LANES }, () => null);
  private species: ReadonlyMap<number, number> = new Map();
  private readonly incoming: { poses: Float32Array } = { poses: new Float32Array(0) };
  private readonly source: PoseSource;
  /** Bumped on every change a view must draw (a frame, a cleared lane). */
  private revision = 0;

  constructor(readonly bodyCount: number) {
    const incoming = this.incoming;
    this.source = {
      bodyCount,
      readBodyPoses(out: Float64Array): void {
        out.set(incoming.poses.subarray(0, out.length));
      },
    };
  }

  get changes(): number {
    return this.revision;
  }

  /** A new generation: no lanes, and its genomes' species for the labels. */
  generation(species: ReadonlyMap<number, number>): void {
    this.clear();
    this.species = species;
  }

  clear(): void {
    this.lanes.fill(null);
    this.revision++;
  }

  /** A frame of genome `id`'s evaluation arrived at wall time `now` (seconds). */
  frame(id: number, frame: PoseFrame, now: number): void {
    if (frame.poses.length < this.bodyCount * 7) return;
    let index = this.lanes.findIndex((l) => l?.info.id === id);
    const lane = index >= 0 ? this.lanes[index]! : null;
    this.incoming.poses = frame.poses;
    if (lane === null) {
      index = this.freeLane(now);
      if (index < 0) return;
      const fresh: Lane = {
        info: this.info(index, id, frame),
        buffer: new PoseBuffer(this.bodyCount),
        arrived: now,
        gap: 0,
      };
      fresh.buffer.reset(this.source);
      this.lanes[index] = fresh;
    } else {
      // A new trial (or a re-run from the start) is a jump, not a move to blend.
      const jump = frame.trial !== lane.info.trial || frame.time < lane.info.time;
      if (jump) lane.buffer.reset(this.source);
      else lane.buffer.capture(this.source);
      lane.gap = jump ? 0 : now - lane.arrived;
      lane.arrived = now;
      lane.info = this.info(index, id, frame);
    }
    this.revision++;
  }

  /** The lanes now (null: empty). */
  infos(): (LaneInfo | null)[] {
    return this.lanes.map((l) => (l ? { ...l.info } : null));
  }

  /** Whether lane `i` shows an evaluation. */
  occupied(i: number): boolean {
    return this.lanes[i] != null;
  }

  /**
   * Lane i's poses at wall time `now` into `out`, moved to its lane origin: between its two latest
   * frames, as far as the time since the latest is of the gap before it. False for an empty lane.
   */
  posesAt(i: number, now: number, out: Float64Array): boolean {
    const lane = this.lanes[i];
    if (!lane) return false;
    const alpha = lane.gap > 0 && !lane.info.done ? (now - lane.arrived) / lane.gap : 1;
    lane.buffer.blend(alpha, out);
    const [dx, dz] = LANE_OFFSETS[i]!;
    for (let o = 0; o + 6 < out.length; o += 7) {
      out[o] = out[o]! + dx;
      out[o + 2] = out[o + 2]! + dz;
    }
    return true;
  }

  /** Whether lane i is still moving (its blend changes with time). */
  moving(i: number, now: number): boolean {
    const lane = this.lanes[i];
    return !!lane && !lane.info.done && lane.gap > 0 && now - lane.arrived < lane.gap;
  }

  private info(lane: number, id: number, f: PoseFrame): LaneInfo {
    return {
      lane,
      id,
      species: this.species.get(id) ?? null,
      trial: f.trial,
      time: f.time,
      phase: f.phase,
      score: f.score,
      done: f.done,
    };
  }

  private freeLane(now: number): number {
    const empty = this.lanes.indexOf(null);
    if (empty >= 0) return empty;
    let best = -1;
    let bestAt = Infinity;
    for (let i = 0; i < this.lanes.length; i++) {
      const l = this.lanes[i]!;
      const reusable = l.info.done || now - l.arrived > STALE_SECONDS;
      if (reusable && l.arrived < bestAt) {
        best = i;
        bestAt = l.arrived;
      }
    }
    return best;
  }
}
