/**
 * `npm run --silent cli -- experiment responsiveness|robustness --stand FILE --walk FILE [...]`:
 * the switching experiments (src/control). FILE is a genome file (JSON), a MultiNEAT genome text
 * file (the thesis's champions; substrate from --stand-substrate/--walk-substrate, else the
 * thesis's), or the word rest-pose or sine-gait for the scripted controllers.
 */
import { readFileSync } from 'node:fs';
import { basename } from 'node:path';
import { genomeFileSpec, genomeSpec, type ControllerSpec } from '../../controllers/controller-spec';
import { thesisControllerSettings, thesisSensors } from '../../control/controller-specs';
import { isScriptedName, SCRIPTED_CONTROLLERS, SCRIPTED_NAMES } from '../../controllers/scripted-controllers';
import { runResponsiveness, type ResponsivenessResult } from '../../control/responsiveness';
import { runRobustness, type RobustnessResult } from '../../control/robustness';
import type { ResponseSummary } from '../../control/response-time';
import { type ControllerSet, type Driver, TURN_ROLES, withMirroredTurns } from '../../control/drivers';
import type { HeadingReference, RecurrentState } from '../../core/hyperneat/controller-settings';
import { THESIS_STANDER_SUBSTRATE, THESIS_SUBSTRATE } from '../../core/hyperneat/substrate';
import { assertDecodes } from '../../core/genome-io/decode-check';
import { parseMultineatSubstrate } from '../../core/genome-io/multineat-substrate';
import { parseAnyGenome } from '../../evolution/genome-files';
import { intArg, numberArg, parseCommandArgs, runCommand, UsageError } from '../args';
import { BUNDLED_GENOMES, runCourseCommand } from './experiment-course';
import { runTurnCommand } from './experiment-turn';

const USAGE = `usage: npm run --silent cli -- experiment responsiveness|robustness|course|turn --stand FILE --walk FILE
  FILE: a genome file (.json), a MultiNEAT genome text file, or rest-pose / sine-gait
  [--stand-substrate F] [--walk-substrate F]   substrate dumps for MultiNEAT genomes (default: the thesis's)
  [--stand-activations K] [--walk-activations K] network activations per step (MultiNEAT default 4 / 8)
  [--recurrent flush|keep]  network state between steps (default: each genome file's; flush for MultiNEAT)
  [--heading world|takeover] what a network's yaw input is measured from (default: each genome file's; world)
  [--incoming reset|carry]  the incoming controller's state at a switch (default reset)
  [--blend SECONDS]         blend outputs over this time after a switch (default 0 = off)
  responsiveness: [--cycles C (10)] [--phase-seconds T (5)] [--speed full|horizontal] [--speed-window T (0.1)]
                  [--hold T (0.5): the sustained response holds the threshold this long] [--seed S]
  robustness:     [--seeds N (10)] [--first-seed S (1)] [--minutes M (5)] [--solo-seconds T (60)]
                  [--turns: switch among stand, walk, walk turning left / right instead of alternating]
  course:         --course square|figure8|FILE [--seeds N (10)] [--first-seed S (1)] [--deadband DEG (10)]
  turn:           walk straight 4 s, then hold the turn until 90°: [--seeds N (10)] [--first-seed S (1)]
                  [--side left|right|both (both)] [--limit T (8): seconds the turn may take]
                  (course and turn: --stand/--walk default to the bundled public/genomes/stand.json and walk.json)
  [--turn-left FILE] [--turn-right FILE]  turning controllers: each drives while its turn is held in
                  walking (robustness --turns, course, turn); one side alone turns the other way mirrored;
                  without any the walker turns by the heading command alone. course, turn: the bundled
                  public/genomes/turn-*.json when present. none: without that side (and no mirror)
  [--json]                  one JSON line instead of tables`;

function readText(path: string): string {
  try {
    return readFileSync(path, 'utf8');
  } catch (e) {
    throw new UsageError(`cannot read '${path}': ${(e as NodeJS.ErrnoException).code ?? (e as Error).message}`);
  }
}

type Values = Record<string, string | boolean | undefined>;

function loadSpec(role: Driver, values: Values): ControllerSpec {
  const file = values[role];
  if (typeof file !== 'string')
    throw new UsageError(`--${role} FILE is required (a genome file, or ${SCRIPTED_NAMES.join(' / ')})\n${USAGE}`);
  const substrateFile = values[`${role}-substrate`];
  const activations = values[`${role}-activations`];
  const recurrent = values.recurrent as RecurrentState | undefined;
  const heading = values.heading as HeadingReference | undefined;
  const overrides = { ...(recurrent ? { recurrentState: recurrent } : {}), ...(heading ? { heading } : {}) };
  if (isScriptedName(file)) {
    if (substrateFile !== undefined || activations !== undefined)
      throw new UsageError(`--${role}-substrate/--${role}-activations are for genomes, not ${file}`);
    return SCRIPTED_CONTROLLERS[file];
  }
  const loaded = parseAnyGenome(readText(file), file);
  const k = activations === undefined ? undefined : intArg(`${role}-activations`, activations, 1, 1, 1000);
  if (loaded.kind === 'genome-file') {
    if (substrateFile !== undefined)
      throw new UsageError(
        `--${role}-substrate is only for MultiNEAT genome files (a genome file carries its substrate)`,
      );
    return genomeFileSpec(basename(file), loaded.file, { ...(k ? { activationsPerStep: k } : {}), ...overrides });
  }
  const substrate =
    typeof substrateFile === 'string'
      ? parseMultineatSubstrate(readText(substrateFile), substrateFile)
      : role === 'stand'
        ? THESIS_STANDER_SUBSTRATE
        : THESIS_SUBSTRATE;
  assertDecodes(loaded.genome, substrate, file);
  const thesisRole = role === 'stand' ? 'stand' : 'walk';
  const controller = { ...thesisControllerSettings(thesisRole), ...(k ? { activationsPerStep: k } : {}), ...overrides };
  return genomeSpec(basename(file), loaded.genome, substrate, controller, thesisSensors(thesisRole));
}

/** stand and walk, and each turning controller given (a file or scripted name; 'none' or absent: without). */
function loadControllers(values: Values): ControllerSet {
  const set: { -readonly [K in Driver]?: ControllerSpec } = {
    stand: loadSpec('stand', values),
    walk: loadSpec('walk', values),
  };
  for (const side of TURN_ROLES)
    if (values[side] !== undefined && values[side] !== 'none') set[side] = loadSpec(side, values);
  // One side's controller also turns the other way, mirrored, unless that side is 'none'.
  const both = withMirroredTurns(set as ControllerSet);
  return TURN_ROLES.some((side) => values[side] === 'none') ? (set as ControllerSet) : both;
}

function choice<T extends string>(
  name: string,
  value: string | boolean | undefined,
  allowed: readonly T[],
): T | undefined {
  if (value === undefined) return undefined;
  if (typeof value !== 'string' || !(allowed as readonly string[]).includes(value))
    throw new UsageError(`--${name} must be one of ${allowed.join(', ')}, got '${String(value)}'`);
  return value as T;
}

const f = (x: number | null, digits = 2) => (x === null ? '—' : x.toFixed(digits));

function summaryCells(r: ResponseSummary): string {
  return `${f(r.mean).padStart(6)} ${f(r.median).padStart(6)} ${f(r.max).padStart(6)} ${`${r.reached}/${r.reached + r.missed}`.padStart(7)}`;
}

function printResponsiveness(r: ResponsivenessResult, wall: number): void {
  const out: string[] = [];
  out.push(
    `responsiveness: stand ${r.stand}, walk ${r.walk}; ${r.settings.cycles} cycles of ${r.settings.phaseSeconds} s; ${r.settings.speedKind} speed, ${r.settings.speedWindowSeconds} s window; incoming ${r.settings.switching.incoming}, blend ${r.settings.switching.blendSeconds} s`,
  );
  out.push(
    `${'switch'.padEnd(14)} ${'threshold'.padEnd(9)} | first crossing (s): mean median    max reached | held ${r.settings.holdSeconds} s: mean median    max reached`,
  );
  const thesis: Record<string, number> = {
    'walk-to-stand 1': 0.41,
    'walk-to-stand 0.1': 1.54,
    'stand-to-walk 0.5': 0.09,
    'stand-to-walk 1.5': 0.65,
  };
  for (const t of r.thresholds) {
    const th = thesis[`${t.switch} ${t.threshold}`];
    out.push(
      `${t.switch.padEnd(14)} ${`${t.crossing === 'below' ? '<' : '>'} ${t.threshold}`.padEnd(9)} | ${' '.repeat(14)}${summaryCells(t.first)} | ${' '.repeat(6)}${summaryCells(t.sustained)}${th !== undefined ? `   (thesis ${th})` : ''}`,
    );
  }
  const walk = r.phaseSpeeds.filter((p) => p.role === 'walk').map((p) => p.speed);
  const stand = r.phaseSpeeds.filter((p) => p.role === 'stand').map((p) => p.speed);
  const mean = (a: number[]) => (a.length ? a.reduce((x, y) => x + y, 0) / a.length : null);
  out.push(`mean phase walking speed: walk ${f(mean(walk), 3)}, stand ${f(mean(stand), 3)} (units/s, 1 s windows)`);
  out.push(
    `falls ${r.run.falls} (${f(r.run.vitalSeconds)} s with a vital part down), interlocks ${r.run.interlocks}, ended ${r.run.end}${r.run.reason ? `: ${r.run.reason}` : ''}`,
  );
  out.push(`${f(r.run.seconds, 1)} simulated s in ${f(wall, 1)} s wall`);
  process.stdout.write(`${out.join('\n')}\n`);
}

function printRobustness(r: RobustnessResult, wall: number): void {
  const s = r.settings;
  const out: string[] = [];
  out.push(
    `robustness: stand ${r.stand}, walk ${r.walk}${Object.entries(r.turning)
      .map(([side, label]) => `, ${side} ${label}`)
      .join(
        '',
      )}; ${s.seeds} seeds × ${s.minutes} min, switches every ${s.minIntervalSeconds}–${s.maxIntervalSeconds} s; incoming ${s.switching.incoming}, blend ${s.switching.blendSeconds} s`,
  );
  out.push(
    `${'seed'.padStart(5)} ${'switches'.padStart(8)} ${'falls'.padStart(5)} ${'interlocks'.padStart(10)} ${'rel.speed'.padStart(9)} ${'min'.padStart(5)} ${'regained'.padStart(9)}  end`,
  );
  for (const p of r.perSeed) {
    out.push(
      `${String(p.seed).padStart(5)} ${String(p.run.switchCount).padStart(8)} ${String(p.run.falls).padStart(5)} ${String(p.run.interlocks).padStart(10)} ${f(p.meanRelativeSpeed).padStart(9)} ${f(p.minRelativeSpeed).padStart(5)} ${`${p.regainPassed}/${p.regainJudged}`.padStart(9)}  ${p.run.end}`,
    );
  }
  const t = r.totals;
  out.push(
    `total: ${t.switches} switches, ${t.falls} falls (${t.seedsWithFalls} seeds), ${t.interlocks} interlocks (${t.seedsWithInterlocks} seeds), ${t.walkPhases} walk phases`,
  );
  const solo = r.perSeed[0]?.solo;
  if (solo)
    out.push(
      `the walker alone, ${f(solo.seconds, 0)} s: ${f(solo.speed, 3)} units/s, ${solo.falls} falls (${f(solo.vitalSeconds, 1)} s with a vital part down), ${solo.interlocks} interlocks`,
    );
  out.push(`walking speed relative to the walker alone: mean ${f(t.meanRelativeSpeed)}, min ${f(t.minRelativeSpeed)}`);
  if (t.turnPhases > 0)
    out.push(
      `${t.turnPhases} walk phases held a turn: mean speed ${f(t.meanTurnRelativeSpeed)} of the straight solo walk`,
    );
  out.push(
    `regained ≥ ${s.regainFraction} of solo speed by the end of ${t.regainPassed}/${t.regainJudged} walk phases ≥ ${s.regainMinPhaseSeconds} s: ${t.regainedAfterEverySwitch ? 'yes, after every one' : 'no'}`,
  );
  out.push(
    `reached ≥ ${s.regainFraction} of solo speed at some point in ${t.regainReached}/${t.regainJudged} of them: median ${f(t.medianRegainSeconds)} s after the switch, longest ${f(t.maxRegainSeconds)} s`,
  );
  out.push(`${f(t.seeds * s.minutes * 60, 0)} simulated s in ${f(wall, 1)} s wall`);
  process.stdout.write(`${out.join('\n')}\n`);
}

export async function run(argv: string[]): Promise<number> {
  return runCommand('experiment', async () => {
    const { values, positionals } = parseCommandArgs(
      argv,
      {
        stand: { type: 'string' },
        walk: { type: 'string' },
        'turn-left': { type: 'string' },
        'turn-right': { type: 'string' },
        'stand-substrate': { type: 'string' },
        'walk-substrate': { type: 'string' },
        'stand-activations': { type: 'string' },
        'walk-activations': { type: 'string' },
        recurrent: { type: 'string' },
        heading: { type: 'string' },
        incoming: { type: 'string' },
        blend: { type: 'string' },
        cycles: { type: 'string' },
        'phase-seconds': { type: 'string' },
        speed: { type: 'string' },
        'speed-window': { type: 'string' },
        hold: { type: 'string' },
        seed: { type: 'string' },
        seeds: { type: 'string' },
        'first-seed': { type: 'string' },
        minutes: { type: 'string' },
        'solo-seconds': { type: 'string' },
        course: { type: 'string' },
        turns: { type: 'boolean' },
        deadband: { type: 'string' },
        side: { type: 'string' },
        limit: { type: 'string' },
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
    const kind = positionals[0];
    const kinds = ['responsiveness', 'robustness', 'course', 'turn'];
    if (positionals.length !== 1 || !kinds.includes(kind!)) {
      throw new UsageError(`expected one experiment: responsiveness, robustness, course or turn\n${USAGE}`);
    }
    const only = (flags: string[], where: string) => {
      for (const flag of flags)
        if (values[flag] !== undefined) throw new UsageError(`--${flag} is for the ${where} experiment`);
    };
    if (kind !== 'course') only(['course', 'deadband'], 'course');
    if (kind !== 'turn') only(['side', 'limit'], 'turn');
    if (kind !== 'robustness') only(['turns', 'minutes', 'solo-seconds'], 'robustness');
    if (kind !== 'responsiveness')
      only(['cycles', 'phase-seconds', 'speed', 'speed-window', 'hold', 'seed'], 'responsiveness');
    if (kind === 'responsiveness') only(['seeds', 'first-seed'], 'robustness, course or turn');
    if (kind === 'responsiveness') only(['turn-left', 'turn-right'], 'robustness, course or turn');
    if (kind === 'course' || kind === 'turn') {
      const withBundled: Values = { ...values };
      for (const [role, path] of Object.entries(BUNDLED_GENOMES)) withBundled[role] ??= path;
      const controllers = loadControllers(withBundled);
      return kind === 'course' ? runCourseCommand(values, controllers) : runTurnCommand(values, controllers);
    }
    choice('recurrent', values.recurrent, ['flush', 'keep'] as const);
    choice('heading', values.heading, ['world', 'takeover'] as const);
    const switching = {
      incoming: choice('incoming', values.incoming, ['reset', 'carry'] as const) ?? 'reset',
      blendSeconds: numberArg('blend', values.blend, 0, 0, 10),
    };
    const controllers = loadControllers(values);
    const started = performance.now();
    if (kind === 'responsiveness') {
      const r = runResponsiveness(controllers, {
        switching,
        cycles: intArg('cycles', values.cycles, 10, 1, 1000),
        phaseSeconds: numberArg('phase-seconds', values['phase-seconds'], 5, 0.1, 600),
        speedKind: choice('speed', values.speed, ['full', 'horizontal'] as const) ?? 'full',
        speedWindowSeconds: numberArg('speed-window', values['speed-window'], 0.1, 0, 10),
        holdSeconds: numberArg('hold', values.hold, 0.5, 0, 60),
        seed: intArg('seed', values.seed, 0, 0),
      });
      const wall = (performance.now() - started) / 1000;
      if (values.json) process.stdout.write(`${JSON.stringify({ ...r, wallSeconds: wall })}\n`);
      else printResponsiveness(r, wall);
      return r.run.end === 'completed' ? 0 : 1;
    }
    const seeds = intArg('seeds', values.seeds, 10, 1, 10_000);
    const r = runRobustness(
      controllers,
      {
        switching,
        seeds,
        firstSeed: intArg('first-seed', values['first-seed'], 1, 0),
        minutes: numberArg('minutes', values.minutes, 5, 0.05, 600),
        soloSeconds: numberArg('solo-seconds', values['solo-seconds'], 60, 1, 3600),
        ...(values.turns ? { turns: true } : {}),
      },
      {
        onSeed: (res, i, n) => {
          if (!values.json)
            process.stderr.write(
              `seed ${res.seed} done (${i + 1}/${n}, ${((performance.now() - started) / 1000).toFixed(0)} s)\n`,
            );
        },
      },
    );
    const wall = (performance.now() - started) / 1000;
    if (values.json) process.stdout.write(`${JSON.stringify({ ...r, wallSeconds: wall })}\n`);
    else printRobustness(r, wall);
    return r.totals.failedRuns === 0 ? 0 : 1;
  });
}
