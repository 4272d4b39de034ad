/**
 * zod schema of the genome file, version 1 (see genome-file.ts for the format). Objects are
 * strict (unknown keys are errors); zod 4 numbers reject NaN and ±Infinity. The substrate,
 * controller and sensors sections use the schemas run settings use; `task` and `neat` are records
 * here, validated by their owners in genomeFileFromJson.
 */
import { z } from 'zod';
import { networkControllerSettingsSchema } from '../hyperneat/controller-settings';
import { esSettingsSchema } from '../hyperneat/es-settings';
import { DECODE_METHODS } from '../hyperneat/network-decoder';
import { supgSettingsSchema } from '../hyperneat/supg-settings';
import { activationIdSchema, substrateSchema } from '../hyperneat/substrate-schema';

export const GENOME_FILE_FORMAT = 'spider-evolution/genome';
export const GENOME_FILE_VERSION = 1;

export const neuronSchema = z
  .object({
    id: z.number().int().positive(),
    type: z.union([z.literal(1), z.literal(2), z.literal(3), z.literal(4)]),
    splitY: z.number(),
    activation: activationIdSchema,
    a: z.number(),
    b: z.number(),
    timeConstant: z.number(),
    bias: z.number(),
  })
  .strict();

export const linkSchema = z
  .object({
    innovation: z.number().int().nonnegative(),
    from: z.number().int().positive(),
    to: z.number().int().positive(),
    weight: z.number(),
    recurrent: z.boolean(),
  })
  .strict();

export const genomeSchema = z
  .object({
    id: z.number().int().nonnegative(),
    neurons: z.array(neuronSchema).min(1),
    links: z.array(linkSchema),
  })
  .strict();

export const provenanceSchema = z
  .object({
    /** Optional: a run's champion files leave it out so that they depend on the run's settings alone. */
    created: z.iso.datetime().optional(),
    generation: z.number().int().nonnegative(),
    fitness: z.number().nullable(),
    source: z.string(),
    command: z.string().optional(),
  })
  .strict();

/**
 * The sensor settings a genome was evolved with (src/sim/sensors.ts owns their meaning; absent
 * fields take its defaults, so a file without `sensors` means the thesis's sensors).
 */
export const sensorSettingsSchema = z
  .object({
    attitude: z.enum(['normalised', 'thesis-raw']).optional(),
    clock: z.enum(['sin-cos', 'constant']).optional(),
    /** ω of the sin/cos clock, rad/s. */
    clockRate: z.number().positive().max(1000).optional(),
  })
  .strict();
/** Sensor settings as stored; absent fields mean the defaults (src/sim/sensors.ts fills them in). */
export type StoredSensorSettings = z.output<typeof sensorSettingsSchema>;

export const genomeFileSchema = z
  .object({
    format: z.literal(GENOME_FILE_FORMAT),
    version: z.literal(GENOME_FILE_VERSION),
    genome: genomeSchema,
    substrate: substrateSchema,
    controller: networkControllerSettingsSchema,
    sensors: sensorSettingsSchema.optional(),
    /** How the controller is rebuilt: absent = 'hyperneat' (the fixed substrate). */
    method: z.enum(DECODE_METHODS).optional(),
    /** ES-HyperNEAT's settings, written (every key) with method 'es-hyperneat' and only then. */
    esHyperneat: esSettingsSchema.optional(),
    /** SUPG settings (every key): the CPPN paints SUPG outputs (docs/supg.md); absent = no SUPGs. */
    supg: supgSettingsSchema.optional(),
    task: z.record(z.string(), z.unknown()).optional(),
    neat: z.record(z.string(), z.unknown()).optional(),
    seed: z.number().int().nonnegative().optional(),
    provenance: provenanceSchema,
  })
  .strict();
