/**
 * The spider's rig as typed, validated data: bodies (shape, mass, inertia, spawn pose, collision
 * filter), hinges (pivots, axes, limits, rest angle) and world settings. `parseMorphology` checks a
 * morphology file completely and reports every problem with the path of the field; nothing
 * half-checked is ever returned.
 */
import type { z } from 'zod';
import { fileSchema, type MorphologyFile } from './schema';
import { checkSemantics } from './checks';

export type Vec3 = readonly [number, number, number];
export type Quat = readonly [number, number, number, number];

export interface Pose {
  readonly position: Vec3;
  /** [x, y, z, w] */
  readonly quaternion: Quat;
}

/**
 * Collision and render shape, in the body frame, centred on the body origin (= centre of mass;
 * the rig has no shape offsets). Cone: axis body +z, apex at +height/2, base at −height/2.
 */
export type ShapeDef =
  | { readonly type: 'box'; readonly halfExtents: Vec3 }
  | { readonly type: 'sphere'; readonly radius: number }
  | { readonly type: 'cone'; readonly radius: number; readonly height: number };

export type Side = 'left' | 'right' | 'center';

export interface BodyDef {
  readonly name: string;
  /** 'Sternum', 'Hip', ..., or the leg segment ('Trochanter' ... 'Tarsus'). */
  readonly segment: string;
  readonly side: Side;
  /** 0..7 = L1..L4, R1..R4 for leg segments, null for the body parts. */
  readonly leg: number | null;
  /** 0..4 = Trochanter..Tarsus for leg segments, null otherwise. */
  readonly segmentIndex: number | null;
  readonly mass: number;
  /** Principal moments in the body frame. */
  readonly inertia: Vec3;
  readonly friction: number;
  readonly restitution: number;
  readonly shape: ShapeDef;
  readonly spawn: Pose;
  /** Pose after the preparation phase (forward kinematics of the rest angles). */
  readonly restPose: Pose;
  readonly collisionGroup: number;
  readonly collisionMask: number;
}

export interface JointDef {
  readonly name: string;
  /** Indices into `bodies`. */
  readonly parent: number;
  readonly child: number;
  readonly pivotInParent: Vec3;
  readonly pivotInChild: Vec3;
  readonly axisInParent: Vec3;
  readonly axisInChild: Vec3;
  /** Radians; null when the hinge is unlimited. */
  readonly lower: number | null;
  readonly upper: number | null;
  readonly restAngle: number;
  readonly actuated: boolean;
  /** Actuated joints: j = leg * 5 + segment; held joints: null. */
  readonly actuatedIndex: number | null;
}

export type MassVariant = 'thesis-text' | 'thesis-program';

export interface WorldDef {
  readonly gravity: Vec3;
  readonly groundHeight: number;
  readonly groundFriction: number;
  readonly physicsSubstep: number;
  readonly controlStep: number;
  readonly solverIterations: number;
}

export interface Morphology {
  readonly schema: 'spider-morphology/1';
  readonly massVariant: MassVariant;
  /** Body order of the file; also the render order and the order of readBodyPoses. */
  readonly bodies: readonly BodyDef[];
  readonly joints: readonly JointDef[];
  /** actuatedJoints[j] = index into `joints` of actuated joint j (j = leg * 5 + segment). */
  readonly actuatedJoints: readonly number[];
  /** Indices into `joints` of the held hinges (Hip, Abdomin, Neck, Eye). */
  readonly heldJoints: readonly number[];
  readonly rootBody: number;
  readonly world: WorldDef;
}

export class MorphologyError extends Error {
  constructor(readonly problems: readonly string[]) {
    super(`invalid morphology:\n  ${problems.join('\n  ')}`);
    this.name = 'MorphologyError';
  }
}

/** Path like `bodies[5] (TrochanterL1).shape.half_extents.0`, naming bodies and joints. */
export function formatPath(path: readonly PropertyKey[], raw: unknown): string {
  let out = '';
  let node: unknown = raw;
  for (const key of path) {
    if (typeof key === 'number') {
      out += `[${key}]`;
      node = Array.isArray(node) ? node[key] : undefined;
      const name = (node as { name?: unknown } | undefined)?.name;
      if (typeof name === 'string' && !out.endsWith(')')) out += ` (${name})`;
    } else {
      out += (out ? '.' : '') + String(key);
      node = node && typeof node === 'object' ? (node as Record<string, unknown>)[key as string] : undefined;
    }
  }
  return out || '(root)';
}

function zodProblems(error: z.ZodError, raw: unknown): string[] {
  return error.issues.map((i) => `${formatPath(i.path, raw)}: ${i.message}`);
}

/** Validates a morphology file and converts it to the typed rig (masses as in the file). */
export function parseMorphology(json: unknown): Morphology {
  const parsed = fileSchema.safeParse(json);
  if (!parsed.success) throw new MorphologyError(zodProblems(parsed.error, json));
  const file: MorphologyFile = parsed.data;
  const problems: string[] = [];
  const result = checkSemantics(file, problems);
  if (problems.length > 0 || !result) throw new MorphologyError(problems);
  return result;
}

const THESIS_TEXT_MASSES: Readonly<Record<string, number>> = { Sternum: 10, Abdomin: 8, Eye: 5 };
const THESIS_PROGRAM_MASSES: Readonly<Record<string, number>> = { Sternum: 5, Abdomin: 10, Eye: 2.5 };

/**
 * The same rig with the thesis text's masses (Sternum 10, abdomen 8, head/Eye 5, others 1) or the
 * thesis program's (Abdomin 10, Sternum 5, Eye 2.5, others 1). Inertia scales with mass.
 */
export function withMassVariant(m: Morphology, variant: MassVariant): Morphology {
  if (m.massVariant === variant) return m;
  const table = variant === 'thesis-text' ? THESIS_TEXT_MASSES : THESIS_PROGRAM_MASSES;
  const bodies = m.bodies.map((b): BodyDef => {
    const mass = table[b.name] ?? 1;
    const k = mass / b.mass;
    return { ...b, mass, inertia: [b.inertia[0] * k, b.inertia[1] * k, b.inertia[2] * k] };
  });
  return { ...m, massVariant: variant, bodies };
}
