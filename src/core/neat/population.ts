/**
 * A NEAT population for an evolution loop that evaluates elsewhere:
 *
 *   const pop = Population.create(settings, init, rng);
 *   for (;;) { pop.tell(await evaluate(pop.genomes)); pop.epoch(); }
 *
 * `genomes` is the generation awaiting evaluation (ids are stable genetic identities; an elite
 * carried over unchanged keeps its id, every changed child gets a new one). The whole state,
 * RNG included, round-trips through plain JSON, so a checkpoint resumes exactly.
 */
import { sortedMedian } from '../math/median';
import { Rng } from '../rng/rng';
import type { GenomeData } from './genome-types';
import { cloneGenome, createInitialGenome, type GenomeInit } from './genome';
import { InnovationDb } from './innovation';
import { mutateActivationA, type MutationContext } from './mutation';
import { compatibilityDistance } from './distance';
import { reproduce } from './reproduction';
import { speciate, type SpeciesRecord } from './species';
import { initialWeightRange, makeNeatSettings, type NeatSettings } from './settings';
import { parsePopulationState, POPULATION_FORMAT, type PopulationState } from './population-state';

export interface SpeciesStats {
  id: number;
  size: number;
  age: number;
  gensNoImprovement: number;
  bestFitness: number;
}

export interface PopulationStats {
  generation: number;
  best: number;
  mean: number;
  median: number;
  bestGenomeId: number;
  compatThreshold: number;
  speciesCount: number;
  species: SpeciesStats[];
}

export interface BestGenome {
  genome: GenomeData;
  fitness: number;
  generation: number;
}

export class Population {
  private constructor(
    private _settings: NeatSettings,
    readonly init: GenomeInit,
    private readonly rng: Rng,
    private readonly db: InnovationDb,
    private _generation: number,
    private _genomes: GenomeData[],
    private _species: SpeciesRecord[],
    private _compatThreshold: number,
    private nextGenomeId: number,
    private nextSpeciesId: number,
    private fitness: Map<number, number> | null,
    private _bestEver: BestGenome | null,
  ) {}

  /** A first generation: the seed genome copied populationSize times, weights drawn in the initial range. */
  static create(settings: NeatSettings, init: GenomeInit, rng: Rng): Population {
    const s = makeNeatSettings(settings);
    const db = InnovationDb.forGenome(createInitialGenome(init, s));
    const pop = new Population(s, { ...init }, rng, db, 0, [], [], s.compatThreshold, 0, 1, null, null);
    pop.drawFirstGeneration();
    return pop;
  }

  /**
   * Starts the search over: the generation awaiting evaluation becomes a fresh first generation,
   * drawn as create draws one (from this population's generator, so a restart is as reproducible
   * as the run). The generation count, genome and species ids, innovations and the best genome so
   * far go on: a restart is a new search in the same run, not a new run.
   */
  restart(): void {
    if (this.fitness) throw new Error('Population.restart: breed (epoch) the told generation first');
    this._compatThreshold = this._settings.compatThreshold;
    this.drawFirstGeneration();
  }

  private drawFirstGeneration(): void {
    const s = this._settings;
    const seed = createInitialGenome(this.init, s);
    const [lowWeight, highWeight] = initialWeightRange(s);
    const ctx = this.mutationContext();
    const genomes: GenomeData[] = [];
    for (let i = 0; i < s.populationSize; i++) {
      for (let attempt = 0; ; attempt++) {
        const g = cloneGenome(seed, this.nextGenomeId);
        for (const l of g.links) l.weight = this.rng.uniform(lowWeight, highWeight);
        mutateActivationA(g, ctx);
        const clone =
          !s.allowClones && genomes.some((o) => compatibilityDistance(g, o, s) < s.minDeltaCompatEqualGenomes);
        if (!clone || attempt >= 1000) {
          genomes.push(g);
          this.nextGenomeId++;
          break;
        }
      }
    }
    this._genomes = genomes;
    this._species = speciate(genomes, [], this._compatThreshold, s, () => this.nextSpeciesId++);
  }

  get generation(): number {
    return this._generation;
  }

  /** The generation awaiting evaluation. Treat as read-only. */
  get genomes(): readonly GenomeData[] {
    return this._genomes;
  }

  get species(): readonly SpeciesRecord[] {
    return this._species;
  }

  get compatThreshold(): number {
    return this._compatThreshold;
  }

  /** The fittest genome told so far, over all generations. */
  get bestEver(): BestGenome | null {
    return this._bestEver;
  }

  /**
   * Forgets the fittest genome so far: for a run that goes on under a new fitness (a training
   * stage with a longer episode), whose scores do not compare with the old ones.
   */
  forgetBestEver(): void {
    this._bestEver = null;
  }

  /** Whether the current generation has been told its fitness. */
  get evaluated(): boolean {
    return this.fitness !== null;
  }

  /** Records the fitness of every genome of the current generation (finite numbers; higher is better). */
  tell(fitnessById: ReadonlyMap<number, number>): void {
    const problems: string[] = [];
    const fitness = new Map<number, number>();
    for (const g of this._genomes) {
      const f = fitnessById.get(g.id);
      if (f === undefined) problems.push(`genome ${g.id}: no fitness`);
      else if (!Number.isFinite(f)) problems.push(`genome ${g.id}: fitness ${f} is not finite`);
      else fitness.set(g.id, f);
    }
    if (problems.length > 0)
      throw new Error(
        `Population.tell: ${problems.slice(0, 10).join('; ')}${problems.length > 10 ? ` (and ${problems.length - 10} more)` : ''}`,
      );
    this.fitness = fitness;
    for (const g of this._genomes) {
      const f = fitness.get(g.id)!;
      if (!this._bestEver || f > this._bestEver.fitness)
        this._bestEver = { genome: cloneGenome(g), fitness: f, generation: this._generation };
    }
  }

  /** Breeds the next generation from the told one. */
  epoch(): void {
    if (!this.fitness) throw new Error("Population.epoch: call tell() with this generation's fitness first");
    const s = this.settings;
    if (s.dynamicCompatibility && this._generation % s.compatThreshChangeIntervalGenerations === 0) {
      if (this._species.length > s.maxSpecies) this._compatThreshold += s.compatThresholdModifier;
      else if (this._species.length < s.minSpecies) this._compatThreshold -= s.compatThresholdModifier;
      if (this._compatThreshold < s.minCompatThreshold) this._compatThreshold = s.minCompatThreshold;
    }
    const result = reproduce({
      settings: s,
      genomes: this._genomes,
      species: this._species,
      fitness: this.fitness,
      ctx: this.mutationContext(),
      nextGenomeId: () => this.nextGenomeId++,
    });
    this._genomes = result.genomes;
    this._species = speciate(result.genomes, result.candidates, this._compatThreshold, s, () => this.nextSpeciesId++);
    if (!s.innovationsForever) this.db.flush();
    this._generation++;
    this.fitness = null;
  }

  /** Fitness statistics and species of the told generation. */
  stats(): PopulationStats {
    if (!this.fitness) throw new Error('Population.stats: the current generation has not been told its fitness');
    const fitness = this.fitness;
    const values = this._genomes.map((g) => fitness.get(g.id)!);
    const sorted = [...values].sort((a, b) => a - b);
    let bestIdx = 0;
    values.forEach((v, i) => {
      if (v > values[bestIdx]!) bestIdx = i;
    });
    return {
      generation: this._generation,
      best: values[bestIdx]!,
      mean: values.reduce((a, b) => a + b, 0) / values.length,
      median: sortedMedian(sorted) ?? Number.NaN,
      bestGenomeId: this._genomes[bestIdx]!.id,
      compatThreshold: this._compatThreshold,
      speciesCount: this._species.length,
      species: this._species.map((sp) => ({
        id: sp.id,
        size: sp.members.length,
        age: sp.age,
        gensNoImprovement: sp.gensNoImprovement,
        bestFitness: Math.max(sp.bestFitness, ...sp.members.map((id) => fitness.get(id)!)),
      })),
    };
  }

  /** The complete state as plain JSON data (deep copies). */
  toJSON(): PopulationState {
    return JSON.parse(
      JSON.stringify({
        format: POPULATION_FORMAT,
        version: 1,
        settings: this.settings,
        init: this.init,
        generation: this._generation,
        rng: this.rng.getState(),
        compatThreshold: this._compatThreshold,
        nextGenomeId: this.nextGenomeId,
        nextSpeciesId: this.nextSpeciesId,
        innovations: this.db.toJSON(),
        genomes: this._genomes,
        fitness: this.fitness ? [...this.fitness] : null,
        species: this._species.map((sp) => ({
          ...sp,
          bestFitness: Number.isFinite(sp.bestFitness) ? sp.bestFitness : null,
        })),
        bestEver: this._bestEver,
      }),
    ) as PopulationState;
  }

  /** Restores a population saved by toJSON (validated; throws listing the problems). */
  static fromJSON(data: unknown): Population {
    const st = parsePopulationState(data);
    return new Population(
      makeNeatSettings(st.settings),
      st.init,
      Rng.fromState(st.rng),
      InnovationDb.fromJSON(st.innovations),
      st.generation,
      st.genomes,
      st.species.map((sp) => ({ ...sp, bestFitness: sp.bestFitness ?? -Infinity })),
      st.compatThreshold,
      st.nextGenomeId,
      st.nextSpeciesId,
      st.fitness ? new Map(st.fitness) : null,
      st.bestEver,
    );
  }

  get settings(): NeatSettings {
    return this._settings;
  }

  /**
   * Other breeding settings from the next reproduction on (a training stage's): the genomes,
   * species and generator stay as they are. The population size cannot change.
   */
  changeSettings(next: NeatSettings): void {
    const s = makeNeatSettings(next);
    if (s.populationSize !== this._settings.populationSize)
      throw new Error(`the population size cannot change (${this._settings.populationSize} to ${s.populationSize})`);
    this._settings = s;
  }

  private mutationContext(): MutationContext {
    return { settings: this.settings, db: this.db, rng: this.rng, hiddenActivation: this.init.hiddenActivation };
  }
}
