// Issue 14's command with all three switches — `cli train --task walk --method es-hyperneat
// --search novelty --supg …` — on 1 and 2 workers: the same champion and checkpoint bytes, and the
// champion replays from its file to its recorded fitness. The run (population 24, 3
// generations, 15-s episodes) costs minutes (docs/supg.md records it); this one takes the same
// code paths (worker threads, ES-HyperNEAT decoding, the SUPG layer, the novelty archive) with 6
// genomes, 2 generations and 0.5-s episodes.
import { spawnSync } from 'node:child_process';
import { mkdtempSync, readFileSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { beforeAll, describe, expect, it } from 'vitest';
import { cliCommand } from '../fixtures/cli/cli-command';

let dir = '';
beforeAll(() => {
  dir = mkdtempSync(join(tmpdir(), 'supg-cli-'));
});

function cli(...args: string[]): { status: number | null; stdout: string; stderr: string } {
  const c = cliCommand(args);
  const r = spawnSync(c.file, c.args, { cwd: dir, encoding: 'utf8', timeout: 300_000 });
  return { status: r.status, stdout: r.stdout, stderr: r.stderr };
}

const SWITCHES = ['--method', 'es-hyperneat', '--search', 'novelty', '--supg'];
const SMALL = ['--population', '6', '--generations', '2', '--seed', '11', '--seconds', '0.5'];

describe('train --method es-hyperneat --search novelty --supg', () => {
  it('is byte-identical on 1 and 2 workers, and its champion replays to its recorded fitness', () => {
    for (const workers of ['1', '2']) {
      const r = cli(
        'train',
        '--task',
        'walk',
        ...SWITCHES,
        ...SMALL,
        '--workers',
        workers,
        '--out',
        `w${workers}.json`,
      );
      expect(r.stderr).toMatch(/done: 2 generations/);
      expect(r.status).toBe(0);
    }
    const read = (f: string) => readFileSync(join(dir, f), 'utf8');
    expect(read('w2.json')).toBe(read('w1.json'));
    expect(read('w2.checkpoint.json')).toBe(read('w1.checkpoint.json'));
    const champion = JSON.parse(read('w1.json'));
    expect(champion.method).toBe('es-hyperneat');
    expect(champion.supg).toMatchObject({ outputs: 'joints', trigger: 'foot-contact', combine: 'replace' });
    const checkpoint = JSON.parse(read('w1.checkpoint.json'));
    expect(checkpoint.settings).toMatchObject({ method: 'es-hyperneat', search: 'novelty', supg: champion.supg });

    const replay = cli('replay', 'w1.json', '--seconds', '0.5', '--json');
    expect(replay.status).toBe(0);
    expect(JSON.parse(replay.stdout).fitness).toBe(champion.provenance.fitness);
  });

  it('refuses what cannot work before any work, naming the field', () => {
    writeFileSync(join(dir, 'leo.json'), JSON.stringify({ esHyperneat: { Leo: true } }));
    const leo = cli('train', '--task', 'walk', ...SWITCHES, '--settings', 'leo.json', '--out', 'x.json');
    expect(leo.status).toBe(2); // settings it refuses are a usage error, naming the file
    expect(leo.stderr).toMatch(/--settings leo\.json: [\s\S]*esHyperneat\.Leo: not with supg/);
    writeFileSync(join(dir, 'bad.json'), JSON.stringify({ supg: { trigger: 'heel' } }));
    const bad = cli('train', '--task', 'walk', '--settings', 'bad.json', '--out', 'x.json');
    expect(bad.status).toBe(2);
    expect(bad.stderr).toMatch(/--settings bad\.json: [\s\S]*supg\.trigger/);
    const resumed = cli('train', '--resume', 'w1.checkpoint.json', '--supg', '--generations', '3', '--out', 'x.json');
    expect(resumed.status).toBe(2);
    expect(resumed.stderr).toMatch(/--supg cannot change a resumed run/);
  });
});
