import { describe, expect, it } from 'vitest';
import { PROTOCOL_VERSION, fromWorkerProblem, toWorkerProblem } from '../../src/protocol/messages';

describe('protocol messages', () => {
  it('accepts well-formed messages in each direction', () => {
    expect(toWorkerProblem({ v: PROTOCOL_VERSION, type: 'init', handler: 'probe', context: {} })).toBeNull();
    expect(toWorkerProblem({ v: PROTOCOL_VERSION, type: 'job', ticket: 3, job: { id: 1 } })).toBeNull();
    expect(fromWorkerProblem({ v: PROTOCOL_VERSION, type: 'ready' })).toBeNull();
    expect(fromWorkerProblem({ v: PROTOCOL_VERSION, type: 'result', ticket: 3, result: 1 })).toBeNull();
    expect(fromWorkerProblem({ v: PROTOCOL_VERSION, type: 'job-failed', ticket: 3, reason: 'x' })).toBeNull();
    expect(fromWorkerProblem({ v: PROTOCOL_VERSION, type: 'init-failed', reason: 'x' })).toBeNull();
  });

  it('names what is wrong with a bad message', () => {
    expect(fromWorkerProblem(null)).toMatch(/null/);
    expect(fromWorkerProblem('ready')).toMatch(/string/);
    expect(fromWorkerProblem({ v: PROTOCOL_VERSION + 1, type: 'ready' })).toMatch(/protocol version/);
    expect(fromWorkerProblem({ v: PROTOCOL_VERSION, type: 'job' })).toMatch(/message.type "job"/);
    expect(toWorkerProblem({ v: PROTOCOL_VERSION, type: 'result', ticket: 1 })).toMatch(/message.type "result"/);
    expect(fromWorkerProblem({ v: PROTOCOL_VERSION, type: 'result', ticket: 1.5 })).toMatch(/ticket/);
    expect(fromWorkerProblem({ v: PROTOCOL_VERSION, type: 'job-failed', ticket: 1 })).toMatch(/reason/);
    expect(toWorkerProblem({ v: PROTOCOL_VERSION, type: 'init', context: {} })).toMatch(/handler/);
  });
});
