/**
 * Live frames of an evaluation for the page's population view: every `everySteps` control steps
 * of each trial's episode, the body poses, the phase and the task's score so far, sent through the
 * worker protocol's stream messages (JobStream). The cadence is counted in simulated steps, never
 * read from a clock, and a frame only reads the episode, so a watched evaluation returns exactly
 * what an unwatched one does (tests/evolution/evaluation-stream.test.ts).
 * DOM-free.
 */
import type { Episode, EpisodePhase, EpisodeResult } from '../sim/episode';
import type { JobStream } from './job-handler';

/** What the watcher asks of each watched job (the JobMessage's `stream` field). */
export interface StreamRequest {
  /** Control steps between frames (at 60 steps per simulated second, 6 is 10 frames per simulated second). */
  everySteps: number;
}

export const DEFAULT_STREAM_REQUEST: StreamRequest = { everySteps: 6 };

/** One frame of a watched evaluation. */
export interface PoseFrame {
  /** The trial (episode) of the evaluation, from 0. */
  trial: number;
  /** Simulated seconds since this trial's episode began (preparation included). */
  time: number;
  phase: EpisodePhase;
  /** The task's fitness so far (the trial's final fitness in its last frame); null before scoring began. */
  score: number | null;
  /** The trial's last frame. */
  done: boolean;
  /** 7 values per body (px, py, pz, qx, qy, qz, qw), in the spider's body order. */
  poses: Float32Array;
}

/** The request as sent, checked (a worker must not loop forever on a bad one). */
export function parseStreamRequest(raw: unknown): StreamRequest {
  const every = (raw as Partial<StreamRequest> | null)?.everySteps;
  if (typeof every !== 'number' || !Number.isInteger(every) || every < 1)
    throw new Error(`stream request: everySteps must be an integer ≥ 1, got ${JSON.stringify(every)}`);
  return { everySteps: every };
}

/** Sends one watched job's frames; its arrays are made once per job and reused for every frame. */
export class EpisodeStreamer {
  private readonly every: number;
  private poses64 = new Float64Array(0);
  private poses32 = new Float32Array(0);

  constructor(private readonly stream: JobStream) {
    this.every = parseStreamRequest(stream.request).everySteps;
  }

  /** Runs the episode to its end as Episode.run() does, sending a frame every `everySteps` steps and at the end. */
  run(episode: Episode, trial: number): EpisodeResult {
    let steps = 0;
    let more = true;
    while (more) {
      more = episode.step();
      steps++;
      if (more && steps % this.every === 0) this.send(episode, trial, steps, this.scoreNow(episode), false);
    }
    const result = episode.result();
    this.send(episode, trial, steps, result.fitness, true);
    return result;
  }

  private scoreNow(episode: Episode): number | null {
    return episode.phase === 'scored' ? episode.task.fitness() : null;
  }

  private send(episode: Episode, trial: number, steps: number, score: number | null, done: boolean): void {
    const spider = episode.spider;
    const n = spider.bodyCount * 7;
    if (this.poses64.length !== n) {
      this.poses64 = new Float64Array(n);
      this.poses32 = new Float32Array(n);
    }
    spider.readBodyPoses(this.poses64);
    this.poses32.set(this.poses64);
    const frame: PoseFrame = {
      trial,
      time: steps * episode.dt,
      phase: episode.phase,
      score,
      done,
      poses: this.poses32,
    };
    this.stream.post(frame); // structured-cloned: poses32 is free again at once
  }
}
