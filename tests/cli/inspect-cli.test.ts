// `inspect` as a user runs it (in-process): the network's counts and which inputs it reads — the
// check that told why seed 2's walkers could not be straightened (docs/benchmarks.md, session 9).
// tests/fixtures/genomes/heading-blind-walker.json: that run's generation-31 champion, as written
// (docs/data/levers/d40-seed-2.partial.log.jsonl): 26.5 units in 30 s after a lead-in, yaw unread.
import { describe, expect, it } from 'vitest';
import { run } from '../../src/cli/commands/inspect';
import { MISC_SLOTS } from '../../src/core/layout/body-grid';
import { runInProcess } from '../fixtures/cli/in-process';

const ROOT = new URL('../..', import.meta.url).pathname;

const inspect = (...args: string[]) => runInProcess(run, args);

interface Report {
  connections_by_class: { input_hidden: number; input_output: number };
  links_from_input: number[];
}

describe('inspect', () => {
  it('counts the links out of every input; they add up to the input classes', async () => {
    const r = await inspect(`${ROOT}public/genomes/walk.json`, '--json');
    expect(r.status).toBe(0);
    const report = JSON.parse(r.stdout) as Report;
    expect(report.links_from_input).toHaveLength(56);
    const total = report.links_from_input.reduce((a, b) => a + b, 0);
    expect(total).toBe(report.connections_by_class.input_hidden + report.connections_by_class.input_output);
    expect(report.links_from_input[MISC_SLOTS.yaw]).toBeGreaterThan(0);
  });

  it('names the body signals a walker ignores: this one reads no yaw, so no gain can steer it', async () => {
    const file = `${ROOT}tests/fixtures/genomes/heading-blind-walker.json`;
    const json = JSON.parse((await inspect(file, '--json')).stdout) as Report;
    expect(json.links_from_input[MISC_SLOTS.yaw]).toBe(0);
    const text = await inspect(file);
    expect(text.status).toBe(0);
    const read = json.links_from_input.filter((n) => n > 0).length;
    expect(text.stdout).toContain(
      `inputs read: ${read} of 56, ${read} reaching a joint's output within 8 activations;`,
    );
    expect(text.stdout).toContain('links out of (joint outputs reached): pitch 0 (0), roll 0 (0), yaw 0 (0),');
  });

  it('tells a read input from one that reaches a joint: this walker links its yaw only into dead ends', async () => {
    // The bilateral seed-1 walker (docs/data/levers/bilateral-seed-1.walker.json): 16 links out of each
    // yaw input, all into hidden nodes with no path to a joint's output, so no gain changes its walk.
    const file = `${ROOT}tests/fixtures/genomes/bilateral-yaw-dead-end-walker.json`;
    const json = JSON.parse((await inspect(file, '--json')).stdout) as Report & {
      outputs_reached_from_input: number[];
    };
    const [yaw, mirrorYaw] = [1, 5]; // the bilateral misc row: yaw, −yaw
    expect(json.links_from_input[yaw]).toBeGreaterThan(0);
    expect([json.outputs_reached_from_input[yaw], json.outputs_reached_from_input[mirrorYaw]]).toEqual([0, 0]);
    expect(Math.max(...json.outputs_reached_from_input)).toBeGreaterThan(0); // its clock does reach the joints
    const text = (await inspect(file)).stdout;
    expect(text).toMatch(/, yaw \d+ \(0\), sin \d+ \(\d+\), /);
    expect(text).toContain('−yaw');
  });

  it('a missing file exits 1 and names it', async () => {
    const r = await inspect('no-such-genome.json');
    expect(r.status).toBe(1);
    expect(r.stderr).toMatch(/no-such-genome\.json/);
  });
});
