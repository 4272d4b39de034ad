/**
 * Fixed-step simulation driven by wall time, independent of the frame rate.
 *
 * Each frame the caller hands in the wall seconds since the last frame. At play speed s the loop
 * owes the simulation wallDt × s simulated seconds; it pays that debt in whole control steps of
 * `controlDt` and carries the remainder to the next frame (an accumulator). The renderer only reads
 * the result, so a 30 Hz or a 144 Hz display sees the same trajectory.
 *
 * A slow machine must degrade, not spiral: at most `maxStepsPerFrame` steps run per frame, and a
 * debt that cannot be paid is dropped (the simulation then runs slower than real time, which the
 * real-time meter shows). Long pauses between frames (a hidden tab) are clamped by `maxFrameDt`.
 *
 * DOM-free and clock-free: wall time comes in as an argument, so tests drive it by hand.
 */

/** Anything advanced in fixed control steps (the sandbox session; later a replay or drive session). */
export interface Steppable {
  /** Seconds of simulated time one step() advances. */
  readonly controlDt: number;
  step(): void;
}

export interface SimLoopOptions {
  /** Upper bound on control steps per frame (default 32: 8× speed at 60 Hz control needs 8 per 60 Hz frame). */
  maxStepsPerFrame?: number;
  /** Wall seconds of a single frame beyond which the rest is ignored (default 0.1). */
  maxFrameDt?: number;
}

export const SPEED_MIN = 0.25;
export const SPEED_MAX = 8;

export class SimLoop {
  readonly maxStepsPerFrame: number;
  readonly maxFrameDt: number;
  private target: Steppable;
  private _speed = 1;
  private _playing = false;
  private accumulator = 0;
  /** Steps dropped because a frame hit maxStepsPerFrame (for diagnostics). */
  droppedSteps = 0;

  constructor(target: Steppable, options: SimLoopOptions = {}) {
    this.target = target;
    this.maxStepsPerFrame = options.maxStepsPerFrame ?? 32;
    this.maxFrameDt = options.maxFrameDt ?? 0.1;
    if (!(this.maxStepsPerFrame >= 1)) throw new Error(`maxStepsPerFrame must be >= 1, got ${this.maxStepsPerFrame}`);
    if (!(this.maxFrameDt > 0)) throw new Error(`maxFrameDt must be > 0, got ${this.maxFrameDt}`);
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
    for (let i = 0; i < owed; i++) this.target.step();
    this.accumulator = Math.max(0, this.accumulator - owed * dt);
    return owed;
  }
}
