/**
 * How a genome file's walker's heading and path direction evolve from the spawn pose:
 * `npx tsx tests/probes/heading-trace.ts FILE [--seconds T] [--every S]`. Prints per window the
 * body's heading (deg from +z toward +x), the path's direction over the window, and position.
 */
import { readFileSync } from 'node:fs';
import { parseArgs } from 'node:util';
import { parseGenomeFile } from '../../src/core/genome-io/genome-file';
import { replayGenome } from '../../src/evolution/replay';
import { THESIS_STERNUM_FRAME, sternumAttitude } from '../../src/sim/sensors';

const { values, positionals } = parseArgs({
  allowPositionals: true,
  options: { seconds: { type: 'string', default: '30' }, every: { type: 'string', default: '1' } },
});
const path = positionals[0];
if (!path) throw new Error('usage: heading-trace.ts FILE [--seconds T] [--every S]');
const file = parseGenomeFile(readFileSync(path, 'utf8'), path);
const seconds = Number(values.seconds);
const t = replayGenome({ ...file, task: file.task ?? 'walk' }, seconds, { trace: true }).trace!;
const every = Math.max(1, Math.round(Number(values.every) / t.dt));
const deg = (r: number) => (r * 180) / Math.PI;
const attitude = { pitch: 0, roll: 0, yaw: 0 };
let px = 0;
let pz = 0;
for (let k = every - 1; k < t.steps; k += every) {
  const q = t.sternumQuaternion;
  const quat = { x: q[4 * k]!, y: q[4 * k + 1]!, z: q[4 * k + 2]!, w: q[4 * k + 3]! };
  const heading = sternumAttitude(quat, THESIS_STERNUM_FRAME, attitude).yaw;
  const x = t.sternumPosition[3 * k]!;
  const z = t.sternumPosition[3 * k + 2]!;
  const dir = deg(Math.atan2(x - px, z - pz));
  console.log(
    `t ${t.time[k]!.toFixed(1).padStart(5)}  heading ${deg(heading).toFixed(1).padStart(6)}  path ${dir.toFixed(1).padStart(6)}  x ${x.toFixed(2).padStart(7)} z ${z.toFixed(2).padStart(7)}`,
  );
  px = x;
  pz = z;
}
