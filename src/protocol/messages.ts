/**
 * The messages between the main thread (the worker pool) and an evaluation worker.
 *
 * One conversation per worker:
 *   pool → worker   init  (once: which job handler to host, and the shared context, e.g. task settings)
 *   worker → pool   ready (the handler is loaded and set up)   or   init-failed (reason)
 *   pool → worker   job   (one at a time; `ticket` numbers each dispatch; `stream` asks for live frames)
 *   worker → pool   stream (zero or more, only for a job that asked: what the evaluation looks like now)
 *   worker → pool   result | job-failed (the evaluation threw; the worker lives on)
 * Every message carries the protocol version so a stale worker bundle is caught, not misread.
 * DOM-free and Node-free: compiled by tsconfig.core.json.
 */

export const PROTOCOL_VERSION = 1;
export type ProtocolVersion = typeof PROTOCOL_VERSION;

export interface InitMessage<Context = unknown> {
  readonly v: ProtocolVersion;
  readonly type: 'init';
  /** The key of the job handler in the worker's handler registry. */
  readonly handler: string;
  readonly context: Context;
}

export interface JobMessage<Job = unknown> {
  readonly v: ProtocolVersion;
  readonly type: 'job';
  /** Unique per dispatch (a re-run gets a new ticket), so a late answer cannot be misfiled. */
  readonly ticket: number;
  readonly job: Job;
  /**
   * Present only when the pool's caller watches this job (the page's population view): the
   * handler's stream settings (e.g. how many steps between frames). Streaming only reads the
   * evaluation; its result is the same with or without it.
   */
  readonly stream?: unknown;
}

export type ToWorkerMessage<Context = unknown, Job = unknown> = InitMessage<Context> | JobMessage<Job>;

export interface ReadyMessage {
  readonly v: ProtocolVersion;
  readonly type: 'ready';
}

export interface InitFailedMessage {
  readonly v: ProtocolVersion;
  readonly type: 'init-failed';
  readonly reason: string;
}

export interface ResultMessage<Result = unknown> {
  readonly v: ProtocolVersion;
  readonly type: 'result';
  readonly ticket: number;
  readonly result: Result;
}

/** A live frame of a watched job (see JobMessage.stream); the pool hands it to its watcher. */
export interface StreamMessage<Frame = unknown> {
  readonly v: ProtocolVersion;
  readonly type: 'stream';
  readonly ticket: number;
  readonly frame: Frame;
}

export interface JobFailedMessage {
  readonly v: ProtocolVersion;
  readonly type: 'job-failed';
  readonly ticket: number;
  readonly reason: string;
}

export type FromWorkerMessage<Result = unknown> =
  | ReadyMessage
  | InitFailedMessage
  | ResultMessage<Result>
  | StreamMessage
  | JobFailedMessage;

const FROM_WORKER_TYPES: ReadonlySet<string> = new Set(['ready', 'init-failed', 'result', 'stream', 'job-failed']);
const TO_WORKER_TYPES: ReadonlySet<string> = new Set(['init', 'job']);

/** Why `msg` is not a well-formed message from a worker, or null if it is one. */
export function fromWorkerProblem(msg: unknown): string | null {
  return envelopeProblem(msg, FROM_WORKER_TYPES);
}

/** Why `msg` is not a well-formed message to a worker, or null if it is one. */
export function toWorkerProblem(msg: unknown): string | null {
  return envelopeProblem(msg, TO_WORKER_TYPES);
}

function envelopeProblem(msg: unknown, types: ReadonlySet<string>): string | null {
  if (typeof msg !== 'object' || msg === null) return `message is ${msg === null ? 'null' : typeof msg}, not an object`;
  const m = msg as Record<string, unknown>;
  if (m.v !== PROTOCOL_VERSION) return `message.v is ${String(m.v)}, expected protocol version ${PROTOCOL_VERSION}`;
  if (typeof m.type !== 'string' || !types.has(m.type))
    return `message.type ${JSON.stringify(m.type)} is not one of ${[...types].join(', ')}`;
  if (
    (m.type === 'job' || m.type === 'result' || m.type === 'stream' || m.type === 'job-failed') &&
    !Number.isInteger(m.ticket)
  ) {
    return `message.ticket must be an integer in a ${m.type} message`;
  }
  if ((m.type === 'init-failed' || m.type === 'job-failed') && typeof m.reason !== 'string') {
    return `message.reason must be a string in a ${m.type} message`;
  }
  if (m.type === 'init' && typeof m.handler !== 'string') return 'message.handler must be a string in an init message';
  return null;
}
