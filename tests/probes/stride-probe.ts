// Probe (not a test): differential stride — the bundled walker with its left (inner) trochanter swings scaled
// by k and its right ones by kout around the rest pose, seed 1, 10 s. npx tsx tests/probes/stride-probe.ts
import { readFileSync } from 'node:fs';
import { parseGenomeFile } from '../../src/evolution/genome-files';
import { genomeFileSpec } from '../../src/controllers/controller-spec';
import { Episode } from '../../src/sim/episode';
import { IDLE } from '../../src/controllers/scripted-controllers';
import { episodeController } from '../../src/controllers/episode-switcher';
import { restPoseOutputs } from '../../src/sim/actuators';
import { jointSlot } from '../../src/core/layout/body-grid';

const file = parseGenomeFile(readFileSync('public/genomes/walk.json', 'utf8'), 'walk');
const spec = genomeFileSpec('walk', file);
const seconds = 10;
for (const [k, kout] of [
  [-0.5, 1],
  [-1, 1],
  [0, 1.4],
  [-0.5, 1.4],
  [-1, 1.4],
] as const) {
  const seg = 0;
  const ep = new Episode(IDLE, { task: 'walk' }, 1, { seconds, ignoreTaskStop: true });
  const inner = episodeController(ep, spec);
  const rest = restPoseOutputs(ep.spider);
  ep.setController(
    {
      reset: () => inner.reset(),
      act(i, t, o) {
        inner.act(i, t, o);
        for (let leg = 0; leg < 8; leg++) {
          const s = jointSlot(leg, seg);
          const g = leg < 4 ? k : kout;
          o[s] = Math.max(-1, Math.min(1, rest[s]! + g * (o[s]! - rest[s]!)));
        }
      },
    },
    true,
  );
  const p = { x: 0, y: 0, z: 0 };
  let path = 0,
    lx = 0,
    lz = 0,
    first = true;
  while (ep.step()) {
    if (ep.phase !== 'scored') continue;
    ep.spider.sternumPosition(p);
    if (!first) path += Math.hypot(p.x - lx, p.z - lz);
    first = false;
    lx = p.x;
    lz = p.z;
  }
  console.log(
    `inner ${k} outer ${kout}: yaw ${((ep.heading() * 180) / Math.PI).toFixed(0)}° in ${seconds} s, path ${path.toFixed(1)}, vital ${ep.spider.vitalContact()}`,
  );
}
