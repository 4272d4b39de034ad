import { PROTOCOL_VERSION, fromWorkerProblem, type FromWorkerMessage } from '../protocol/messages';
import type { BatchEvaluator, EvaluateOptions, JobBase, Outcome } from './batch-evaluator';
import { OpenBatch } from './open-batch';
import type { WorkerEndpoint, WorkerFactory } from './worker-endpoint';

export interface WorkerPoolOptions<Context> {
  /** Makes one worker (see the adapters); called again to replace a crashed or hung one. */
  readonly factory: WorkerFactory;
  /** Number of workers, at least 1. The adapters' create…Pool helpers default it to the core count. */
  readonly size: number;
  /** The handler's key in the worker entry's registry. */
  readonly handler: string;
  /** Sent once to every worker in its init message (task settings and the like). */
  readonly context: Context;
  /** A job with no answer this long after its worker was ready counts as hung. Default 120 s; Infinity: none. */
  readonly timeLimitMs?: number;
  /** Re-runs of a job whose worker crashed or hung, before it fails for good. Default 2. */
  readonly maxRetries?: number;
  /** A worker not ready this long after it was made counts as failed to start. Default 60 s. */
  readonly startupTimeLimitMs?: number;
  /** This many workers in a row dying before they are ready breaks the pool. Default 3. */
  readonly maxStartupFailures?: number;
}

/**
 * Who watches a pool's jobs as they run (the page's population view). Jobs it selects are sent
 * with its `request`; their handler posts frames, which arrive here. Watching only reads the
 * evaluations: results are the same with or without a watcher.
 */
export interface PoolWatcher<Job extends JobBase> {
  /** Whether to stream this job (`index`: its place in its batch). Decide by the job, never by timing. */
  select(job: Job, index: number): boolean;
  /** The handler's stream settings (structured-cloned into each selected job's message). */
  readonly request: unknown;
  /** A frame of a watched job, as it runs (a job re-run after a crash streams again from its start). */
  onFrame(id: number, frame: unknown): void;
}

interface Task<Job extends JobBase, Result> {
  readonly batch: OpenBatch<Result>;
  readonly job: Job;
  /** The job's place in its batch (what a watcher selects by). */
  readonly index: number;
  /** Dispatches that ended with the worker crashing or hanging. */
  failures: number;
}

interface Slot<Job extends JobBase, Result> {
  readonly endpoint: WorkerEndpoint;
  ready: boolean;
  dead: boolean;
  task: Task<Job, Result> | null;
  ticket: number;
  timer: ReturnType<typeof setTimeout> | undefined;
}

/**
 * A batch evaluator over a set of workers. Jobs are handed out one at a time to whichever worker is
 * free, so the split between workers is dynamic; a job carries everything (its seed included), so
 * its result does not depend on which worker ran it. Faults:
 * - a worker that crashes (error or exit) or hangs (no answer within timeLimitMs) is terminated and
 *   replaced, and its job re-run, up to maxRetries times; then the job fails with the last reason
 *   ("crashed: …" or "timeout: …");
 * - an evaluation that throws becomes a failed outcome with its message; the worker lives on;
 * - abort (options.signal) stops the batch's running jobs (their workers are replaced) and rejects it.
 * Workers are made on demand, up to `size`, and kept between batches until close().
 */
export class WorkerPool<Job extends JobBase, Result, Context = unknown> implements BatchEvaluator<Job, Result> {
  readonly size: number;
  private readonly slots: Slot<Job, Result>[] = [];
  private readonly queue: Task<Job, Result>[] = [];
  private readonly batches = new Set<OpenBatch<Result>>();
  private readonly timeLimitMs: number;
  private readonly maxRetries: number;
  private readonly startupTimeLimitMs: number;
  private readonly maxStartupFailures: number;
  private made = 0;
  private nextTicket = 1;
  private startupFailures = 0;
  /** Why the pool cannot work any more (closed, or workers that cannot start), or null. */
  private broken: string | null = null;
  private readonly terminations = new Set<Promise<void>>();
  private watcher: PoolWatcher<Job> | null = null;

  constructor(private readonly opts: WorkerPoolOptions<Context>) {
    if (!Number.isInteger(opts.size) || opts.size < 1)
      throw new Error(`WorkerPool: size must be an integer ≥ 1, got ${opts.size}`);
    this.size = opts.size;
    this.timeLimitMs = positive('timeLimitMs', opts.timeLimitMs ?? 120_000);
    this.startupTimeLimitMs = positive('startupTimeLimitMs', opts.startupTimeLimitMs ?? 60_000);
    this.maxRetries = opts.maxRetries ?? 2;
    this.maxStartupFailures = opts.maxStartupFailures ?? 3;
    if (!Number.isInteger(this.maxRetries) || this.maxRetries < 0)
      throw new Error(`WorkerPool: maxRetries must be an integer ≥ 0, got ${this.maxRetries}`);
    if (!Number.isInteger(this.maxStartupFailures) || this.maxStartupFailures < 1) {
      throw new Error(`WorkerPool: maxStartupFailures must be an integer ≥ 1, got ${this.maxStartupFailures}`);
    }
  }

  /** Workers made so far, replacements included (for tests and diagnostics). */
  get workersMade(): number {
    return this.made;
  }

  /**
   * Streams the jobs `watcher` selects from the next dispatch on (null: none, the default). A job
   * already running keeps what it was sent with; frames arriving after watch(null) are dropped.
   */
  watch(watcher: PoolWatcher<Job> | null): void {
    this.watcher = watcher;
  }

  /** Workers alive now. */
  get liveWorkers(): number {
    return this.slots.length;
  }

  evaluate(jobs: readonly Job[], opts: EvaluateOptions<Result> = {}): Promise<Map<number, Outcome<Result>>> {
    if (this.broken !== null) return Promise.reject(new Error(`evaluate: ${this.broken}`));
    return OpenBatch.run(jobs, opts, {
      start: (batch) => {
        this.batches.add(batch);
        jobs.forEach((job, index) => this.queue.push({ batch, job, index, failures: 0 }));
        this.dispatch();
      },
      abort: (batch, reason) => this.abortBatch(batch, reason),
      settled: (batch) => this.batches.delete(batch),
    });
  }

  async close(): Promise<void> {
    if (this.broken === null) this.broken = 'the worker pool is closed';
    this.failEverything(new Error('the worker pool was closed'));
    await Promise.all([...this.terminations]);
  }

  /** Gives queued jobs to free workers, making workers up to `size`. */
  private dispatch(): void {
    while (this.queue.length > 0 && this.broken === null) {
      let slot = this.slots.find((s) => s.task === null);
      if (slot === undefined) {
        if (this.slots.length >= this.size) return;
        slot = this.spawn();
        if (slot === undefined) return;
      }
      this.assign(slot, this.queue.shift()!);
    }
  }

  private spawn(): Slot<Job, Result> | undefined {
    let endpoint: WorkerEndpoint;
    try {
      endpoint = this.opts.factory(this.made++);
    } catch (err) {
      this.breakPool(`the worker factory failed: ${err instanceof Error ? err.message : String(err)}`);
      return undefined;
    }
    const slot: Slot<Job, Result> = { endpoint, ready: false, dead: false, task: null, ticket: 0, timer: undefined };
    this.slots.push(slot);
    endpoint.onMessage((msg) => this.onMessage(slot, msg));
    endpoint.onError((err) => this.onCrash(slot, `crashed: ${err.message}`));
    if (this.startupTimeLimitMs !== Infinity) {
      slot.timer = setTimeout(
        () => this.onCrash(slot, `worker not ready within ${this.startupTimeLimitMs} ms`),
        this.startupTimeLimitMs,
      );
    }
    try {
      endpoint.postMessage({
        v: PROTOCOL_VERSION,
        type: 'init',
        handler: this.opts.handler,
        context: this.opts.context,
      });
    } catch (err) {
      this.breakPool(`the init message could not be sent: ${err instanceof Error ? err.message : String(err)}`);
      return undefined;
    }
    return slot;
  }

  private assign(slot: Slot<Job, Result>, task: Task<Job, Result>): void {
    slot.ticket = this.nextTicket++;
    const w = this.watcher;
    const stream = w?.select(task.job, task.index) ? { stream: w.request } : {};
    try {
      // Jobs are copied, never transferred: a crashed job must still be there to re-send.
      slot.endpoint.postMessage({ v: PROTOCOL_VERSION, type: 'job', ticket: slot.ticket, job: task.job, ...stream });
    } catch (err) {
      this.record(task, { ok: false, reason: `job not sendable: ${err instanceof Error ? err.message : String(err)}` });
      return;
    }
    slot.task = task;
    if (slot.ready) this.startJobTimer(slot);
  }

  /** The time limit counts from when the worker is ready, so slow worker starts are not hangs. */
  private startJobTimer(slot: Slot<Job, Result>): void {
    clearTimeout(slot.timer);
    if (this.timeLimitMs === Infinity) return;
    const ticket = slot.ticket;
    slot.timer = setTimeout(() => {
      if (slot.ticket === ticket && slot.task !== null)
        this.onCrash(slot, `timeout: no result within ${this.timeLimitMs} ms`);
    }, this.timeLimitMs);
  }

  private onMessage(slot: Slot<Job, Result>, raw: unknown): void {
    if (slot.dead) return;
    const problem = fromWorkerProblem(raw);
    if (problem !== null) {
      this.breakPool(`a worker sent a bad message: ${problem}`);
      return;
    }
    const msg = raw as FromWorkerMessage<Result>;
    switch (msg.type) {
      case 'ready':
        slot.ready = true;
        this.startupFailures = 0;
        clearTimeout(slot.timer);
        slot.timer = undefined;
        if (slot.task !== null) this.startJobTimer(slot);
        return;
      case 'init-failed':
        this.breakPool(`a worker could not start handler "${this.opts.handler}": ${msg.reason}`);
        return;
      case 'stream':
        // Only the running dispatch's frames; a frame of one given up on, or after watch(null), is dropped.
        if (slot.task !== null && msg.ticket === slot.ticket) this.watcher?.onFrame(slot.task.job.id, msg.frame);
        return;
      case 'result':
      case 'job-failed': {
        const task = slot.task;
        if (task === null || msg.ticket !== slot.ticket) return; // a late answer to a dispatch already given up on
        clearTimeout(slot.timer);
        slot.timer = undefined;
        slot.task = null;
        this.record(task, msg.type === 'result' ? { ok: true, result: msg.result } : { ok: false, reason: msg.reason });
        this.dispatch();
        return;
      }
    }
  }

  /** A worker crashed, hung, or failed to start: replace it and re-run (or fail) its job. */
  private onCrash(slot: Slot<Job, Result>, reason: string): void {
    if (slot.dead) return;
    const wasReady = slot.ready;
    const task = slot.task;
    this.retire(slot);
    if (!wasReady && ++this.startupFailures >= this.maxStartupFailures) {
      this.breakPool(`${this.startupFailures} workers in a row failed to start; last: ${reason}`);
      return;
    }
    if (task !== null && !task.batch.settled) {
      // A worker that died before it was ready never ran the job: that is not the job's fault.
      if (wasReady) task.failures++;
      if (task.failures > this.maxRetries)
        this.record(task, { ok: false, reason: `${reason} (${task.failures} attempts)` });
      else this.queue.unshift(task);
    }
    this.dispatch();
  }

  private record(task: Task<Job, Result>, outcome: Outcome<Result>): void {
    task.batch.record(task.job.id, outcome);
  }

  private abortBatch(batch: OpenBatch<Result>, reason: unknown): void {
    if (batch.settled) return;
    batch.fail(reason);
    for (let i = this.queue.length - 1; i >= 0; i--) if (this.queue[i]!.batch === batch) this.queue.splice(i, 1);
    for (const slot of [...this.slots]) if (slot.task?.batch === batch) this.retire(slot);
    this.dispatch();
  }

  /** Terminates a worker and forgets it; a replacement is made when a job needs one. */
  private retire(slot: Slot<Job, Result>): void {
    slot.dead = true;
    clearTimeout(slot.timer);
    slot.task = null;
    const i = this.slots.indexOf(slot);
    if (i >= 0) this.slots.splice(i, 1);
    try {
      const gone: Promise<void> = Promise.resolve(slot.endpoint.terminate()).catch(() => undefined);
      this.terminations.add(gone);
      void gone.then(() => this.terminations.delete(gone));
    } catch {
      // already gone
    }
  }

  private breakPool(reason: string): void {
    if (this.broken === null) this.broken = reason;
    this.failEverything(new Error(reason));
  }

  private failEverything(err: Error): void {
    this.queue.length = 0;
    for (const slot of [...this.slots]) this.retire(slot);
    for (const batch of [...this.batches]) batch.fail(err);
  }
}

/** A time limit in ms: > 0 and either Infinity (none) or small enough for setTimeout. */
function positive(name: string, value: number): number {
  if (!(value > 0) || (value !== Infinity && value > 2_147_483_647)) {
    throw new Error(`WorkerPool: ${name} must be > 0 and ≤ 2^31−1 ms (or Infinity), got ${value}`);
  }
  return value;
}
