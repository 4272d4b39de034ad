// `train --queue` and `worker` as a user runs them, with a real Redis: a trainer killed mid-run and
// resumed with --resume ends with the champion file of the same run on the local pool, byte for
// byte; the dead trainer's queue is removed by the worker; an unreachable Redis or a conflicting
// option stops before any work with a clear message.
import { type ChildProcess, spawn, spawnSync } from 'node:child_process';
import { existsSync, mkdtempSync, readFileSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { Redis } from 'ioredis';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { cliCommand } from '../fixtures/cli/cli-command';
import { WorkerProcess } from '../fixtures/redis/queue-worker-process';
import { RedisServer } from '../fixtures/redis/redis-server';
// Short locks and heartbeats, so that a dead trainer's run expires within seconds.
const TIMING = JSON.stringify({ lockMs: 3000, stalledIntervalMs: 500, heartbeatMs: 500, aliveTtlMs: 2000 });
const RUN = ['--task', 'stand', '--population', '8', '--generations', '3', '--settings', 'tiny.json'];

let dir = '';
let redis: RedisServer;
let worker: WorkerProcess;

/** The CLI with the command itself as the child (a signal reaches it). */
function start(...args: string[]): ChildProcess {
  const c = cliCommand(args);
  return spawn(c.file, c.args, {
    cwd: dir,
    env: { ...process.env, SPIDER_QUEUE_TIMING: TIMING },
    stdio: ['ignore', 'pipe', 'pipe'],
  });
}

function cli(...args: string[]): { status: number | null; stderr: string } {
  const c = cliCommand(args);
  const r = spawnSync(c.file, c.args, {
    cwd: dir,
    encoding: 'utf8',
    timeout: 120_000,
    env: { ...process.env, SPIDER_QUEUE_TIMING: TIMING },
  });
  return { status: r.status, stderr: r.stderr };
}

beforeAll(async () => {
  dir = mkdtempSync(join(tmpdir(), 'spider-queue-cli-'));
  writeFileSync(join(dir, 'tiny.json'), JSON.stringify({ task: { seconds: 0.05, preparationSeconds: 0.05 } }));
  redis = await RedisServer.start();
  worker = await WorkerProcess.start(redis.url, 'W', 1);
});

afterAll(async () => {
  await worker?.stop();
  await redis?.dispose();
});

describe('train --queue and worker', () => {
  it('a trainer killed mid-run goes on with --resume; the champion file equals the local run byte for byte', async () => {
    const trainer = start('train', ...RUN, '--queue', redis.url, '--out', 'q.json');
    let stderr = '';
    trainer.stderr?.on('data', (c: Buffer) => (stderr += c.toString()));
    const exited = new Promise<number | null>((resolve) => trainer.once('exit', (code) => resolve(code)));
    // Killed once the first generation is saved: it dies in the middle of the second.
    while (!existsSync(join(dir, 'q.checkpoint.json'))) {
      if (trainer.exitCode !== null) throw new Error(`the trainer exited early:\n${stderr}`);
      await new Promise((r) => setTimeout(r, 50));
    }
    trainer.kill('SIGKILL');
    expect(await exited).toBeNull();
    const deadRun = /queue (run-\S+) on/.exec(stderr)?.[1]?.slice('run-'.length);
    expect(deadRun).toBeDefined();

    const resumed = cli(
      'train',
      '--resume',
      'q.checkpoint.json',
      '--generations',
      '3',
      '--queue',
      redis.url,
      '--out',
      'q.json',
    );
    expect(resumed.stderr).toMatch(/done: 3 generations/);
    expect(resumed.status).toBe(0);
    const local = cli('train', ...RUN, '--workers', '1', '--out', 'l.json');
    expect(local.status).toBe(0);
    expect(readFileSync(join(dir, 'q.json'), 'utf8')).toBe(readFileSync(join(dir, 'l.json'), 'utf8'));
    expect(readFileSync(join(dir, 'q.log.jsonl'), 'utf8').trim().split('\n')).toHaveLength(3);

    // The dead trainer's queue and keys are removed by the worker; the finished run removed its own.
    const resumedRun = /queue run-(\S+) on/.exec(resumed.stderr)?.[1];
    await worker.waitFor(new RegExp(`run ${deadRun}: its trainer is gone`));
    await worker.waitFor(new RegExp(`run ${resumedRun}: ended`));
    const client = new Redis(redis.url);
    try {
      expect(await client.keys('*')).toEqual([]);
    } finally {
      client.disconnect();
    }
  });

  it('stops before any work when Redis cannot be reached, or with --workers', () => {
    const closed = `redis://127.0.0.1:${redis.port + 1}`;
    const train = cli('train', ...RUN, '--queue', closed, '--out', 'x.json');
    expect(train.status).toBe(1);
    expect(train.stderr).toMatch(new RegExp(`Redis at ${closed}/0 cannot be reached: .*ECONNREFUSED`));
    expect(existsSync(join(dir, 'x.json'))).toBe(false);
    const both = cli('train', ...RUN, '--queue', redis.url, '--workers', '2', '--out', 'x.json');
    expect(both.status).toBe(2);
    expect(both.stderr).toMatch(/--queue and --workers are alternatives/);
    const w = cli('worker', '--queue', 'http://127.0.0.1:1');
    expect(w.status).toBe(1);
    expect(w.stderr).toMatch(/expected a redis:\/\/ or rediss:\/\/ URL/);
  });
});
