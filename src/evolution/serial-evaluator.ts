import {
  abortReason,
  assertUniqueIds,
  errorReason,
  type BatchEvaluator,
  type EvaluateOptions,
  type JobBase,
  type Outcome,
} from './batch-evaluator';
import type { JobHandler } from './job-handler';

/**
 * Evaluates jobs one after another in this thread: for tests, small runs, and as the reference the
 * worker pool must match. There is no time limit (a synchronous evaluation cannot be interrupted);
 * an abort takes effect between jobs.
 */
export class SerialEvaluator<Job extends JobBase, Result> implements BatchEvaluator<Job, Result> {
  private closed = false;
  private ready: Promise<void> | null = null;

  /** `setup` runs once before the first job; if it throws, evaluate rejects (as a pool would). */
  constructor(
    private readonly evaluateOne: (job: Job) => Result | Promise<Result>,
    private readonly setup?: () => void | Promise<void>,
  ) {}

  /** Runs a worker job handler in-process, with the same context a pool would send its workers. */
  static forHandler<Context, Job extends JobBase, Result>(
    handler: JobHandler<Context, Job, Result>,
    context: Context,
  ): SerialEvaluator<Job, Result> {
    return new SerialEvaluator<Job, Result>(
      (job) => handler.handle(context, job),
      () => handler.setup?.(context),
    );
  }

  async evaluate(jobs: readonly Job[], opts: EvaluateOptions<Result> = {}): Promise<Map<number, Outcome<Result>>> {
    if (this.closed) throw new Error('evaluate: the evaluator is closed');
    assertUniqueIds(jobs);
    const { signal, onProgress, onOutcome } = opts;
    const outcomes = new Map<number, Outcome<Result>>();
    this.ready ??= Promise.resolve().then(() => this.setup?.());
    await this.ready;
    onProgress?.(0, jobs.length);
    for (const job of jobs) {
      if (signal?.aborted) throw abortReason(signal);
      if (this.closed) throw new Error('evaluate: the evaluator was closed during the batch');
      let outcome: Outcome<Result>;
      try {
        outcome = { ok: true, result: await this.evaluateOne(job) };
      } catch (err) {
        outcome = { ok: false, reason: errorReason(err) };
      }
      outcomes.set(job.id, outcome);
      onOutcome?.(job.id, outcome);
      onProgress?.(outcomes.size, jobs.length);
    }
    return outcomes;
  }

  async close(): Promise<void> {
    this.closed = true;
  }
}
