/**
 * Which joints a genome file's controller makes "vibrate" in the walk task's sense (its commanded
 * direction, target above the angle or not, flipping more than 5 times a second), replayed from
 * the spawn pose: `npx tsx tests/probes/flip-rates.ts FILE [--seconds T]`. Prints per segment the
 * flip rates of the 8 legs and how far targets sit from the angles (median |target − angle|, deg).
 */
import { readFileSync } from 'node:fs';
import { parseArgs } from 'node:util';
import { parseGenomeFile } from '../../src/core/genome-io/genome-file';
import { LEG_NAMES, SEGMENT_COUNT, SEGMENT_NAMES } from '../../src/core/layout/body-grid';
import { median } from '../../src/core/math/median';
import { replayGenome } from '../../src/evolution/replay';
import { VibrationMeter } from '../../src/sim/tasks/vibration';

const { values, positionals } = parseArgs({
  allowPositionals: true,
  options: { seconds: { type: 'string', default: '30' } },
});
const path = positionals[0];
if (!path) throw new Error('usage: flip-rates.ts FILE [--seconds T]');
const file = parseGenomeFile(readFileSync(path, 'utf8'), path);
const seconds = Number(values.seconds);
const r = replayGenome({ ...file, task: file.task ?? 'walk' }, seconds, { trace: true });
const t = r.trace!;
const joints = 40;
// The walk task's own meter, fed as the task feeds it: each step's targets against the angles before it.
const meter = new VibrationMeter(5);
const gaps: number[][] = Array.from({ length: joints }, () => []);
for (let k = 1; k < t.steps; k++) {
  const before = t.jointAngles.subarray((k - 1) * joints, k * joints);
  const targets = t.targets.subarray(k * joints, (k + 1) * joints);
  meter.record(targets, before);
  for (let j = 0; j < joints; j++) gaps[j]!.push((Math.abs(targets[j]! - before[j]!) * 180) / Math.PI);
}
for (let seg = 0; seg < SEGMENT_COUNT; seg++) {
  const row = LEG_NAMES.map((_, leg) => {
    const j = leg * SEGMENT_COUNT + seg;
    const hz = meter.flipCount(j) / seconds;
    return `${hz.toFixed(1).padStart(5)}/${median(gaps[j]!).toFixed(1).padStart(5)}°`;
  });
  console.log(`${SEGMENT_NAMES[seg]!.padEnd(10)} ${row.join(' ')}`);
}
console.log(
  `legs ${LEG_NAMES.join('  ')}; vibrating joints ${meter.vibratingJoints(seconds)} of 40 (factor ${meter.factor(seconds).toFixed(3)})`,
);
