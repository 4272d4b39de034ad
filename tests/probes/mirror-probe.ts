// Probe (not a test): a genome and its mirror image walking the same seed, positions and headings every 3 s.
// npx tsx tests/probes/mirror-probe.ts [genome file (public/genomes/walk.json)] [seconds (15)]
import { readFileSync } from 'node:fs';
import { parseAnyGenome } from '../../src/evolution/genome-files';
import { genomeFileSpec } from '../../src/controllers/controller-spec';
import { mirroredSpec } from '../../src/controllers/mirror';
import { Episode } from '../../src/sim/episode';
import { IDLE } from '../../src/controllers/scripted-controllers';
import { episodeController } from '../../src/controllers/episode-switcher';

const file = process.argv[2] ?? 'public/genomes/walk.json';
const seconds = Number(process.argv[3] ?? 15);
const loaded = parseAnyGenome(readFileSync(file, 'utf8'), file);
if (loaded.kind !== 'genome-file') throw new Error('genome file expected');
const spec = genomeFileSpec('g', loaded.file);
for (const s of [spec, mirroredSpec(spec)]) {
  const ep = new Episode(IDLE, { task: 'walk' }, 1, { seconds, ignoreTaskStop: true });
  ep.setController(episodeController(ep, s), true);
  const p = { x: 0, y: 0, z: 0 };
  const rows: string[] = [];
  let last = -1;
  while (ep.step()) {
    if (ep.phase === 'scored' && Math.floor(ep.scoredTime / 3) !== last) {
      last = Math.floor(ep.scoredTime / 3);
      ep.spider.sternumPosition(p);
      rows.push(
        `${ep.scoredTime.toFixed(0)}s (${p.x.toFixed(2)}, ${p.z.toFixed(2)}) yaw ${((ep.heading() * 180) / Math.PI).toFixed(0)}`,
      );
    }
  }
  ep.spider.sternumPosition(p);
  console.log(
    `${s.label}: end (${p.x.toFixed(2)}, ${p.z.toFixed(2)}) yaw ${((ep.heading() * 180) / Math.PI).toFixed(1)} | ${rows.join(' | ')}`,
  );
}
