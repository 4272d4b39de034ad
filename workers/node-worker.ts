// Node worker-thread entry: hosts the registered job handlers. Made by NodeWorkerEndpoint
// (src/evolution/node-worker-endpoint.ts) through workers/node-bootstrap.mjs.
import { serveParentPort } from './node-serve';
import { jobHandlers } from './registry';

serveParentPort(jobHandlers);
