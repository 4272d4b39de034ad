/**
 * Lead-in measurements: how controllers cope with the states another one leaves behind.
 * `npx tsx tests/bench/lead-in.bench.ts [--seeds N] [--json]`: for each case, N seeds of
 * one episode each (seed s draws the lead-in length in [1, 4] s), the task's own settings; prints
 * median/min/max of fitness, drift and vital-contact seconds, and the fall count.
 */
import { readFileSync } from 'node:fs';
import { parseArgs } from 'node:util';
import type { Controller } from '../../src/sim/controller';
import { parseMultineatGenome } from '../../src/core/genome-io/multineat-genome';
import { parseMultineatSubstrate } from '../../src/core/genome-io/multineat-substrate';
import { decodeGenome } from '../../src/core/hyperneat/decode';
import { NetworkController } from '../../src/controllers/network-controller';
import type { JointRanges } from '../../src/sim/actuators';
import { runEpisode, type EpisodeResult, type LeadInOptions } from '../../src/sim/episode';
import { RestPoseController } from '../../src/controllers/gaits/rest-pose';
import { SineGaitController } from '../../src/controllers/gaits/sine-gait';
import { createSpider } from '../../src/sim/physics/spider';
import type { SensorSettings } from '../../src/sim/sensors';
import { median } from '../../src/core/math/median';

const { values } = parseArgs({
  options: { seeds: { type: 'string', default: '10' }, json: { type: 'boolean', default: false } },
  strict: true,
});
const SEEDS = Number(values.seeds);
const fixture = (name: string) => readFileSync(new URL(`../fixtures/thesis/${name}`, import.meta.url), 'utf8');

function thesisChampion(name: 'StandingChampion' | 'WalkingChampion', activations: number): () => Controller {
  const network = decodeGenome(
    parseMultineatGenome(fixture(`${name}.genome`)),
    parseMultineatSubstrate(fixture(`${name}.substrate`)),
  );
  return () => new NetworkController(network, { activationsPerStep: activations, recurrentState: 'flush' });
}
const STANDER_SENSORS: SensorSettings = { attitude: 'thesis-raw', clock: 'constant' };
const WALKER_SENSORS: SensorSettings = { attitude: 'thesis-raw', clock: 'sin-cos' };
const stander = thesisChampion('StandingChampion', 4);
const walker = thesisChampion('WalkingChampion', 8);
const sine = (j: JointRanges): Controller => new SineGaitController(j);
const rest = (j: JointRanges): Controller => new RestPoseController(j);
const RANGE = { min: 1, max: 4 };
/** Joint ranges and rest angles are the same for every spider of the default rig. */
const JOINTS = createSpider();

interface Case {
  name: string;
  task: 'stand' | 'walk';
  candidate: (j: JointRanges) => Controller;
  sensors?: Partial<SensorSettings>;
  leadIn: LeadInOptions | null;
}
const CASES: Case[] = [
  { name: 'rest-pose, no lead-in', task: 'stand', candidate: rest, leadIn: null },
  {
    name: 'rest-pose after sine-gait 1-4 s',
    task: 'stand',
    candidate: rest,
    leadIn: { controller: sine, seconds: RANGE },
  },
  { name: 'StandingChampion, no lead-in', task: 'stand', candidate: stander, sensors: STANDER_SENSORS, leadIn: null },
  {
    name: 'StandingChampion after sine-gait 1-4 s',
    task: 'stand',
    candidate: stander,
    sensors: STANDER_SENSORS,
    leadIn: { controller: sine, seconds: RANGE },
  },
  { name: 'sine-gait, no lead-in', task: 'walk', candidate: sine, leadIn: null },
  {
    name: 'sine-gait after rest-pose 1-4 s',
    task: 'walk',
    candidate: sine,
    leadIn: { controller: rest, seconds: RANGE },
  },
  { name: 'WalkingChampion, no lead-in', task: 'walk', candidate: walker, sensors: WALKER_SENSORS, leadIn: null },
  {
    name: 'WalkingChampion after rest-pose 1-4 s',
    task: 'walk',
    candidate: walker,
    sensors: WALKER_SENSORS,
    leadIn: { controller: rest, seconds: RANGE },
  },
  {
    name: 'WalkingChampion after StandingChampion 1-4 s',
    task: 'walk',
    candidate: walker,
    sensors: WALKER_SENSORS,
    leadIn: { controller: stander, seconds: RANGE, sensors: STANDER_SENSORS },
  },
];

const stat = (xs: number[]) => ({ median: median(xs), min: Math.min(...xs), max: Math.max(...xs) });

const rows = CASES.map((c) => {
  const runs: EpisodeResult[] = [];
  for (let seed = 1; seed <= SEEDS; seed++) {
    runs.push(runEpisode(c.candidate(JOINTS), { task: c.task }, seed, { sensors: c.sensors, leadIn: c.leadIn }));
  }
  return {
    case: c.name,
    task: c.task,
    fitness: stat(runs.map((r) => r.fitness)),
    drift: stat(runs.map((r) => r.summary.drift)),
    distance_z: stat(runs.map((r) => r.summary.distance_z)),
    vital_contact_s: stat(runs.map((r) => r.summary.vital_contact_s)),
    scored_s: stat(runs.map((r) => r.summary.seconds)),
    falls: runs.filter((r) => r.summary.fell).length,
    leadIn_s: stat(runs.map((r) => r.leadInSeconds)),
    seeds: SEEDS,
  };
});

if (values.json) process.stdout.write(`${JSON.stringify(rows, null, 1)}\n`);
else {
  const f = (s: { median: number; min: number; max: number }, d = 2) =>
    `${s.median.toFixed(d)} [${s.min.toFixed(d)}, ${s.max.toFixed(d)}]`;
  for (const r of rows) {
    console.log(
      `${r.case.padEnd(46)} ${r.task}  fitness ${f(r.fitness)}  drift ${f(r.drift)}  dz ${f(r.distance_z)}  vital ${f(r.vital_contact_s)} s  scored ${f(r.scored_s, 1)} s  falls ${r.falls}/${r.seeds}`,
    );
  }
}
