/**
 * Probe: every distinct genome of a run's checkpoint (clones counted, judged once) through the
 * walk bar as `cli train --until walker` judges a champion (src/evolution/walker-bar.ts): one
 * line per genome — its id, how many copies the population holds, passed, the 15-s and 60-s
 * distances, vital contact, sideways, seconds replayed. Whether a population holds a walker its
 * champion is not, and how many of its genomes are copies.
 *
 *   npx tsx tests/probes/bar-screen.ts CHECKPOINT
 */
import { readFileSync } from 'node:fs';
import { championFileText } from '../../src/evolution/champion-file';
import { restoreCheckpoint } from '../../src/evolution/checkpoint';
import { parseGenomeFile } from '../../src/evolution/genome-files';
import { checkWalkerBar } from '../../src/evolution/walker-bar';

const path = process.argv[2];
if (!path) throw new Error('usage: npx tsx tests/probes/bar-screen.ts CHECKPOINT');
const run = restoreCheckpoint(readFileSync(path, 'utf8'), path);
const copies = new Map<string, { genome: (typeof run.genomes)[number]; count: number }>();
for (const genome of run.genomes) {
  const key = JSON.stringify([genome.neurons, genome.links]);
  const seen = copies.get(key);
  if (seen) seen.count++;
  else copies.set(key, { genome, count: 1 });
}
process.stdout.write(`${run.genomes.length} genomes, ${copies.size} distinct (generation ${run.generation})\n`);
const f = (x: number | null) => (x === null ? '–' : x.toFixed(2));
for (const { genome, count } of copies.values()) {
  const text = championFileText({ genome, fitness: 0, generation: run.generation }, run.settings, {
    source: `bar-screen of ${path}`,
  });
  const r = checkWalkerBar(parseGenomeFile(text, `#${genome.id}`));
  process.stdout.write(
    `#${genome.id}\t×${count}\t${r.passed ? 'PASS' : 'fail'}\t15 s ${f(r.distance_15s)}\t60 s ${f(r.distance_60s)}\t` +
      `vital ${r.vital_contact_s.toFixed(2)} s\tsideways ${r.sideways.toFixed(2)}\t${r.replayed_s} s\n`,
  );
}
