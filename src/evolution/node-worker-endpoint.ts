/**
 * Node adapter: worker_threads behind the WorkerEndpoint interface, and the Node pool helper.
 *
 * Loading TypeScript in a worker thread (checked on Node 20.20 with tsx 4.23, under `tsx` and under
 * vitest): a worker does NOT inherit the parent's tsx hooks — `new Worker('x.ts')` fails with
 * "Unknown file extension .ts" even from a `tsx` parent and even with execArgv ['--import', 'tsx'].
 * What works everywhere is a tiny plain-JS bootstrap (workers/node-bootstrap.mjs) that calls tsx's
 * `register()` and then imports the .ts entry named in workerData. A .js/.mjs entry is loaded directly.
 * Cost: tsx's register() starts its own loader-hooks thread, so a worker takes ~0.3 s to become
 * ready (measured here under load); workers are therefore kept for the whole run, not per batch.
 */
import { availableParallelism } from 'node:os';
import { Worker, type ResourceLimits } from 'node:worker_threads';
import type { JobBase } from './batch-evaluator';
import type { WorkerEndpoint, WorkerFactory } from './worker-endpoint';
import { WorkerPool, type WorkerPoolOptions } from './worker-pool';

/** The generic Node worker entry (hosts the handlers in workers/registry.ts). */
export const NODE_WORKER_ENTRY = new URL('../../workers/node-worker.ts', import.meta.url);
const TS_BOOTSTRAP = new URL('../../workers/node-bootstrap.mjs', import.meta.url);

export interface NodeWorkerOptions {
  /** The worker entry module (default NODE_WORKER_ENTRY); a .ts entry goes through the tsx bootstrap. */
  readonly entry?: URL;
  readonly resourceLimits?: ResourceLimits;
  /** Node flags for the worker (default none: the parent's tsx/vitest loader flags do not carry over). */
  readonly execArgv?: string[];
}

export class NodeWorkerEndpoint implements WorkerEndpoint {
  readonly worker: Worker;
  private readonly errorCallbacks: ((err: Error) => void)[] = [];
  private terminating = false;
  private failed = false;

  constructor(opts: NodeWorkerOptions = {}) {
    const entry = opts.entry ?? NODE_WORKER_ENTRY;
    const viaTsx = entry.pathname.endsWith('.ts');
    this.worker = new Worker(viaTsx ? TS_BOOTSTRAP : entry, {
      workerData: viaTsx ? { entry: entry.href } : undefined,
      execArgv: opts.execArgv ?? [],
      resourceLimits: opts.resourceLimits,
    });
    this.worker.on('error', (err) => this.fail(err));
    this.worker.on('messageerror', (err) => this.fail(err));
    this.worker.on('exit', (code) => this.fail(new Error(`worker exited with code ${code}`)));
  }

  postMessage(msg: unknown, transfer: ArrayBuffer[] = []): void {
    this.worker.postMessage(msg, transfer);
  }

  onMessage(cb: (msg: unknown) => void): void {
    this.worker.on('message', cb);
  }

  onError(cb: (err: Error) => void): void {
    this.errorCallbacks.push(cb);
  }

  async terminate(): Promise<void> {
    this.terminating = true;
    await this.worker.terminate();
  }

  private fail(err: Error): void {
    if (this.terminating || this.failed) return;
    this.failed = true;
    for (const cb of this.errorCallbacks) cb(err);
  }
}

export function nodeWorkerFactory(opts: NodeWorkerOptions = {}): WorkerFactory {
  return () => new NodeWorkerEndpoint(opts);
}

/** One worker per core the process may use (os.availableParallelism), at least 1. */
export function defaultNodePoolSize(): number {
  return Math.max(1, availableParallelism());
}

export type NodeWorkerPoolOptions<Context> = Omit<WorkerPoolOptions<Context>, 'factory' | 'size'> &
  NodeWorkerOptions & { readonly size?: number };

/** A WorkerPool over Node worker threads; size defaults to defaultNodePoolSize(). */
export function createNodeWorkerPool<Job extends JobBase, Result, Context = unknown>(
  opts: NodeWorkerPoolOptions<Context>,
): WorkerPool<Job, Result, Context> {
  const { entry, resourceLimits, execArgv, size, ...rest } = opts;
  return new WorkerPool<Job, Result, Context>({
    ...rest,
    size: size ?? defaultNodePoolSize(),
    factory: nodeWorkerFactory({ entry, resourceLimits, execArgv }),
  });
}
