import type { HandlerRegistry } from './job-handler';
import type { WorkerEndpoint } from './worker-endpoint';
import { serveJobs } from './worker-host';

/**
 * A "worker" in this thread: the real worker-side host on the far side of a MessageChannel, so
 * messages are structured-cloned (and transferred) exactly as they would be to a thread. For unit
 * tests of the pool and for environments without workers. It cannot interrupt a synchronous
 * evaluation; a handler that returns a never-settling promise stands in for a hang, and
 * simulateCrash() for a dying worker.
 */
/** Marks the in-band crash notice that simulateCrash queues behind the worker's last messages. */
const CRASH = '__inProcessEndpointCrash';

export class InProcessEndpoint implements WorkerEndpoint {
  private readonly channel = new MessageChannel();
  private readonly errorCallbacks: ((err: Error) => void)[] = [];
  private terminated = false;
  /** Set by simulateCrash: the "worker" is dead, whatever it still tries to send. */
  private dying = false;

  constructor(registry: HandlerRegistry) {
    const hostSide = this.channel.port2;
    serveJobs(
      {
        post: (msg, transfer) => {
          if (!this.terminated && !this.dying) hostSide.postMessage(msg, transfer);
        },
        onMessage: (cb) => {
          hostSide.onmessage = (e: MessageEvent) => cb(e.data);
        },
      },
      registry,
    );
  }

  postMessage(msg: unknown, transfer: ArrayBuffer[] = []): void {
    if (!this.terminated) this.channel.port1.postMessage(msg, transfer);
  }

  onMessage(cb: (msg: unknown) => void): void {
    this.channel.port1.onmessage = (e: MessageEvent) => {
      if (this.terminated) return;
      const data: unknown = e.data;
      if (typeof data === 'object' && data !== null && CRASH in data) this.crashNow(new Error(String(data[CRASH])));
      else cb(data);
    };
  }

  onError(cb: (err: Error) => void): void {
    this.errorCallbacks.push(cb);
  }

  /**
   * Behaves as if the worker died of `err` now: what it sent before still arrives (as from a real
   * worker), then the error callbacks fire, then nothing more is heard.
   */
  simulateCrash(err: Error = new Error('simulated crash')): void {
    if (this.terminated || this.dying) return;
    this.dying = true;
    this.channel.port2.postMessage({ [CRASH]: err.message });
  }

  private crashNow(err: Error): void {
    for (const cb of this.errorCallbacks) cb(err);
    this.terminate();
  }

  get isTerminated(): boolean {
    return this.terminated;
  }

  terminate(): void {
    if (this.terminated) return;
    this.terminated = true;
    this.channel.port1.close();
    this.channel.port2.close();
  }
}
