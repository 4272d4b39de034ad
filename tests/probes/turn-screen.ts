/**
 * Probe: screens every genome of a run's checkpoint (and any genome files given) as a left-turning
 * controller with the walking turn (src/control/walking-turn.ts) beside the bundled stander and
 * walker — both sides (the right by its mirror), on seeds 1…S — and prints one line per genome,
 * best first: turns made within the limit, the slowest, the least speed kept, falls, interlocks.
 * A way to pick candidates for the course and robustness runs, not a measurement of its own.
 *
 *   npx tsx tests/probes/turn-screen.ts CHECKPOINT|FILE… [--seeds S (2)] [--limit T (6)] [--top K (10)] [--save DIR]
 *     [--role turn-left|walk (turn-left)]
 *
 * --role walk screens each genome as the walker that turns by the heading command (a steer
 * controller) instead. Each line also gives the least turn made towards the key (degrees), which
 * ranks genomes that turn but not yet to 90° within the limit.
 * --save DIR writes the top K as genome files (DIR/turn-<id>.json) for `experiment course|turn|robustness`.
 */
import { mkdirSync, readFileSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { parseArgs } from 'node:util';
import { runWalkingTurnExperiment } from '../../src/control/walking-turn';
import { genomeFileSpec } from '../../src/controllers/controller-spec';
import { championFileText } from '../../src/evolution/champion-file';
import { restoreCheckpoint } from '../../src/evolution/checkpoint';
import { parseGenomeFile } from '../../src/evolution/genome-files';

const { values, positionals } = parseArgs({
  allowPositionals: true,
  options: {
    seeds: { type: 'string', default: '2' },
    limit: { type: 'string', default: '6' },
    top: { type: 'string', default: '10' },
    save: { type: 'string' },
    role: { type: 'string', default: 'turn-left' },
  },
});

const ROOT = new URL('../../', import.meta.url);
const bundled = (name: string) =>
  genomeFileSpec(name, parseGenomeFile(readFileSync(new URL(`public/genomes/${name}.json`, ROOT), 'utf8'), name));

/** Every candidate as genome file text, labelled. */
function candidates(paths: readonly string[]): { label: string; text: string }[] {
  const out: { label: string; text: string }[] = [];
  for (const path of paths) {
    const text = readFileSync(path, 'utf8');
    if (!text.includes('"spider-evolution/checkpoint"')) {
      out.push({ label: path, text });
      continue;
    }
    const run = restoreCheckpoint(text, path);
    for (const genome of run.genomes)
      out.push({
        label: `${path}#${genome.id}`,
        text: championFileText({ genome, fitness: 0, generation: run.generation }, run.settings, {
          source: `turn-screen of ${path}`,
        }),
      });
  }
  return out;
}

const seeds = Number(values.seeds);
const limit = Number(values.limit);
const set = { stand: bundled('stand'), walk: bundled('walk') };
if (values.role !== 'turn-left' && values.role !== 'walk') throw new Error('--role: turn-left or walk');
const rows = candidates(positionals).map(({ label, text }) => {
  const spec = genomeFileSpec(label, parseGenomeFile(text, label));
  const controllers = values.role === 'walk' ? { ...set, walk: spec } : { ...set, 'turn-left': spec };
  const r = runWalkingTurnExperiment(controllers, ['left', 'right'], seeds, 1, {
    limitSeconds: limit,
  });
  const t = r.totals;
  const slowest = Math.max(...r.runs.map((x) => x.turn90Seconds ?? Number.POSITIVE_INFINITY));
  const row = {
    label,
    text,
    turned: t.turned,
    runs: t.runs,
    slowest,
    least: Math.min(...r.runs.map((x) => x.turnedDegrees)),
    kept: t.minRelativeSpeed ?? 0,
    falls: t.falls,
    interlocks: t.interlocks,
  };
  process.stderr.write(
    `${label}: ${row.turned}/${row.runs} turned, slowest ${row.slowest.toFixed(2)} s, least ${row.least.toFixed(0)}°, kept ≥ ${row.kept.toFixed(2)}, ${row.falls} falls, ${row.interlocks} interlocks\n`,
  );
  return row;
});
// Clean turns first, then more of them, then faster, then more speed kept.
rows.sort(
  (a, b) =>
    a.falls + a.interlocks - (b.falls + b.interlocks) ||
    b.turned - a.turned ||
    a.slowest - b.slowest ||
    b.least - a.least ||
    b.kept - a.kept,
);
const top = rows.slice(0, Number(values.top));
for (const r of top)
  process.stdout.write(
    `${r.label}\t${r.turned}/${r.runs}\tslowest ${r.slowest.toFixed(2)}\tleast ${r.least.toFixed(0)}°\tkept ${r.kept.toFixed(2)}\tfalls ${r.falls}\tinterlocks ${r.interlocks}\n`,
  );
if (values.save) {
  mkdirSync(values.save, { recursive: true });
  for (const r of top)
    writeFileSync(
      join(
        values.save,
        `turn-${r.label
          .split('#')
          .pop()!
          .replace(/[^\w.-]/g, '_')}.json`,
      ),
      r.text,
    );
}
