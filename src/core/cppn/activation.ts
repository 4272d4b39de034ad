/**
 * MultiNEAT's activation functions, ids 0..13 in MultiNEAT's enum order (the genome files store
 * these ids). x is the summed input, a the slope, b the shift. Transcendentals come from det-math so an
 * activation gives the same bits in every JS engine.
 */
import { detExp, detLog, detSin, detTanh } from '../math/det-math';

export const ACTIVATION_NAMES = [
  'signed_sigmoid',
  'unsigned_sigmoid',
  'tanh',
  'tanh_cubic',
  'signed_step',
  'unsigned_step',
  'signed_gauss',
  'unsigned_gauss',
  'abs',
  'signed_sine',
  'unsigned_sine',
  'linear',
  'relu',
  'softplus',
] as const;
export type ActivationName = (typeof ACTIVATION_NAMES)[number];
export type ActivationId = number;
export const ACTIVATION_COUNT = ACTIVATION_NAMES.length;

export const Activation = {
  SignedSigmoid: 0,
  UnsignedSigmoid: 1,
  Tanh: 2,
  TanhCubic: 3,
  SignedStep: 4,
  UnsignedStep: 5,
  SignedGauss: 6,
  UnsignedGauss: 7,
  Abs: 8,
  SignedSine: 9,
  UnsignedSine: 10,
  Linear: 11,
  Relu: 12,
  Softplus: 13,
} as const;

export function activationId(name: string): ActivationId {
  const id = (ACTIVATION_NAMES as readonly string[]).indexOf(name);
  if (id < 0) throw new Error(`unknown activation function '${name}' (known: ${ACTIVATION_NAMES.join(', ')})`);
  return id;
}

export function isActivationId(id: unknown): id is ActivationId {
  return typeof id === 'number' && Number.isInteger(id) && id >= 0 && id < ACTIVATION_COUNT;
}

/** Applies activation `id`; a switch, not a table of closures, so the hot loop stays monomorphic. */
export function activate(id: ActivationId, x: number, a: number, b: number): number {
  switch (id) {
    case 0:
      return (1 / (1 + detExp(-a * x - b)) - 0.5) * 2;
    case 1:
      return 1 / (1 + detExp(-a * x - b));
    case 2:
      return detTanh(x * a);
    case 3:
      return detTanh(x * x * x * a);
    case 4:
      return x > b ? 1 : -1;
    case 5:
      return x > 0.5 + b ? 1 : 0;
    case 6:
      return detExp(-a * x * x + b) * 2 - 1;
    case 7:
      return detExp(-a * x * x + b);
    case 8:
      return Math.abs(x + b);
    case 9:
      return detSin(x * a + b);
    case 10:
      return (detSin(x * a + b) + 1) / 2;
    case 11:
      return x + b;
    case 12:
      return x > 0 ? x : 0;
    case 13:
      return detLog(1 + detExp(x));
    default:
      throw new Error(`unknown activation id ${id}`);
  }
}
