// `experiment` as a user runs it: bad arguments stop before any work with a clear message and
// exit 2; a tiny responsiveness run prints one JSON line with the response times.
import { spawnSync } from 'node:child_process';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { run } from '../../src/cli/commands/experiment';
import { runInProcess } from '../fixtures/cli/in-process';

const ROOT = new URL('../..', import.meta.url).pathname;
const TSX = join(ROOT, 'node_modules/.bin/tsx');
const MAIN = join(ROOT, 'src/cli/main.ts');

/** The command in-process (no tsx start-up): its exit code and what it wrote. */
const inProcess = (args: string[]) => runInProcess(run, args);

function cli(...args: string[]): { status: number | null; stdout: string; stderr: string } {
  const r = spawnSync(TSX, [MAIN, 'experiment', ...args], { cwd: ROOT, encoding: 'utf8', timeout: 120_000 });
  return { status: r.status, stdout: r.stdout, stderr: r.stderr };
}

describe('experiment CLI', () => {
  it.each([
    [
      ['fly', '--stand', 'rest-pose', '--walk', 'sine-gait'],
      /expected one experiment: responsiveness, robustness, course or turn/,
    ],
    [['responsiveness', '--walk', 'sine-gait'], /--stand FILE is required/],
    [['responsiveness', '--stand', 'rest-pose', '--walk', 'missing.genome'], /cannot read 'missing.genome'/],
    [
      ['responsiveness', '--stand', 'rest-pose', '--walk', 'sine-gait', '--seeds', '3'],
      /--seeds is for the robustness, course or turn experiment/,
    ],
    [['course', '--course', 'square', '--turns'], /--turns is for the robustness experiment/],
    [['course', '--course', 'square', '--side', 'left'], /--side is for the turn experiment/],
    [['turn', '--side', 'up'], /--side: expected left, right or both, got 'up'/],
    [
      ['course', '--course', 'nowhere.json'],
      /--course: 'nowhere.json' is neither square nor figure8 nor a readable file/,
    ],
    [
      ['robustness', '--stand', 'rest-pose', '--walk', 'sine-gait', '--course', 'square'],
      /--course is for the course experiment/,
    ],
    [
      ['robustness', '--stand', 'rest-pose', '--walk', 'sine-gait', '--incoming', 'keep'],
      /--incoming must be one of reset, carry/,
    ],
    [
      ['robustness', '--stand', 'rest-pose', '--walk', 'sine-gait', '--heading', 'north'],
      /--heading must be one of world, takeover/,
    ],
    [
      ['robustness', '--stand', 'rest-pose', '--walk', 'sine-gait', '--minutes', '0'],
      /--minutes must be a number from 0.05/,
    ],
    [['robustness', '--stand', 'rest-pose', '--walk', 'sine-gait', '--bogus'], /Unknown option '--bogus'/],
    [
      ['responsiveness', '--stand', 'rest-pose', '--walk', 'sine-gait', '--turn-left', 'sine-gait'],
      /--turn-left is for the robustness, course or turn experiment/,
    ],
    [
      ['robustness', '--stand', 'rest-pose', '--walk', 'sine-gait', '--turn-right', 'missing.json'],
      /cannot read 'missing.json'/,
    ],
  ])('%j', async (args, message) => {
    const r = await inProcess(args);
    expect(r.status).toBe(2);
    expect(r.stderr).toMatch(message);
    expect(r.stdout).toBe('');
  });

  it('robustness --turns with a turning controller: it drives the left turns and is named in the result', async () => {
    const args = ['robustness', '--stand', 'rest-pose', '--walk', 'sine-gait', '--turn-left', 'sine-gait'];
    const r = await inProcess([
      ...args,
      '--turns',
      '--minutes',
      '0.2',
      '--solo-seconds',
      '1',
      '--seeds',
      '1',
      '--json',
    ]);
    expect(r.status).toBe(0);
    const json = JSON.parse(r.stdout);
    expect(json.turning).toEqual({ 'turn-left': 'sine-gait', 'turn-right': 'sine-gait (mirrored)' });
    const none = await inProcess([
      ...args,
      '--turn-right',
      'none',
      '--turns',
      '--minutes',
      '0.05',
      '--solo-seconds',
      '1',
      '--seeds',
      '1',
      '--json',
    ]);
    expect(JSON.parse(none.stdout).turning).toEqual({ 'turn-left': 'sine-gait' });
    expect(json.totals.seeds).toBe(1);
  });

  it('prints one JSON line with response times, falls, interlocks and the wall time', () => {
    const r = cli(
      'responsiveness',
      '--stand',
      'rest-pose',
      '--walk',
      'sine-gait',
      '--cycles',
      '1',
      '--phase-seconds',
      '1.5',
      '--json',
    );
    expect(r.stderr).toBe('');
    expect(r.status).toBe(0);
    const lines = r.stdout.trim().split('\n');
    expect(lines).toHaveLength(1);
    const out = JSON.parse(lines[0]!);
    expect(out).toMatchObject({
      experiment: 'responsiveness',
      stand: 'rest-pose',
      walk: 'sine-gait',
      run: { falls: 0, interlocks: 0, switchCount: 2 },
    });
    expect(out.thresholds).toHaveLength(4);
    expect(out.wallSeconds).toBeGreaterThan(0);
  });
});
