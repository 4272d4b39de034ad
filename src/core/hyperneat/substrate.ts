/**
 * A HyperNEAT substrate as plain data (MultiNEAT's Substrate without the leaky, distance,
 * custom-connectivity and weights-only options, which the thesis did not use): node coordinates
 * per layer, which classes of link the CPPN is asked about, node activations and the weight scale.
 *
 * Node order in the decoded network is MultiNEAT's: inputs, then outputs, then hidden.
 */
import { Activation, isActivationId, type ActivationId } from '../cppn/activation';
import { LAYER_Z, SLOT_COUNT, slotXY } from '../layout/body-grid';

export type Point = readonly number[];

/** The eight classes of substrate link (source→target); each can be switched off. */
export interface SubstrateLinkClasses {
  inputHidden: boolean;
  inputOutput: boolean;
  /** Between two different hidden nodes. */
  hiddenHidden: boolean;
  hiddenOutput: boolean;
  outputHidden: boolean;
  /** Between two different output nodes. */
  outputOutput: boolean;
  /** A hidden node's link to itself. */
  loopedHidden: boolean;
  /** An output node's link to itself. */
  loopedOutput: boolean;
}

export const LINK_CLASS_NAMES = [
  'inputHidden',
  'inputOutput',
  'hiddenHidden',
  'hiddenOutput',
  'outputHidden',
  'outputOutput',
  'loopedHidden',
  'loopedOutput',
] as const satisfies readonly (keyof SubstrateLinkClasses)[];
export type LinkClassName = (typeof LINK_CLASS_NAMES)[number];

export interface Substrate {
  inputs: Point[];
  hidden: Point[];
  outputs: Point[];
  links: SubstrateLinkClasses;
  hiddenActivation: ActivationId;
  outputActivation: ActivationId;
  /** A link's weight is CPPN output 1 times this (MultiNEAT's m_max_weight_and_bias). */
  maxWeight: number;
  /**
   * 'bilateral' (ours): the CPPN sees x of a link as the source's |x| and the target's x on the
   * source's side (x_t · sign x_s), so a link and its mirror image (x → −x) weigh the same and
   * the network is left-right symmetric by construction (bilateral.ts). Absent: MultiNEAT's query.
   */
  symmetry?: 'bilateral';
}

export const ALL_LINK_CLASSES: Readonly<SubstrateLinkClasses> = Object.freeze({
  inputHidden: true,
  inputOutput: true,
  hiddenHidden: true,
  hiddenOutput: true,
  outputHidden: true,
  outputOutput: true,
  loopedHidden: true,
  loopedOutput: true,
});

/** Layer of a node index in the decoded network (inputs, outputs, hidden). */
export const Layer = { Input: 0, Output: 1, Hidden: 2 } as const;
export type Layer = (typeof Layer)[keyof typeof Layer];

/** Class of the link source→target in a network of this substrate's node order, or -1 for none. */
export function linkClassOf(s: Substrate, source: number, target: number): number {
  const ls = layerOf(s, source);
  const lt = layerOf(s, target);
  if (lt === Layer.Input) return -1;
  if (ls === Layer.Input) return lt === Layer.Hidden ? 0 : 1;
  if (ls === Layer.Hidden) {
    if (lt === Layer.Output) return 3;
    return source === target ? 6 : 2;
  }
  if (lt === Layer.Hidden) return 4;
  return source === target ? 7 : 5;
}

export function layerOf(s: Substrate, node: number): Layer {
  if (node < s.inputs.length) return Layer.Input;
  if (node < s.inputs.length + s.outputs.length) return Layer.Output;
  return Layer.Hidden;
}

export function nodeCount(s: Substrate): number {
  return s.inputs.length + s.outputs.length + s.hidden.length;
}

/** Coordinates of a node index in network order (inputs, outputs, hidden). */
export function nodePoint(s: Substrate, node: number): Point {
  const ni = s.inputs.length;
  const no = s.outputs.length;
  const p = node < ni ? s.inputs[node] : node < ni + no ? s.outputs[node - ni] : s.hidden[node - ni - no];
  if (!p) throw new Error(`substrate node ${node} outside 0..${nodeCount(s) - 1}`);
  return p;
}

/** Largest coordinate count over all nodes: the CPPN then takes 2·dims + 1 inputs. */
export function substrateDims(s: Substrate): number {
  let d = 0;
  for (const layer of [s.inputs, s.hidden, s.outputs]) for (const p of layer) d = Math.max(d, p.length);
  return d;
}

/** CPPN inputs the substrate needs: source point, target point, bias. */
export function cppnInputCount(s: Substrate): number {
  return 2 * substrateDims(s) + 1;
}

/** The three layers with their field names, for messages that name the point. */
function namedLayers(s: Substrate): readonly (readonly [string, readonly Point[]])[] {
  return [
    ['inputs', s.inputs],
    ['hidden', s.hidden],
    ['outputs', s.outputs],
  ];
}

/** Is this layer the 7×8 body grid in slot order (so its rows and columns can be named)? */
export function isBodyGridLayer(layer: readonly Point[]): boolean {
  return (
    layer.length === SLOT_COUNT &&
    layer.every((p, i) => {
      const { x, y } = slotXY(i);
      return Math.abs((p[0] ?? 0) - x) < 1e-6 && Math.abs((p[1] ?? 0) - y) < 1e-6;
    })
  );
}

/** Every problem with a substrate (empty when it is usable), each naming the field. */
export function substrateProblems(s: Substrate): string[] {
  const problems: string[] = [];
  if (s.inputs.length === 0) problems.push('inputs: at least one input node is needed');
  if (s.outputs.length === 0) problems.push('outputs: at least one output node is needed');
  for (const [name, layer] of namedLayers(s)) {
    layer.forEach((p, i) => {
      if (p.length === 0) problems.push(`${name}[${i}]: a point needs at least one coordinate`);
      p.forEach((c, k) => {
        if (!Number.isFinite(c)) problems.push(`${name}[${i}][${k}]: coordinate ${c} is not a finite number`);
      });
    });
  }
  if (!isActivationId(s.hiddenActivation))
    problems.push(`hiddenActivation: unknown activation id ${s.hiddenActivation}`);
  if (!isActivationId(s.outputActivation))
    problems.push(`outputActivation: unknown activation id ${s.outputActivation}`);
  if (!Number.isFinite(s.maxWeight) || s.maxWeight <= 0)
    problems.push(`maxWeight: must be a positive number, got ${s.maxWeight}`);
  if (s.symmetry === 'bilateral') problems.push(...mirrorProblems(s));
  return problems;
}

/**
 * A bilateral substrate needs every node off the midline (x ≠ 0: a node on it has no side) and
 * the mirror image (x negated) of every node in the same layer, or the network cannot be symmetric.
 */
function mirrorProblems(s: Substrate): string[] {
  const problems: string[] = [];
  for (const [name, layer] of namedLayers(s)) {
    const points = new Set(layer.map((p) => p.join(',')));
    layer.forEach((p, i) => {
      const x = p[0] ?? 0;
      if (x === 0) problems.push(`${name}[${i}]: on the midline (x = 0), which a bilateral substrate cannot have`);
      else if (!points.has([-x, ...p.slice(1)].join(',')))
        problems.push(`${name}[${i}]: no mirror image (x = ${-x}) in ${name}, which a bilateral substrate needs`);
    });
  }
  return problems;
}

function bodyGridLayer(z: number): Point[] {
  return Array.from({ length: SLOT_COUNT }, (_, slot) => {
    const { x, y } = slotXY(slot);
    return [x, y, z];
  });
}

/** The thesis substrate (three 7×8 body grids, z = −1, 0, 1, all link classes) with given settings. */
export function thesisSubstrate(settings: {
  hiddenActivation: ActivationId;
  outputActivation: ActivationId;
  maxWeight: number;
}): Substrate {
  return {
    inputs: bodyGridLayer(LAYER_Z.input),
    hidden: bodyGridLayer(LAYER_Z.hidden),
    outputs: bodyGridLayer(LAYER_Z.output),
    links: { ...ALL_LINK_CLASSES },
    ...settings,
  };
}

/** Freezes a substrate all the way down, so a shared preset cannot be changed by accident. */
function deepFreeze(s: Substrate): Readonly<Substrate> {
  for (const layer of [s.inputs, s.hidden, s.outputs]) {
    layer.forEach((p) => Object.freeze(p));
    Object.freeze(layer);
  }
  Object.freeze(s.links);
  return Object.freeze(s);
}

/** The walking champion's substrate: signed sigmoid nodes, weights scaled by 2. */
export const THESIS_SUBSTRATE: Readonly<Substrate> = deepFreeze(
  thesisSubstrate({
    hiddenActivation: Activation.SignedSigmoid,
    outputActivation: Activation.SignedSigmoid,
    maxWeight: 2,
  }),
);

/** The standing champion's substrate: tanh nodes, weights scaled by 4. */
export const THESIS_STANDER_SUBSTRATE: Readonly<Substrate> = deepFreeze(
  thesisSubstrate({ hiddenActivation: Activation.Tanh, outputActivation: Activation.Tanh, maxWeight: 4 }),
);
