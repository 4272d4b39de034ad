/**
 * Fixed-step simulation driven by wall time, independent of the frame rate.
 *
 * Each frame the caller hands in the wall seconds since the last frame. At play speed s the loop
 * owes the simulation wallDt × s simulated seconds; it pays that debt in whole control steps of
 * `controlDt` and carries the remainder to the next frame (an accumulator). The renderer only reads
 * the result, so a 30 Hz or a 144 Hz display sees the same trajectory.
 *
 * A slow machine must degrade, not spiral: at most `maxStepsPerFrame` steps run per frame, and no
 * more once the frame's steps have used their time budget (measured with an optional clock): the
 * larger of `stepBudgetMs` and `stepBudgetFraction` of the last frame interval. A debt that cannot
 * be paid is dropped (the simulation then runs slower than real time, which the real-time meter
 * shows, and the page stays responsive). Because stepping may use only a fraction f < 1 of a frame,
 * a frame takes at most render / (1 − f) or render + stepBudgetMs: it cannot spiral. The fraction
 * lets a machine whose GPU is slow (long frames, idle CPU) still keep the simulation in real time. Long pauses between frames (a hidden tab) are clamped by
 * `maxFrameDt`.
 *
 * DOM-free: wall time comes in as an argument and the budget's clock is injected, so tests drive
 * both by hand.
 */

/** Anything advanced in fixed control steps (the sandbox session; later a replay or drive session). */
export interface Steppable {
  /** Seconds of simulated time one step() advances. */
  readonly controlDt: number;
  step(): void;
}

export interface SimLoopOptions {
  /** Upper bound on control steps per frame (default 120: 8× speed for maxFrameDt at 60 Hz control). */
  maxStepsPerFrame?: number;
  /** Wall seconds of a single frame beyond which the rest is ignored (default 0.25). */
  maxFrameDt?: number;
  /** Milliseconds of stepping per frame always allowed (needs `now`; default 12). */
  stepBudgetMs?: number;
  /** Fraction of the frame interval stepping may use when that is more than stepBudgetMs (default 0.5). */
  stepBudgetFraction?: number;
  /** A millisecond clock for the budget (performance.now in the browser); none = no budget. */
  now?: () => number;
}

export const SPEED_MIN = 0.25;
export const SPEED_MAX = 8;

export class SimLoop {
  readonly maxStepsPerFrame: number;
  readonly maxFrameDt: number;
  readonly stepBudgetMs: number;
  readonly stepBudgetFraction: number;
  private readonly now: (() => number) | null;
  private target: Steppable;
  private _speed = 1;
  private _playing = false;
  private accumulator = 0;
  /** Steps dropped because a frame hit maxStepsPerFrame (for diagnostics). */
  droppedSteps = 0;

  constructor(target: Steppable, options: SimLoopOptions = {}) {
    this.target = target;
    this.maxStepsPerFrame = options.maxStepsPerFrame ?? 120;
    this.maxFrameDt = options.maxFrameDt ?? 0.25;
    this.stepBudgetMs = options.stepBudgetMs ?? 12;
    this.stepBudgetFraction = options.stepBudgetFraction ?? 0.5;
    this.now = options.now ?? null;
    if (!(this.maxStepsPerFrame >= 1)) throw new Error(`maxStepsPerFrame must be >= 1, got ${this.maxStepsPerFrame}`);
    if (!(this.maxFrameDt > 0)) throw new Error(`maxFrameDt must be > 0, got ${this.maxFrameDt}`);
    if (!(this.stepBudgetMs > 0)) throw new Error(`stepBudgetMs must be > 0, got ${this.stepBudgetMs}`);
    if (!(this.stepBudgetFraction >= 0 && this.stepBudgetFraction < 1)) {
      throw new Error(`stepBudgetFraction must be in [0, 1), got ${this.stepBudgetFraction}`);
    }
  }

  get playing(): boolean {
    return this._playing;
  }
  get speed(): number {
    return this._speed;
  }

  /** Play speed, clamped to [SPEED_MIN, SPEED_MAX]. */
  setSpeed(speed: number): void {
    if (!Number.isFinite(speed)) throw new Error(`speed must be a finite number, got ${speed}`);
    this._speed = Math.min(SPEED_MAX, Math.max(SPEED_MIN, speed));
  }

  play(): void {
    this._playing = true;
  }

  /** Stops advancing and forgets any partial step owed. */
  pause(): void {
    this._playing = false;
    this.accumulator = 0;
  }

  /** Points the loop at another session (after a reset or a mode switch); owed time is dropped. */
  setTarget(target: Steppable): void {
    this.target = target;
    this.accumulator = 0;
  }

  /** Runs exactly n control steps now, whether playing or not. Returns n. */
  stepN(n: number): number {
    if (!Number.isInteger(n) || n < 0) throw new Error(`step count must be a non-negative integer, got ${n}`);
    for (let i = 0; i < n; i++) this.target.step();
    return n;
  }

  /**
   * Called once per rendered frame with the wall seconds since the previous frame.
   * Returns the number of control steps taken.
   */
  advance(wallDt: number): number {
    if (!this._playing) return 0;
    if (!(wallDt > 0)) return 0; // first frame, clock hiccup or NaN: nothing owed
    const dt = this.target.controlDt;
    this.accumulator += Math.min(wallDt, this.maxFrameDt) * this._speed;
    // The epsilon keeps 1/60 s of wall time at 1x from rounding down to zero steps.
    let owed = Math.floor(this.accumulator / dt + 1e-9);
    if (owed > this.maxStepsPerFrame) {
      this.droppedSteps += owed - this.maxStepsPerFrame;
      owed = this.maxStepsPerFrame;
      this.accumulator = owed * dt; // drop the unpayable debt
    }
    let taken = 0;
    const start = this.now ? this.now() : 0;
    const budget = Math.max(this.stepBudgetMs, this.stepBudgetFraction * Math.min(wallDt, this.maxFrameDt) * 1000);
    while (taken < owed) {
      this.target.step();
      taken++;
      if (this.now && taken < owed && this.now() - start > budget) {
        this.droppedSteps += owed - taken;
        this.accumulator = taken * dt; // out of time: drop the rest of the debt
        break;
      }
    }
    this.accumulator = Math.max(0, this.accumulator - taken * dt);
    return taken;
  }
}
