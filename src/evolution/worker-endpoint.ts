/**
 * The pool's view of one worker, whatever runs it: a browser Web Worker, a Node worker thread, or
 * an in-process fake. Adapters: browser-worker-endpoint.ts, node-worker-endpoint.ts,
 * in-process-endpoint.ts.
 */
export interface WorkerEndpoint {
  /** Sends a message; buffers in `transfer` move to the worker (detached here). */
  postMessage(msg: unknown, transfer?: ArrayBuffer[]): void;
  onMessage(cb: (msg: unknown) => void): void;
  /** The worker died or is unusable (uncaught error, exit, undecodable message). Not called after terminate(). */
  onError(cb: (err: Error) => void): void;
  /** Stops the worker at once, even mid-evaluation; resolves when it is gone. */
  terminate(): void | Promise<void>;
}

/** Makes a new worker; `index` counts every worker the pool has made (replacements included). */
export type WorkerFactory = (index: number) => WorkerEndpoint;
