/**
 * Named NEAT settings presets. Each is a complete, validated NeatSettings object.
 */
import { Activation } from '../cppn/activation';
import type { GenomeInit } from './genome';
import { DEFAULT_NEAT_SETTINGS, makeNeatSettings, type NeatSettings } from './settings';

/**
 * The thesis's starting CPPN: inputs x1, y1, z1, x2, y2, z2 and the bias, fully linked to two
 * outputs (expression, weight) with signed sine; new hidden neurons start as signed gauss.
 */
export const THESIS_CPPN_INIT: Readonly<GenomeInit> = Object.freeze({
  numInputs: 7,
  numOutputs: 2,
  outputActivation: Activation.SignedSine,
  hiddenActivation: Activation.SignedGauss,
});

/**
 * The thesis's settings (Table A.2, design.md §3); MultiNEAT's defaults fill the rest, except the
 * activation slope range, which the table leaves out. Inferred from the two champions: every
 * output neuron carries exactly A = 3.5 (the middle of the range, where MultiNEAT initialises
 * outputs, and never perturbed: so ActivationAMutationMaxPower kept its default 0 and
 * MutateActivationAProb 0.1 was a no-op) and new hidden neurons drew A uniformly from the range
 * (values 1.1 to 5.8 seen): we take A in [1, 6]. Neuron biases, which MultiNEAT's plain activation
 * ignores, are left at the defaults (not mutated).
 */
export const THESIS_NEAT_SETTINGS: Readonly<NeatSettings> = Object.freeze(
  makeNeatSettings({
    populationSize: 150,
    dynamicCompatibility: true,
    minSpecies: 10,
    maxSpecies: 15,
    allowClones: true,
    youngAgeThreshold: 5,
    youngAgeFitnessBoost: 1.1,
    speciesMaxStagnation: 15,
    stagnationDelta: 0,
    oldAgeThreshold: 30,
    oldAgePenalty: 1.1,
    survivalRate: 0.25,
    crossoverRate: 0.7,
    overallMutationRate: 0.25,
    interspeciesCrossoverRate: 0.0001,
    multipointCrossoverRate: 0.75,
    eliteFraction: 0.2,
    mutateAddNeuronProb: 0.03,
    splitRecurrent: true,
    splitLoopedRecurrent: true,
    mutateAddLinkProb: 0.2,
    mutateAddLinkFromBiasProb: 0,
    mutateRemLinkProb: 0.1,
    mutateRemSimpleNeuronProb: 0.1,
    linkTries: 32,
    recurrentProb: 0.5,
    recurrentLoopProb: 0.25,
    mutateWeightsProb: 0.8,
    mutateWeightsSevereProb: 0.5,
    weightMutationRate: 0.96,
    weightMutationMaxPower: 0.5,
    weightReplacementMaxPower: 1.0,
    mutateActivationAProb: 0.1,
    minActivationA: 1,
    maxActivationA: 6,
    mutateNeuronActivationTypeProb: 0.15,
    activationFunctionSignedSigmoidProb: 1,
    activationFunctionUnsignedSigmoidProb: 0,
    activationFunctionSignedGaussProb: 1,
    activationFunctionSignedSineProb: 1,
    activationFunctionLinearProb: 1,
    maxWeight: 3,
    minWeight: -3,
    compatThreshold: 3,
    compatThresholdModifier: 0.3,
    disjointCoeff: 1,
    excessCoeff: 1,
    weightDiffCoeff: 1,
  }),
);

/** The stander experiments: max weight 4, compatibility threshold 2. */
export const THESIS_STANDER_NEAT_SETTINGS: Readonly<NeatSettings> = Object.freeze(
  makeNeatSettings({ maxWeight: 4, minWeight: -4, compatThreshold: 2 }, THESIS_NEAT_SETTINGS),
);

/**
 * XOR: MultiNEAT's shipped python XOR example (steep unsigned sigmoid A = 4.9, roulette mutation
 * dominated by link additions with fresh weights in [-8, 8], no crossover) at population 150, with
 * four changes found by 100-run batches on seeds 7 and 11 (seed 1 is the reported one): neuron
 * additions 0.001 -> 0.03, survival 0.2 -> 0.4, species 2..10 -> 4..8, starting threshold 2 -> 1.
 */
export const XOR_NEAT_SETTINGS: Readonly<NeatSettings> = Object.freeze(
  makeNeatSettings({
    populationSize: 150,
    dynamicCompatibility: true,
    normalizeGenomeSize: true,
    weightDiffCoeff: 0.1,
    compatThreshold: 1.0,
    youngAgeThreshold: 15,
    speciesMaxStagnation: 15,
    oldAgeThreshold: 35,
    minSpecies: 4,
    maxSpecies: 8,
    recurrentProb: 0,
    overallMutationRate: 1,
    mutateWeightsProb: 0.05,
    weightMutationMaxPower: 0.5,
    weightReplacementMaxPower: 8,
    mutateWeightsSevereProb: 0,
    weightMutationRate: 0.25,
    weightReplacementRate: 0.9,
    maxWeight: 8,
    minWeight: -8,
    mutateAddNeuronProb: 0.03,
    mutateAddLinkProb: 0.3,
    mutateRemLinkProb: 0,
    minActivationA: 4.9,
    maxActivationA: 4.9,
    activationFunctionUnsignedSigmoidProb: 1,
    crossoverRate: 0,
    multipointCrossoverRate: 0,
    survivalRate: 0.4,
    allowClones: true,
  }),
);

export { DEFAULT_NEAT_SETTINGS };
