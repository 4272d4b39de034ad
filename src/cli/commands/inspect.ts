/**
 * `npm run cli -- inspect FILE [--substrate FILE] [--json]`: decodes a genome onto its substrate
 * and describes the network. FILE is a genome file (JSON, carries its substrate) or a MultiNEAT
 * genome text file (decoded onto the thesis substrate with the walker's settings unless
 * --substrate names a MultiNEAT substrate dump, a substrate JSON or a genome file to take it from).
 * The CPPN is settled fully; --cppn-activations N instead runs N synchronous activations per
 * query (8 emulates the MultiNEAT version the thesis pinned).
 */
import { readFileSync } from 'node:fs';
import { parseArgs } from 'node:util';
import { compileCppn } from '../../core/cppn/cppn-network';
import { miscInputName } from '../../core/layout/bilateral-misc';
import { LEG_COUNT, LEG_NAMES, SEGMENT_COUNT, SLOT_COUNT, jointSlot } from '../../core/layout/body-grid';
import { assertDecodes } from '../../core/genome-io/decode-check';
import { GenomeFileError } from '../../core/genome-io/errors';
import { parseMultineatSubstrate } from '../../core/genome-io/multineat-substrate';
import { SubstrateDecoder } from '../../core/hyperneat/decode';
import { compileEsCppn, EsSubstrateDecoder } from '../../core/hyperneat/es-decode';
import { timeSliceCppn } from '../../core/hyperneat/supg-cppn';
import { networkStats, type NetworkStats } from '../../core/hyperneat/network-stats';
import { THESIS_SUBSTRATE, isBodyGridLayer, type Substrate } from '../../core/hyperneat/substrate';
import { substrateSchema } from '../../core/hyperneat/substrate-schema';
import { formatIssues } from '../../core/validation/issues';
import { parseAnyGenome, parseGenomeFile } from '../../evolution/genome-files';

const USAGE = 'usage: npm run cli -- inspect FILE [--substrate FILE] [--cppn-activations N] [--json]';

function readText(path: string): string {
  try {
    return readFileSync(path, 'utf8');
  } catch (err) {
    throw new Error(`cannot read ${path}: ${(err as NodeJS.ErrnoException).code ?? (err as Error).message}`);
  }
}

/** A MultiNEAT substrate dump, a substrate JSON object, or the substrate of a genome file. */
export function loadSubstrate(path: string): Substrate {
  const text = readText(path);
  if (!text.trimStart().startsWith('{')) return parseMultineatSubstrate(text, path);
  const json: unknown = JSON.parse(text);
  if ((json as { format?: unknown }).format !== undefined) return parseGenomeFile(text, path).substrate;
  const parsed = substrateSchema.safeParse(json);
  if (!parsed.success) throw new GenomeFileError(path, formatIssues(parsed.error));
  return parsed.data;
}

export async function run(argv: string[]): Promise<number> {
  let parsed;
  try {
    parsed = parseArgs({
      args: argv,
      strict: true,
      allowPositionals: true,
      options: {
        substrate: { type: 'string' },
        'cppn-activations': { type: 'string' },
        json: { type: 'boolean', default: false },
        help: { type: 'boolean', short: 'h', default: false },
      },
    });
  } catch (err) {
    process.stderr.write(`inspect: ${(err as Error).message}\n${USAGE}\n`);
    return 2;
  }
  const { values, positionals } = parsed;
  if (values.help) {
    process.stdout.write(`${USAGE}\n`);
    return 0;
  }
  if (positionals.length !== 1) {
    process.stderr.write(`inspect: expected one genome FILE, got ${positionals.length}\n${USAGE}\n`);
    return 2;
  }
  const path = positionals[0]!;
  try {
    const loaded = parseAnyGenome(readText(path), path);
    const substrate = values.substrate
      ? loadSubstrate(values.substrate)
      : loaded.kind === 'genome-file'
        ? loaded.substrate
        : THESIS_SUBSTRATE;
    // A SUPG genome's CPPN has the time input whatever substrate it is decoded onto.
    const supg = loaded.kind === 'genome-file' ? loaded.file.supg : undefined;
    assertDecodes(loaded.genome, substrate, path, supg !== undefined ? { supg } : {});
    const fixed = values['cppn-activations'];
    if (fixed !== undefined && !/^\d+$/.test(fixed))
      throw new Error(`--cppn-activations must be a non-negative integer, got '${fixed}'`);
    const options = fixed === undefined ? {} : { fixedActivations: Number(fixed) };
    // A genome file decoded onto its own substrate is rebuilt with the method it records.
    const es = loaded.kind === 'genome-file' && !values.substrate && loaded.file.method === 'es-hyperneat';
    const cppn = es ? compileEsCppn(loaded.genome, options) : compileCppn(loaded.genome, options);
    // Links of a SUPG genome are decoded at t = 0 (docs/supg.md).
    const linkCppn = supg !== undefined ? timeSliceCppn(cppn, substrate) : cppn;
    const net = es
      ? new EsSubstrateDecoder(substrate, loaded.file.esHyperneat).decodeCppn(linkCppn)
      : new SubstrateDecoder(substrate).decodeCppn(linkCppn);
    // On the body grid: what each input can change within one control step (the joints' outputs).
    const activations = loaded.kind === 'genome-file' ? loaded.file.controller.activationsPerStep : 8;
    const turnInputs = loaded.kind === 'genome-file' && loaded.file.controller.turnInputGain !== undefined;
    const bodyGrid = isBodyGridLayer(substrate.inputs) && isBodyGridLayer(substrate.outputs);
    const reach = bodyGrid ? { activations, outputs: JOINT_OUTPUTS.map((slot) => SLOT_COUNT + slot) } : undefined;
    const report = {
      ...networkStats(net, substrate, reach),
      cppn: {
        neurons: loaded.genome.neurons.length,
        links: loaded.genome.links.length,
        acyclic: cppn.acyclic,
        depth: cppn.depth,
        activations_per_query: cppn.activations,
      },
      genome_id: loaded.genome.id,
      method: es ? 'es-hyperneat' : 'hyperneat',
      supg: supg !== undefined,
      format: loaded.kind,
    };
    if (values.json) {
      process.stdout.write(`${JSON.stringify(report)}\n`);
    } else {
      const { neurons: n, connections_by_class: c } = report;
      process.stdout.write(
        `${path}: genome ${report.genome_id} (${report.format}), CPPN ${report.cppn.neurons} neurons, ${report.cppn.links} links, ` +
          `${cppn.acyclic ? `depth ${cppn.depth}` : 'cyclic'}, ${cppn.activations === 'settled' ? 'settled' : `${cppn.activations} activations`} per query\n` +
          `substrate: ${n.input} inputs, ${n.hidden} hidden, ${n.output} outputs\n` +
          `connections: ${report.connections_total}\n` +
          Object.entries(c)
            .map(([k, v]) => `  ${k.padEnd(14)} ${v}`)
            .join('\n') +
          '\n' +
          inputsLine(report, activations, substrate.symmetry === 'bilateral', turnInputs),
      );
    }
    return 0;
  } catch (err) {
    process.stderr.write(`inspect: ${(err as Error).message}\n`);
    return 1;
  }
}

/** The 40 body-grid slots whose outputs drive a joint. */
const JOINT_OUTPUTS = LEG_NAMES.flatMap((_, leg) =>
  Array.from({ length: SEGMENT_COUNT }, (_, segment) => jointSlot(leg, segment)),
);

/** Which inputs the network reads; on the body-grid layout (56 inputs), the body signals by name. */
function inputsLine(
  report: Pick<NetworkStats, 'links_from_input' | 'outputs_reached_from_input'>,
  activations: number,
  bilateral: boolean,
  turnInputs: boolean,
): string {
  const fromInput = report.links_from_input;
  const reached = report.outputs_reached_from_input;
  const read = fromInput.filter((n) => n > 0).length;
  if (!reached) return `inputs read: ${read} of ${fromInput.length}\n`;
  const misc = Array.from(
    { length: LEG_COUNT },
    (_, slot) => [miscInputName(slot, bilateral, turnInputs), slot] as const,
  );
  const named = misc
    .filter(([name]) => name !== undefined)
    .map(([name, slot]) => `${name} ${fromInput[slot]} (${reached[slot]})`)
    .join(', ');
  return (
    `inputs read: ${read} of ${fromInput.length}, ${reached.filter((n) => n > 0).length} reaching a joint's output within ` +
    `${activations} activations; links out of (joint outputs reached): ${named}\n`
  );
}
