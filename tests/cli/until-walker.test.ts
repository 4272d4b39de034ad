// `cli train --until walker`: the walk bar judged on each generation's champion, the run stopped at
// the first that passes. A tiny run cannot walk, so the stopping case lowers the bar through the
// test-only flag --test-only-walker-bar (the distances; vital contact still fails) on settings
// whose spiders barely move (substrate weights ≤ 0.01 around the rest pose: no fall).
import { spawnSync } from 'node:child_process';
import { mkdtempSync, readFileSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { beforeAll, describe, expect, it } from 'vitest';
import { parseGenomeFile } from '../../src/evolution/genome-files';
import { cliCommand } from '../fixtures/cli/cli-command';

const SLOW = 600_000; // a limit for a loaded machine, not a timed assertion
let dir = '';

function cli(...args: string[]): { status: number | null; stdout: string; stderr: string } {
  const c = cliCommand(args);
  const r = spawnSync(c.file, c.args, { cwd: dir, encoding: 'utf8', timeout: SLOW });
  return { status: r.status, stdout: r.stdout, stderr: r.stderr };
}
const LOW_BAR = JSON.stringify({ distance15: -1000, ratio: -1000, sidewaysFraction: 1000, seconds: 15 });
const RUN = ['--task', 'walk', '--settings', 'still.json', '--population', '4', '--seed', '5', '--workers', '0'];
const lines = (file: string) =>
  readFileSync(join(dir, file), 'utf8')
    .trim()
    .split('\n')
    .map((l) => JSON.parse(l));

beforeAll(() => {
  dir = mkdtempSync(join(tmpdir(), 'spider-until-'));
  writeFileSync(
    join(dir, 'still.json'),
    JSON.stringify({
      task: { seconds: 0.2, preparationSeconds: 0.2 },
      substrate: { maxWeight: 0.01 },
      controller: { outputOrigin: 'rest-pose' },
    }),
  );
});

describe('train --until walker', () => {
  it(
    'stops at the first champion that passes (a lowered bar), writes it as FILE, logs the bar; the run is unchanged',
    () => {
      const r = cli(
        'train',
        ...RUN,
        '--generations',
        '4',
        '--until',
        'walker',
        '--test-only-walker-bar',
        LOW_BAR,
        '--json',
        '--out',
        'w.json',
      );
      expect(r.stderr).toMatch(/walk bar, generation 0's champion: passes the walk bar/);
      expect(r.stderr).toMatch(
        /walker: generation 0's champion passes the walk bar .* after 1 generations, 4 evaluations/,
      );
      expect(r.status).toBe(0);
      const summary = JSON.parse(r.stdout.trim());
      expect(summary).toMatchObject({
        passed: true,
        generation: 0,
        generations: 1,
        evaluations: 4,
        distance_60s: expect.any(Number),
      });
      const log = lines('w.log.jsonl');
      expect(log).toHaveLength(1);
      expect(log[0].walkerBar).toMatchObject({ passed: true, replayed_s: expect.closeTo(15, 9), failures: [] });
      // FILE is the generation champion: its genome is the log's best genome, its fitness the best.
      const walker = parseGenomeFile(readFileSync(join(dir, 'w.json'), 'utf8'));
      expect(walker.genome.id).toBe(log[0].bestGenomeId);
      expect(walker.provenance.fitness).toBe(log[0].best);
      // Without --until, one generation gives the same checkpoint byte for byte: the bar drew nothing.
      const plain = cli('train', ...RUN, '--generations', '1', '--out', 'p.json');
      expect(plain.status).toBe(0);
      expect(readFileSync(join(dir, 'p.checkpoint.json'), 'utf8')).toBe(
        readFileSync(join(dir, 'w.checkpoint.json'), 'utf8'),
      );
      // Resumed with its champion passing, the run is done before it evaluates anything.
      const again = cli(
        'train',
        '--resume',
        'w.checkpoint.json',
        '--generations',
        '4',
        '--until',
        'walker',
        '--test-only-walker-bar',
        LOW_BAR,
        '--json',
        '--out',
        'w.json',
      );
      expect(again.stderr).toMatch(/the champion so far \(generation 0\): passes the walk bar/);
      expect(again.status).toBe(0);
      expect(JSON.parse(again.stdout.trim())).toMatchObject({
        passed: true,
        generation: 0,
        generations: 1,
        evaluations: 0,
      });
    },
    SLOW,
  );

  it(
    'with the real bar a still spider fails at 15 s; the cap ends the run with exit code 3',
    () => {
      const r = cli('train', ...RUN, '--generations', '1', '--until', 'walker', '--json', '--out', 'n.json');
      expect(r.stderr).toMatch(
        /walk bar, generation 0's champion: 15 s -?\d+\.\d\d, 60 s –, sideways \d+\.\d\d: -?\d+\.\d\d units at 15 s \(bar 7\)/,
      );
      expect(r.stderr).toMatch(/no walker in 1 generations/);
      expect(r.status).toBe(3);
      const summary = JSON.parse(r.stdout.trim());
      expect(summary).toMatchObject({ passed: false, generation: null, generations: 1, distance_60s: null });
      expect(lines('n.log.jsonl')[0].walkerBar.replayed_s).toBeCloseTo(15, 9);
    },
    SLOW,
  );

  it.each([
    [['--until', 'runner'], /--until: expected 'walker', got 'runner'/],
    [['--test-only-walker-bar', '{}'], /--test-only-walker-bar goes with --until walker/],
    [['--until', 'walker', '--test-only-walker-bar', '{"seconds":5}'], /--test-only-walker-bar: seconds: .*15/],
  ])(
    'refuses %j before any work',
    (extra, message) => {
      const r = cli('train', ...RUN, '--generations', '1', '--out', 'bad.json', ...extra);
      expect(r.status).toBe(2);
      expect(r.stderr).toMatch(message);
    },
    SLOW,
  );

  it(
    'refuses a stand run',
    () => {
      const r = cli(
        'train',
        '--task',
        'stand',
        '--population',
        '4',
        '--generations',
        '1',
        '--until',
        'walker',
        '--out',
        's.json',
      );
      expect(r.status).toBe(2);
      expect(r.stderr).toMatch(/--until walker: the run is a 'stand' run, not 'walk'/);
    },
    SLOW,
  );
});
