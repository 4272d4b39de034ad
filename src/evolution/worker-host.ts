import {
  PROTOCOL_VERSION,
  toWorkerProblem,
  type FromWorkerMessage,
  type InitMessage,
  type JobMessage,
  type ToWorkerMessage,
} from '../protocol/messages';
import { errorReason } from './batch-evaluator';
import type { AnyJobHandler, HandlerRegistry, JobStream } from './job-handler';

/** The worker side of a channel: how the host answers and hears the pool. */
export interface HostPort {
  post(msg: FromWorkerMessage, transfer: ArrayBuffer[]): void;
  onMessage(cb: (msg: unknown) => void): void;
}

interface Hosted {
  readonly handler: AnyJobHandler;
  readonly context: unknown;
}

/**
 * Serves jobs on `port` with a handler from `registry`: the whole worker-side protocol, shared by
 * the browser and Node entries and the in-process fake. Jobs run one at a time, in arrival order.
 */
export function serveJobs(port: HostPort, registry: HandlerRegistry): void {
  let hosted: Promise<Hosted> | null = null;
  let queue: Promise<void> = Promise.resolve();

  const post = (msg: FromWorkerMessage, transfer: ArrayBuffer[] = []): void => {
    try {
      port.post(msg, transfer);
    } catch (err) {
      // Typically a DataCloneError: the result cannot cross the boundary. Report it as the job's failure.
      if (msg.type !== 'result') throw err;
      port.post(
        {
          v: PROTOCOL_VERSION,
          type: 'job-failed',
          ticket: msg.ticket,
          reason: `result not sendable: ${errorReason(err)}`,
        },
        [],
      );
    }
  };

  port.onMessage((raw) => {
    const problem = toWorkerProblem(raw);
    if (problem !== null) {
      // Without a version match there is no ticket to trust; the pool treats this as a failed start.
      post({ v: PROTOCOL_VERSION, type: 'init-failed', reason: `worker got a bad message: ${problem}` });
      return;
    }
    const msg = raw as ToWorkerMessage;
    if (msg.type === 'init') {
      if (hosted !== null) {
        post({ v: PROTOCOL_VERSION, type: 'init-failed', reason: 'worker got a second init message' });
        return;
      }
      hosted = start(msg, registry);
      hosted.then(
        () => post({ v: PROTOCOL_VERSION, type: 'ready' }),
        (err: unknown) => post({ v: PROTOCOL_VERSION, type: 'init-failed', reason: errorReason(err) }),
      );
      return;
    }
    if (hosted === null) {
      post({ v: PROTOCOL_VERSION, type: 'init-failed', reason: 'worker got a job before its init message' });
      return;
    }
    const ready = hosted;
    queue = queue.then(() =>
      ready.then(
        (h) => runJob(h, msg),
        () => undefined,
      ),
    );
  });

  async function runJob(h: Hosted, msg: JobMessage): Promise<void> {
    let result: unknown;
    const stream: JobStream | undefined =
      msg.stream === undefined
        ? undefined
        : {
            request: msg.stream,
            post: (frame) => post({ v: PROTOCOL_VERSION, type: 'stream', ticket: msg.ticket, frame }),
          };
    try {
      result = await h.handler.handle(h.context, msg.job, stream);
    } catch (err) {
      post({ v: PROTOCOL_VERSION, type: 'job-failed', ticket: msg.ticket, reason: errorReason(err) });
      return;
    }
    let transfer: ArrayBuffer[] = [];
    try {
      transfer = h.handler.transferables?.(result) ?? [];
    } catch {
      transfer = []; // copying is always correct, only slower
    }
    post({ v: PROTOCOL_VERSION, type: 'result', ticket: msg.ticket, result }, transfer);
  }
}

async function start(msg: InitMessage, registry: HandlerRegistry): Promise<Hosted> {
  const load = Object.hasOwn(registry, msg.handler) ? registry[msg.handler] : undefined;
  if (load === undefined) {
    const known = Object.keys(registry).join(', ') || '(none)';
    throw new Error(`unknown job handler "${msg.handler}"; this worker knows: ${known}`);
  }
  const handler = await load();
  if (typeof handler?.handle !== 'function') throw new Error(`job handler "${msg.handler}" does not export handle()`);
  await handler.setup?.(msg.context);
  return { handler, context: msg.context };
}
