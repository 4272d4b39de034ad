/**
 * The genome file (`spider-evolution/genome`, version 1): one evolved CPPN with everything needed
 * to replay it alone — the substrate it is decoded onto, the controller settings, the task and
 * NEAT settings it was evolved with, the run seed and where it came from. Loading is a pure
 * function that validates every section with the schema run settings use (the task's through
 * `checks`: its schema lives in src/sim, so load through src/evolution/genome-files.ts), requires
 * the genome to decode onto the substrate to finite weights, and throws a GenomeFileError listing
 * each problem by JSON path (or line for malformed JSON); saving is canonical, so
 * save → load → save is byte-identical.
 */
import type { NetworkControllerSettings } from '../hyperneat/controller-settings';
import { parseEsSettings, type EsSettingsInput } from '../hyperneat/es-settings';
import type { DecodeMethod } from '../hyperneat/network-decoder';
import { parseSupgSettings, type SupgSettingsInput } from '../hyperneat/supg-settings';
import { LINK_CLASS_NAMES, type Substrate } from '../hyperneat/substrate';
import type { GenomeData } from '../neat/genome-types';
import { validateNeatSettings } from '../neat/settings';
import { canonicalJson } from './canonical-json';
import { bilateralProblems } from '../hyperneat/bilateral';
import { decodingProblems } from './decode-check';
import { GenomeFileError } from './errors';
import { genomeProblems, jsonLocator } from './genome-check';
import { findJsonSyntaxError } from './json-syntax';
import {
  GENOME_FILE_FORMAT,
  GENOME_FILE_VERSION,
  genomeFileSchema,
  type StoredSensorSettings,
} from './genome-file-schema';

export type { StoredSensorSettings } from './genome-file-schema';
import { formatIssues } from '../validation/issues';

export interface Provenance {
  /** ISO 8601 time the file was written (set by the front end; core has no clock). Optional, so
   *  that a run's champion file is a pure function of the run (byte-identical on any worker count). */
  created?: string;
  generation: number;
  /** Fitness on the task below, or null when not evaluated. */
  fitness: number | null;
  /** Free text: which program or run produced it (e.g. "train", "thesis WalkingChampion"). */
  source: string;
  command?: string;
}

export interface GenomeFile {
  format: typeof GENOME_FILE_FORMAT;
  version: typeof GENOME_FILE_VERSION;
  genome: GenomeData;
  substrate: Substrate;
  controller: NetworkControllerSettings;
  /** Optional: files from before it existed, and the thesis's sensors, leave it out. */
  sensors?: StoredSensorSettings;
  /** Absent: 'hyperneat' (the fixed substrate); files from before ES-HyperNEAT leave it out. */
  method?: DecodeMethod;
  /** ES-HyperNEAT's settings; present exactly when method is 'es-hyperneat'. */
  esHyperneat?: EsSettingsInput;
  /** Absent: no SUPG layer; files from before SUPGs leave it out (docs/supg.md). */
  supg?: SupgSettingsInput;
  task?: Record<string, unknown>;
  neat?: Record<string, unknown>;
  seed?: number;
  provenance: Provenance;
}

export type GenomeFileContent = Omit<GenomeFile, 'format' | 'version'>;

export function makeGenomeFile(content: GenomeFileContent): GenomeFile {
  return { format: GENOME_FILE_FORMAT, version: GENOME_FILE_VERSION, ...content };
}

/** The same data with keys in canonical order (optional fields only when present). */
function canonical(f: GenomeFile): Record<string, unknown> {
  const g = f.genome;
  const s = f.substrate;
  const out: Record<string, unknown> = {
    format: f.format,
    version: f.version,
    genome: {
      id: g.id,
      neurons: g.neurons.map((n) => ({
        id: n.id,
        type: n.type,
        splitY: n.splitY,
        activation: n.activation,
        a: n.a,
        b: n.b,
        timeConstant: n.timeConstant,
        bias: n.bias,
      })),
      links: g.links.map((l) => ({
        innovation: l.innovation,
        from: l.from,
        to: l.to,
        weight: l.weight,
        recurrent: l.recurrent,
      })),
    },
    substrate: {
      inputs: s.inputs.map((p) => [...p]),
      hidden: s.hidden.map((p) => [...p]),
      outputs: s.outputs.map((p) => [...p]),
      links: Object.fromEntries(LINK_CLASS_NAMES.map((n) => [n, s.links[n]])),
      hiddenActivation: s.hiddenActivation,
      outputActivation: s.outputActivation,
      maxWeight: s.maxWeight,
      ...(s.symmetry !== undefined ? { symmetry: s.symmetry } : {}),
    },
    controller: {
      activationsPerStep: f.controller.activationsPerStep,
      recurrentState: f.controller.recurrentState,
      // written only when not the default, so files from before the option keep their bytes
      ...(f.controller.outputOrigin !== undefined && f.controller.outputOrigin !== 'mid-range'
        ? { outputOrigin: f.controller.outputOrigin }
        : {}),
      ...(f.controller.heading !== undefined && f.controller.heading !== 'world'
        ? { heading: f.controller.heading }
        : {}),
      ...(f.controller.yawGain !== undefined && f.controller.yawGain !== 1 ? { yawGain: f.controller.yawGain } : {}),
      ...(f.controller.inputLayout !== undefined && f.controller.inputLayout !== 'thesis'
        ? { inputLayout: f.controller.inputLayout }
        : {}),
      ...(f.controller.turnInputGain !== undefined ? { turnInputGain: f.controller.turnInputGain } : {}),
    },
  };
  if (f.sensors !== undefined) {
    const n = f.sensors;
    out.sensors = {
      ...(n.attitude !== undefined ? { attitude: n.attitude } : {}),
      ...(n.clock !== undefined ? { clock: n.clock } : {}),
      ...(n.clockRate !== undefined ? { clockRate: n.clockRate } : {}),
    };
  }
  if (f.method === 'es-hyperneat') {
    out.method = f.method;
    // every key, in the schema's order: the file says how to rebuild its controller
    out.esHyperneat = parseEsSettings(f.esHyperneat ?? {});
  }
  // every key, in the schema's order, like esHyperneat
  if (f.supg !== undefined) out.supg = parseSupgSettings(f.supg);
  if (f.task !== undefined) out.task = f.task;
  if (f.neat !== undefined) out.neat = f.neat;
  if (f.seed !== undefined) out.seed = f.seed;
  const p = f.provenance;
  out.provenance = {
    ...(p.created !== undefined ? { created: p.created } : {}),
    generation: p.generation,
    fitness: p.fitness,
    source: p.source,
    ...(p.command !== undefined ? { command: p.command } : {}),
  };
  return out;
}

/**
 * Checks of the sections whose schema core cannot see: the task's lives in src/sim. Each returns
 * the section's problems, each path starting with the section's name. Without them (core's own
 * tests, the writer's check below) the task section is only required to be an object.
 */
export interface SectionChecks {
  task: (section: Record<string, unknown>) => readonly string[];
}
const UNCHECKED_TASK: SectionChecks = { task: () => [] };

/** Canonical text (validated first: an invalid file is never written). */
export function formatGenomeFile(f: GenomeFile): string {
  const text = canonicalJson(canonical(f));
  // The task section is the writer's own validated settings; readers check it again.
  genomeFileFromJson(JSON.parse(text), 'genome file to save', UNCHECKED_TASK);
  return text;
}

const isRecord = (v: unknown): v is Record<string, unknown> => v !== null && typeof v === 'object' && !Array.isArray(v);

/** Validates parsed JSON as a genome file. */
export function genomeFileFromJson(json: unknown, file = 'genome file', checks = UNCHECKED_TASK): GenomeFile {
  const head = json as { format?: unknown; version?: unknown } | null;
  if (head === null || typeof head !== 'object' || Array.isArray(head))
    throw new GenomeFileError(file, ['(root): expected a JSON object']);
  if (head.format !== GENOME_FILE_FORMAT) {
    throw new GenomeFileError(file, [`format: expected "${GENOME_FILE_FORMAT}", found ${JSON.stringify(head.format)}`]);
  }
  if (head.version !== GENOME_FILE_VERSION) {
    throw new GenomeFileError(file, [
      `version: unsupported version ${JSON.stringify(head.version)} (this program reads version ${GENOME_FILE_VERSION})`,
    ]);
  }
  const parsed = genomeFileSchema.safeParse(json);
  const problems = parsed.success ? [] : formatIssues(parsed.error);
  // The sections other owners validate, with the validators run settings use.
  const { neat, task } = head as Record<string, unknown>;
  if (isRecord(neat)) {
    const r = validateNeatSettings(neat);
    if (!r.ok) problems.push(...r.problems.map((p) => `neat.${p}`));
  }
  if (isRecord(task)) problems.push(...checks.task(task));
  const { method, esHyperneat } = head as Record<string, unknown>;
  if (method === 'es-hyperneat' && esHyperneat === undefined)
    problems.push("esHyperneat: required with method 'es-hyperneat'");
  if (method !== 'es-hyperneat' && esHyperneat !== undefined)
    problems.push("esHyperneat: only used with method 'es-hyperneat'");
  if (!parsed.success || problems.length > 0) throw new GenomeFileError(file, problems);
  const f = parsed.data as GenomeFile;
  problems.push(...bilateralProblems(f));
  problems.push(...genomeProblems(f.genome, jsonLocator('genome')));
  if (problems.length === 0) problems.push(...decodingProblems(f.genome, f.substrate, 'genome', f));
  if (problems.length > 0) throw new GenomeFileError(file, problems);
  return f;
}

/** Line and column of a character offset. */
function lineColumn(text: string, offset: number): string {
  const before = text.slice(0, offset).split('\n');
  return `line ${before.length}, column ${before[before.length - 1]!.length + 1}`;
}

/** Parses and validates a genome file's text. */
export function parseGenomeFile(text: string, file = 'genome file', checks = UNCHECKED_TASK): GenomeFile {
  let json: unknown;
  try {
    json = JSON.parse(text);
  } catch (e) {
    const err = findJsonSyntaxError(text);
    const where = lineColumn(text, err?.offset ?? text.length);
    const what = err
      ? `${err.truncated ? 'truncated JSON' : 'malformed JSON'}: ${err.message}`
      : `malformed JSON (${(e as Error).message})`;
    throw new GenomeFileError(file, [`${where}: ${what}`]);
  }
  return genomeFileFromJson(json, file, checks);
}
