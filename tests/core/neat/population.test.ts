import { describe, expect, it } from 'vitest';
import { Rng } from '../../../src/core/rng/rng';
import type { GenomeData } from '../../../src/core/neat/genome-types';
import { checkGenome } from '../../../src/core/neat/genome';
import { Population } from '../../../src/core/neat/population';
import { reproduce } from '../../../src/core/neat/reproduction';
import { allocateOffspring, type SpeciesRecord } from '../../../src/core/neat/species';
import { makeNeatSettings, type NeatSettings } from '../../../src/core/neat/settings';
import { THESIS_CPPN_INIT, THESIS_NEAT_SETTINGS } from '../../../src/core/neat/presets';
import { BUSY, INIT, context, evolvedGenomes, fitnessMap, toyFitness } from './helpers';

/** Length and FNV-1a hash of the JSON state after `run(7, 8)`; update only for an intended change. */
const GOLDEN: [number, number] = [80082, 3990014725];

const SMALL: NeatSettings = makeNeatSettings(
  { populationSize: 40, minSpecies: 3, maxSpecies: 6, eliteFraction: 0.1 },
  BUSY,
);

function step(pop: Population, f: (g: GenomeData) => number = toyFitness): void {
  pop.tell(fitnessMap(pop.genomes, f));
  pop.epoch();
}

function run(seed: number, generations: number, settings = SMALL): Population {
  const pop = Population.create(settings, INIT, new Rng(seed));
  for (let i = 0; i < generations; i++) step(pop);
  return pop;
}

describe('Population', () => {
  it('keeps its size, valid genomes and a species for every genome', () => {
    const pop = Population.create(SMALL, INIT, new Rng(1));
    for (let gen = 0; gen < 12; gen++) {
      expect(pop.genomes).toHaveLength(40);
      for (const g of pop.genomes) expect(checkGenome(g)).toEqual([]);
      const members = pop.species.flatMap((sp) => sp.members).sort((a, b) => a - b);
      expect(members).toEqual(pop.genomes.map((g) => g.id).sort((a, b) => a - b));
      step(pop);
    }
    expect(pop.generation).toBe(12);
  });

  it('gives the same genomes for the same seed, and different ones for another seed', () => {
    expect(JSON.stringify(run(7, 8).toJSON())).toBe(JSON.stringify(run(7, 8).toJSON()));
    expect(JSON.stringify(run(8, 8).genomes)).not.toBe(JSON.stringify(run(7, 8).genomes));
  });

  it('resumes from a JSON checkpoint exactly as an uninterrupted run (before and after tell)', () => {
    const straight = run(3, 10);
    const first = run(3, 5);
    const resumed = Population.fromJSON(JSON.parse(JSON.stringify(first.toJSON())));
    for (let i = 0; i < 5; i++) step(resumed);
    expect(JSON.stringify(resumed.toJSON())).toBe(JSON.stringify(straight.toJSON()));

    const told = run(3, 9);
    told.tell(fitnessMap(told.genomes));
    const copy = Population.fromJSON(JSON.parse(JSON.stringify(told.toJSON())));
    expect(copy.stats()).toEqual(told.stats());
    copy.epoch();
    told.epoch();
    expect(JSON.stringify(copy.toJSON())).toBe(JSON.stringify(told.toJSON()));
    expect(JSON.stringify(copy.toJSON())).toBe(JSON.stringify(straight.toJSON()));
  });

  it('never reuses an id: an id always names the same genes; new ids are fresh', () => {
    const pop = Population.create(SMALL, INIT, new Rng(4));
    const seen = new Map<number, string>();
    for (let gen = 0; gen < 10; gen++) {
      for (const g of pop.genomes) {
        const genes = JSON.stringify([g.neurons, g.links]);
        expect(seen.get(g.id) ?? genes).toBe(genes);
        seen.set(g.id, genes);
      }
      step(pop);
    }
  });

  it('elitism keeps the champion unchanged, under its id', () => {
    const pop = Population.create(makeNeatSettings({ eliteFraction: 0 }, SMALL), INIT, new Rng(5));
    for (let gen = 0; gen < 10; gen++) {
      pop.tell(fitnessMap(pop.genomes));
      const champion = pop.genomes.find((g) => g.id === pop.stats().bestGenomeId)!;
      pop.epoch();
      const kept = pop.genomes.find((g) => g.id === champion.id);
      expect(kept).toEqual(champion);
    }
  });

  it('the dynamic threshold brings the species count into [min, max] and keeps it there', () => {
    // slow structural drift, so the threshold (0.3 a generation) can catch up with the genomes
    const base = {
      populationSize: 60,
      minSpecies: 4,
      maxSpecies: 7,
      compatThresholdModifier: 0.3,
      mutateAddLinkProb: 0.05,
      mutateAddNeuronProb: 0.01,
      mutateRemLinkProb: 0,
      mutateRemSimpleNeuronProb: 0,
    };
    for (const start of [0.05, 6]) {
      const pop = Population.create(
        makeNeatSettings({ ...base, compatThreshold: start }, THESIS_NEAT_SETTINGS),
        INIT,
        new Rng(6),
      );
      const counts: number[] = [];
      for (let gen = 0; gen < 60; gen++) {
        counts.push(pop.species.length);
        step(pop);
      }
      expect(counts[0]).toBe(start < 1 ? 60 : 1); // it starts far outside the range
      const late = counts.slice(-30);
      const inRange = late.filter((c) => c >= 4 && c <= 7).length;
      expect(inRange, `species counts ${counts.join(',')}`).toBeGreaterThanOrEqual(20);
      expect(Math.min(...late)).toBeGreaterThanOrEqual(3);
      expect(Math.max(...late)).toBeLessThanOrEqual(9);
    }
  });

  it('moves the threshold by the modifier towards the range, never below its minimum', () => {
    const s = makeNeatSettings(
      {
        populationSize: 30,
        minSpecies: 40,
        maxSpecies: 50,
        compatThreshold: 0.5,
        compatThresholdModifier: 0.2,
        minCompatThreshold: 0.15,
      },
      BUSY,
    );
    const pop = Population.create(s, INIT, new Rng(16));
    step(pop);
    expect(pop.compatThreshold).toBeCloseTo(0.3, 12);
    step(pop);
    expect(pop.compatThreshold).toBe(0.15);
    const up = Population.create(
      makeNeatSettings({ minSpecies: 1, maxSpecies: 1, compatThreshold: 0 }, s),
      INIT,
      new Rng(16),
    );
    expect(up.species.length).toBeGreaterThan(1);
    step(up);
    expect(up.compatThreshold).toBeCloseTo(0.2, 12);
  });

  it('runs the thesis preset on the thesis CPPN: valid genomes, only the allowed activations', () => {
    const pop = Population.create(
      makeNeatSettings({ populationSize: 50 }, THESIS_NEAT_SETTINGS),
      THESIS_CPPN_INIT,
      new Rng(17),
    );
    for (let gen = 0; gen < 25; gen++) step(pop);
    const allowed = new Set([0, 6, 9, 11]); // signed sigmoid, signed gauss, signed sine, linear
    const all = pop.genomes;
    for (const g of all) {
      expect(checkGenome(g)).toEqual([]);
      for (const n of g.neurons.slice(7)) {
        expect(allowed.has(n.activation)).toBe(true);
        expect(n.a).toBeGreaterThanOrEqual(1);
        expect(n.a).toBeLessThanOrEqual(6);
      }
      expect(g.links.every((l) => l.weight >= -3 && l.weight <= 3)).toBe(true);
    }
    expect(all.some((g) => g.links.some((l) => l.recurrent))).toBe(true);
    expect(all.some((g) => g.neurons.length > 9)).toBe(true);
  });

  it('pins one run (golden determinism)', () => {
    const json = JSON.stringify(run(7, 8).toJSON());
    let h = 0x811c9dc5;
    for (let i = 0; i < json.length; i++) h = Math.imul(h ^ json.charCodeAt(i), 0x01000193) >>> 0;
    expect([json.length, h]).toEqual(GOLDEN);
  });

  it('draws the first weights in the initial range; left out it is [minWeight, maxWeight], as before it existed', () => {
    // the default is what the golden run above pins; naming the same range explicitly changes no draw
    expect('minInitialWeight' in SMALL || 'maxInitialWeight' in SMALL).toBe(false);
    const same = makeNeatSettings({ minInitialWeight: SMALL.minWeight, maxInitialWeight: SMALL.maxWeight }, SMALL);
    const a = run(7, 8).toJSON();
    const b = run(7, 8, same).toJSON();
    expect(JSON.stringify([b.genomes, b.rng, b.species])).toBe(JSON.stringify([a.genomes, a.rng, a.species]));

    const narrow = makeNeatSettings({ minInitialWeight: -0.5, maxInitialWeight: 0.25 }, SMALL);
    const pop = Population.create(narrow, INIT, new Rng(7));
    const weights = pop.genomes.flatMap((g) => g.links.map((l) => l.weight));
    expect(weights.every((w) => w >= -0.5 && w < 0.25)).toBe(true);
    expect(Math.min(...weights)).toBeLessThan(-0.45);
    expect(Math.max(...weights)).toBeGreaterThan(0.2);
    const wide = Population.create(SMALL, INIT, new Rng(7)).genomes.flatMap((g) => g.links.map((l) => l.weight));
    expect(Math.max(...wide.map(Math.abs))).toBeGreaterThan(1); // the narrow range is not the default's
    // a checkpoint keeps the range
    const resumed = Population.fromJSON(JSON.parse(JSON.stringify(pop.toJSON())));
    expect([resumed.settings.minInitialWeight, resumed.settings.maxInitialWeight]).toEqual([-0.5, 0.25]);
  });

  it('restart draws a fresh first generation from its own generator; generation, ids and best-ever go on', () => {
    const pop = run(3, 6);
    const before = new Set(pop.genomes.map((g) => g.id));
    const maxId = Math.max(...before);
    const best = pop.bestEver;
    expect(
      pop.genomes.some((g) => g.neurons.length > Population.create(SMALL, INIT, new Rng(3)).genomes[0]!.neurons.length),
    ).toBe(true);
    pop.restart();
    expect(pop.generation).toBe(6);
    expect(pop.genomes).toHaveLength(40);
    const fresh = Population.create(SMALL, INIT, new Rng(3)).genomes;
    for (const g of pop.genomes) {
      expect(checkGenome(g)).toEqual([]);
      expect(g.id).toBeGreaterThan(maxId);
      // The first generation's shape: the seed genome's neurons and links, new weights.
      expect(g.neurons.map((n) => n.id)).toEqual(fresh[0]!.neurons.map((n) => n.id));
      expect(g.links.map((l) => l.innovation)).toEqual(fresh[0]!.links.map((l) => l.innovation));
    }
    expect(pop.compatThreshold).toBe(SMALL.compatThreshold);
    expect(pop.bestEver).toEqual(best);
    const members = pop.species.flatMap((sp) => sp.members).sort((a, b) => a - b);
    expect(members).toEqual(pop.genomes.map((g) => g.id).sort((a, b) => a - b));
    // Reproducible: the same run restarted at the same point gives the same genomes, and a checkpoint resumes it.
    const again = run(3, 6);
    again.restart();
    expect(again.genomes).toEqual(pop.genomes);
    step(pop);
    const resumed = Population.fromJSON(JSON.parse(JSON.stringify(again.toJSON())));
    step(resumed);
    expect(resumed.toJSON()).toEqual(pop.toJSON());
    // Only between generations: a told generation is bred first.
    pop.tell(fitnessMap(pop.genomes, toyFitness));
    expect(() => pop.restart()).toThrow(/epoch/);
  });

  it('stats report best, mean, median and species', () => {
    const pop = Population.create(SMALL, INIT, new Rng(9));
    expect(() => pop.stats()).toThrow(/not been told/);
    const values = pop.genomes.map((_, i) => i + 1);
    pop.tell(new Map(pop.genomes.map((g, i) => [g.id, values[i]!])));
    const st = pop.stats();
    expect([st.best, st.mean, st.median, st.bestGenomeId]).toEqual([40, 20.5, 20.5, pop.genomes[39]!.id]);
    expect(st.species.reduce((n, sp) => n + sp.size, 0)).toBe(40);
    expect(st.speciesCount).toBe(pop.species.length);
  });

  it('tell rejects missing and non-finite fitness; epoch needs tell', () => {
    const pop = Population.create(SMALL, INIT, new Rng(10));
    expect(() => pop.epoch()).toThrow(/tell/);
    const partial = fitnessMap(pop.genomes);
    partial.delete(pop.genomes[3]!.id);
    partial.set(pop.genomes[5]!.id, Number.NaN);
    expect(() => pop.tell(partial)).toThrow(
      new RegExp(`genome ${pop.genomes[3]!.id}: no fitness.*genome ${pop.genomes[5]!.id}: fitness NaN`),
    );
  });

  it('keeps one innovation per link across the whole run (innovationsForever) and within a generation otherwise', () => {
    for (const forever of [true, false]) {
      const pop = Population.create(makeNeatSettings({ innovationsForever: forever }, SMALL), INIT, new Rng(11));
      const runWide = new Map<string, number>();
      for (let gen = 0; gen < 10; gen++) {
        const before = pop.toJSON().innovations.nextInnovation;
        step(pop);
        const thisGen = new Map<string, number>();
        const byInnovation = new Map<number, string>();
        for (const g of pop.genomes) {
          for (const l of g.links) {
            const key = `${l.from}>${l.to}`;
            expect(byInnovation.get(l.innovation) ?? key).toBe(key); // one innovation, one (from, to)
            byInnovation.set(l.innovation, key);
            if (l.innovation >= before) {
              expect(thisGen.get(key) ?? l.innovation).toBe(l.innovation);
              thisGen.set(key, l.innovation);
            }
            if (forever) {
              expect(runWide.get(key) ?? l.innovation).toBe(l.innovation);
              runWide.set(key, l.innovation);
            }
          }
        }
      }
    }
  });

  it('fromJSON lists problems and leaves nothing half-loaded', () => {
    const state = run(12, 2).toJSON() as unknown as Record<string, unknown>;
    const bad = JSON.parse(JSON.stringify(state));
    bad.extra = 1;
    bad.settings.populationSize = -3;
    bad.genomes[0].links.push({ innovation: 1e6, from: 424242, to: 5, weight: 1, recurrent: false });
    bad.version = 2;
    let message = '';
    try {
      Population.fromJSON(bad);
    } catch (err) {
      message = (err as Error).message;
    }
    expect(message).toMatch(/extra: unknown key/);
    expect(message).toMatch(/version/);
    expect(message).toMatch(/genomes\.0: links\[\d+\]: dangling source neuron 424242/);
    const settingsOnly = JSON.parse(JSON.stringify(state));
    settingsOnly.settings.populationSize = -3;
    settingsOnly.settings.bogus = true;
    expect(() => Population.fromJSON(settingsOnly)).toThrow(
      /settings\.populationSize[\s\S]*settings\.bogus: unknown setting/,
    );
  });
});

describe('reproduction', () => {
  function species(id: number, members: GenomeData[], extra: Partial<SpeciesRecord> = {}): SpeciesRecord {
    return {
      id,
      age: 3,
      gensNoImprovement: 0,
      bestFitness: -Infinity,
      representative: members[0]!,
      members: members.map((g) => g.id),
      ...extra,
    };
  }

  it('removes species stagnant for more than speciesMaxStagnation generations, except the best', () => {
    const s = makeNeatSettings({ populationSize: 30, speciesMaxStagnation: 5 }, BUSY);
    const { genomes, ctx } = evolvedGenomes(13, 30, 5, s);
    const fitness = new Map(genomes.map((g, i) => [g.id, i < 10 ? 50 : i < 20 ? 5 : 1]));
    let next = 1000;
    const input = (sp: SpeciesRecord[]) => ({
      settings: s,
      genomes,
      species: sp,
      fitness,
      ctx,
      nextGenomeId: () => next++,
    });
    const best = species(1, genomes.slice(0, 10), { gensNoImprovement: 9, bestFitness: 50 }); // stagnant but best
    const stale = species(2, genomes.slice(10, 20), { gensNoImprovement: 5, bestFitness: 5 }); // becomes 6 > 5
    const fresh = species(3, genomes.slice(20), { gensNoImprovement: 5, bestFitness: 0.5 }); // improves
    const out = reproduce(input([best, stale, fresh]));
    expect(out.candidates.map((c) => c.id)).toEqual([1, 3]);
    expect(out.candidates.map((c) => c.gensNoImprovement)).toEqual([10, 0]);
    expect(out.genomes).toHaveLength(30);
    const staleIds = new Set(stale.members);
    expect(out.genomes.some((g) => staleIds.has(g.id))).toBe(false);
    // at the limit itself a species survives
    const atLimit = reproduce(
      input([best, species(2, genomes.slice(10, 20), { gensNoImprovement: 4, bestFitness: 5 }), fresh]),
    );
    expect(atLimit.candidates.map((c) => c.id)).toEqual([1, 2, 3]);
  });

  it('shares offspring by adjusted fitness, with young-age boost and old-age factor', () => {
    expect(allocateOffspring([1, 1, 2], 8)).toEqual([2, 2, 4]);
    expect(allocateOffspring([1, 1, 1], 10)).toEqual([4, 3, 3]);
    expect(allocateOffspring([0, 0], 5)).toEqual([3, 2]);
    const s = makeNeatSettings(
      {
        populationSize: 40,
        youngAgeThreshold: 2,
        youngAgeFitnessBoost: 3,
        oldAgeThreshold: 10,
        oldAgePenalty: 0.5,
        eliteFraction: 0,
      },
      BUSY,
    );
    const { genomes, ctx } = evolvedGenomes(14, 30, 3, s);
    const fitness = new Map(genomes.map((g) => [g.id, 1]));
    let next = 1000;
    // ages after the epoch's increment: 1 (young, x3), 5 (plain), 11 (old, x0.5); sizes 10 each
    const sp = [
      species(1, genomes.slice(0, 10), { age: 0 }),
      species(2, genomes.slice(10, 20), { age: 4 }),
      species(3, genomes.slice(20), { age: 10 }),
    ];
    const out = reproduce({ settings: s, genomes, species: sp, fitness, ctx, nextGenomeId: () => next++ });
    expect(out.genomes).toHaveLength(40);
    // shares 3 : 1 : 0.5 of 40 -> 26.67, 8.89, 4.44 -> 27, 9, 4; each keeps its leader first
    const leaders = sp.map((r) => r.members[0]);
    const positions = leaders.map((id) => out.genomes.findIndex((g) => g.id === id));
    expect(positions).toEqual([0, 27, 36]);
  });

  it('without clones, no two children are identical', () => {
    const s = makeNeatSettings(
      {
        populationSize: 30,
        allowClones: false,
        crossoverRate: 0,
        mutateWeightsProb: 0,
        mutateAddLinkProb: 1,
        mutateAddNeuronProb: 0,
        mutateRemLinkProb: 0,
        mutateRemSimpleNeuronProb: 0,
        mutateActivationAProb: 0,
        mutateNeuronActivationTypeProb: 0,
        mutateNeuronBiasesProb: 0,
        mutateActivationBProb: 0,
        weightDiffCoeff: 0,
      },
      BUSY,
    );
    const { ctx, seed } = context(15, s);
    const parent = { ...seed, id: 0, links: seed.links.slice(0, 3) };
    let next = 1;
    const out = reproduce({
      settings: s,
      genomes: [parent],
      species: [species(1, [parent])],
      fitness: new Map([[0, 1]]),
      ctx,
      nextGenomeId: () => next++,
    });
    const shapes = out.genomes.map((g) => JSON.stringify(g.links.map((l) => l.innovation)));
    // more children than distinct one-link additions exist: the rest are clones of someone, the first ones distinct
    expect(new Set(shapes.slice(0, 8)).size).toBe(8);
  });
});
