/**
 * What a worker hosts: a module (or object) with `handle(context, job) → result`. The same handler
 * runs in a Web Worker, a Node worker thread, or in-process (SerialEvaluator), so there is one
 * evaluation code path. `context` is sent once per worker (task settings and the like) and is the
 * same object for every job on that worker: cache anything derived from it (a WeakMap keyed by it,
 * or `setup`).
 */
export interface JobHandler<Context, Job, Result> {
  /** Optional one-time preparation when a worker starts; a throw makes the pool fail fast. */
  setup?(context: Context): void | Promise<void>;
  /**
   * Evaluates one job. A throw becomes a failed outcome with its message; the worker lives on.
   * `stream` is there only when the pool's caller watches this job: post frames to it as the job
   * goes (reading, never changing, the evaluation).
   */
  handle(context: Context, job: Job, stream?: JobStream): Result | Promise<Result>;
  /** Buffers of the result to transfer instead of copy (they are detached in the worker). */
  transferables?(result: Result): ArrayBuffer[];
}

/** A watched job's way back to the pool: the request the job came with, and a frame sender. */
export interface JobStream {
  /** The job message's `stream` settings, as the pool's watcher sent them. */
  readonly request: unknown;
  /** Sends a frame now (structured-cloned: the caller may reuse its arrays after the call). */
  post(frame: unknown): void;
}

// `any` so a registry can hold handlers of unrelated types; the pool's type parameters carry them.
// eslint-disable-next-line @typescript-eslint/no-explicit-any
// biome-ignore lint/suspicious/noExplicitAny: a registry holds handlers of every job type
export type AnyJobHandler = JobHandler<any, any, any>;

/**
 * The handlers a worker entry can host, by key. A loader (a dynamic import) keeps a worker from
 * loading every handler's code; Vite splits each into its own chunk.
 */
export type HandlerRegistry = Readonly<Record<string, () => AnyJobHandler | Promise<AnyJobHandler>>>;
