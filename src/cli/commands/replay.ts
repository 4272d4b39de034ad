/**
 * `npm run --silent cli -- replay FILE [--seconds T] [--task stand|walk] [--substrate FILE] [--json]`:
 * re-runs a genome (our JSON genome file, or a MultiNEAT genome text file with its substrate
 * dump) and prints what the spider did.
 */
import { readFileSync } from 'node:fs';
import { THESIS_WALKER_CONTROLLER_SETTINGS } from '../../core/hyperneat/controller-settings';
import { THESIS_SUBSTRATE } from '../../core/hyperneat/substrate';
import { assertDecodes } from '../../core/genome-io/decode-check';
import { parseMultineatSubstrate } from '../../core/genome-io/multineat-substrate';
import { parseAnyGenome } from '../../evolution/genome-files';
import { replayGenome, type ReplayInput } from '../../evolution/replay';
import { TASK_NAMES, type TaskName } from '../../sim/tasks/registry';
import { intArg, numberArg, parseCommandArgs, runCommand, UsageError } from '../args';

const USAGE =
  'usage: npm run --silent cli -- replay FILE [--seconds T] [--task stand|walk] [--seed S] [--substrate FILE] [--json]';

function readText(path: string): string {
  try {
    return readFileSync(path, 'utf8');
  } catch (e) {
    throw new UsageError(`cannot read '${path}': ${(e as NodeJS.ErrnoException).code ?? (e as Error).message}`);
  }
}

export async function run(argv: string[]): Promise<number> {
  return runCommand('replay', async () => {
    const { values, positionals } = parseCommandArgs(
      argv,
      {
        seconds: { type: 'string' },
        task: { type: 'string' },
        seed: { type: 'string' },
        substrate: { type: 'string' },
        json: { type: 'boolean' },
        help: { type: 'boolean', short: 'h' },
      },
      USAGE,
      true,
    );
    if (values.help) {
      process.stdout.write(`${USAGE}\n`);
      return 0;
    }
    if (positionals.length !== 1) throw new UsageError(`expected one genome FILE\n${USAGE}`);
    const file = positionals[0]!;
    const seconds = numberArg('seconds', values.seconds, 15, 0.1, 24 * 3600);
    const task = values.task;
    if (task !== undefined && !(TASK_NAMES as readonly unknown[]).includes(task)) {
      throw new UsageError(`--task: unknown task '${String(task)}'; known tasks: ${TASK_NAMES.join(', ')}`);
    }
    const loaded = parseAnyGenome(readText(file), file);
    let input: ReplayInput;
    if (loaded.kind === 'genome-file') {
      if (values.substrate !== undefined)
        throw new UsageError('--substrate is only for MultiNEAT genome files (a genome file carries its substrate)');
      input = {
        genome: loaded.genome,
        substrate: loaded.substrate,
        controller: loaded.controller,
        ...(loaded.file.sensors !== undefined ? { sensors: loaded.file.sensors } : {}),
        ...(loaded.file.method !== undefined
          ? { method: loaded.file.method, esHyperneat: loaded.file.esHyperneat ?? {} }
          : {}),
        ...(loaded.file.supg !== undefined ? { supg: loaded.file.supg } : {}),
        task: (task as TaskName | undefined) ?? loaded.file.task ?? 'walk',
        seed: intArg('seed', values.seed, loaded.file.seed ?? 0, 0),
      };
    } else {
      const substrate =
        values.substrate === undefined
          ? THESIS_SUBSTRATE
          : parseMultineatSubstrate(readText(values.substrate as string), values.substrate as string);
      assertDecodes(loaded.genome, substrate, file);
      input = {
        genome: loaded.genome,
        substrate,
        controller: THESIS_WALKER_CONTROLLER_SETTINGS,
        task: (task as TaskName | undefined) ?? 'walk',
        seed: intArg('seed', values.seed, 0, 0),
      };
    }
    const r = replayGenome(input, seconds);
    const s = r.summary;
    const out = {
      distance_z: s.distance_z,
      distance_z_at_15s: s.distance_z_at_15s,
      max_abs_x: s.max_abs_x,
      fell: s.fell,
      vital_contact_s: s.vital_contact_s,
      fitness: r.fitness,
      upright_s: s.upright_s,
      drift: s.drift,
      seconds: s.seconds,
      end: r.end,
      reason: r.reason,
    };
    if (values.json) process.stdout.write(`${JSON.stringify(out)}\n`);
    else
      for (const [k, v] of Object.entries(out))
        process.stdout.write(`${k.padEnd(18)} ${typeof v === 'number' ? v.toFixed(4) : String(v)}\n`);
    return r.end === 'unhealthy' || r.end === 'controller-error' ? 1 : 0;
  });
}
