/** Worker-thread side of the determinism test: runs the workload and posts the body state back. */
import { parentPort, workerData } from 'node:worker_threads';
import { bodyStateAfter } from './determinism-run';

const state = bodyStateAfter((workerData as { steps: number }).steps);
parentPort!.postMessage(state, [state.buffer as ArrayBuffer]);
