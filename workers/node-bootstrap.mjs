// Plain-JS first module of a Node worker thread: worker threads do not inherit the parent's tsx
// hooks, so register tsx here, then load the TypeScript entry passed in workerData.entry.
import { workerData } from 'node:worker_threads';
import { register } from 'tsx/esm/api';

register();
await import(workerData.entry);
