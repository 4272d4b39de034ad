/**
 * `npm run --silent bench:neat -- --json [--genome FILE --substrate FILE] [--builds N]`
 *
 * Times what MultiNEAT's anchor (../shared/anchors/multineat_decode_bench.py) times, the same way:
 * - decode: genome → substrate network (18,816 CPPN queries on the thesis substrate); median of
 *   --builds (30) decodes after warm-up, each from the genome (CPPN compiled inside the timing);
 * - activation: one setInputs(56 values) + activate(), median over 15 batches of 2000 calls.
 * Default genome and substrate: the thesis's walking champion. Prints one JSON line with --json.
 */
import { readFileSync } from 'node:fs';
import { parseArgs } from 'node:util';
import { compileCppn } from '../../src/core/cppn/cppn-network';
import { parseAnyGenome } from '../../src/core/genome-io/load-genome';
import { parseMultineatSubstrate } from '../../src/core/genome-io/multineat-substrate';
import { SubstrateDecoder } from '../../src/core/hyperneat/decode';
import type { Substrate } from '../../src/core/hyperneat/substrate';
import type { NetworkData } from '../../src/core/network/network-data';
import { RecurrentNetwork } from '../../src/core/network/recurrent-network';
import { median } from '../../src/core/math/median';

const DEFAULT_GENOME = new URL('../fixtures/thesis/WalkingChampion.genome', import.meta.url);

const round = (x: number, d: number): number => Math.round(x * 10 ** d) / 10 ** d;

function main(): number {
  const { values } = parseArgs({
    args: process.argv.slice(2),
    strict: true,
    options: {
      json: { type: 'boolean', default: false },
      genome: { type: 'string' },
      substrate: { type: 'string' },
      builds: { type: 'string', default: '30' },
    },
  });
  const genomePath = values.genome ?? DEFAULT_GENOME.pathname;
  const substratePath = values.substrate ?? `${genomePath.replace(/\.[^./]+$/, '')}.substrate`;
  const builds = Number(values.builds);
  if (!Number.isInteger(builds) || builds < 1)
    throw new Error(`--builds must be a positive integer, got '${values.builds}'`);
  const loaded = parseAnyGenome(readFileSync(genomePath, 'utf8'), genomePath);
  const substrate: Substrate =
    values.substrate === undefined && loaded.kind === 'genome-file'
      ? loaded.substrate
      : parseMultineatSubstrate(readFileSync(substratePath, 'utf8'), substratePath);
  const genome = loaded.genome;
  const t0 = performance.now();

  const decoder = new SubstrateDecoder(substrate);
  let net: NetworkData = decoder.decode(genome);
  for (let i = 0; i < 10; i++) net = decoder.decode(genome); // JIT warm-up
  const times: number[] = [];
  for (let i = 0; i < builds; i++) {
    const a = performance.now();
    net = decoder.decode(genome);
    times.push(performance.now() - a);
  }
  const connections = net.rowStart[net.nodeCount]!;

  const rn = new RecurrentNetwork(net);
  const x = Float64Array.from({ length: rn.inputCount }, (_, i) => Math.sin(0.37 * i + 0.1));
  const out = new Float64Array(rn.outputCount);
  rn.flush();
  const perCall = (fn: (n: number) => void, batch: number, batches: number): number => {
    const ts: number[] = [];
    for (let b = 0; b < batches; b++) {
      const a = performance.now();
      fn(batch);
      ts.push((performance.now() - a) / batch);
    }
    return median(ts);
  };
  const inputActivate = (n: number): void => {
    for (let i = 0; i < n; i++) {
      rn.setInputs(x);
      rn.activate();
    }
  };
  inputActivate(2000);
  const activationMs = perCall(inputActivate, 2000, 15);
  const activateOnlyMs = perCall(
    (n) => {
      for (let i = 0; i < n; i++) rn.activate();
    },
    2000,
    15,
  );
  const fullMs = perCall(
    (n) => {
      for (let i = 0; i < n; i++) {
        rn.setInputs(x);
        rn.activate();
        rn.readOutputs(out);
      }
    },
    2000,
    15,
  );
  if (!out.every(Number.isFinite)) throw new Error('bad network output');
  const cppn = compileCppn(genome);
  const res = {
    engine: 'spider-evolution',
    decode_ms: round(median(times), 3),
    activation_us: round(activationMs * 1e3, 3),
    activation_ns_per_connection: round((activationMs * 1e6) / connections, 3),
    connections,
    activate_only_us: round(activateOnlyMs * 1e3, 3),
    input_activate_output_us: round(fullMs * 1e3, 3),
    decode_ms_min: round(Math.min(...times), 3),
    decode_ms_max: round(Math.max(...times), 3),
    builds,
    queries: decoder.queryCount,
    neurons: net.nodeCount,
    cppn_neurons: genome.neurons.length,
    cppn_links: genome.links.length,
    cppn_depth: cppn.depth,
    genome: genomePath.split('/').pop(),
    wall_s: round((performance.now() - t0) / 1000, 2),
  };
  if (values.json) process.stdout.write(`${JSON.stringify(res)}\n`);
  else for (const [k, v] of Object.entries(res)) process.stdout.write(`${k.padEnd(30)} ${v}\n`);
  return 0;
}

try {
  process.exitCode = main();
} catch (err) {
  process.stderr.write(`bench:neat: ${(err as Error).message}\n`);
  process.exitCode = 2;
}
