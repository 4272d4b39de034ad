/**
 * The evolve view's plot data, from the run's generation records: fitness (best, mean, median) per
 * generation, and species sizes stacked (each species' band sits on the ones before it), plus the
 * same data as CSV. DOM-free, so the arithmetic is tested without a browser.
 */
export interface GenerationPoint {
  generation: number;
  best: number;
  mean: number;
  median: number;
  /** [species id, size] per species. */
  species: readonly (readonly [number, number])[];
}

export interface FitnessSeries {
  x: number[];
  best: number[];
  mean: number[];
  median: number[];
}

export interface SpeciesStack {
  x: number[];
  /** Species ids, in order of first appearance. */
  ids: number[];
  /** sizes[k][i]: species ids[k] in generation i (0 when it did not exist). */
  sizes: number[][];
  /** tops[k][i]: sum of sizes[0..k][i] — where band k's top edge is. */
  tops: number[][];
}

export function fitnessSeries(records: readonly GenerationPoint[]): FitnessSeries {
  return {
    x: records.map((r) => r.generation),
    best: records.map((r) => r.best),
    mean: records.map((r) => r.mean),
    median: records.map((r) => r.median),
  };
}

export function speciesStack(records: readonly GenerationPoint[]): SpeciesStack {
  const ids: number[] = [];
  const index = new Map<number, number>();
  for (const r of records) {
    for (const [id] of r.species) {
      if (!index.has(id)) {
        index.set(id, ids.length);
        ids.push(id);
      }
    }
  }
  const sizes = ids.map(() => records.map(() => 0));
  records.forEach((r, i) => {
    for (const [id, size] of r.species) sizes[index.get(id)!]![i] = size;
  });
  const tops: number[][] = [];
  sizes.forEach((row, k) => tops.push(row.map((v, i) => v + (k > 0 ? tops[k - 1]![i]! : 0))));
  return { x: records.map((r) => r.generation), ids, sizes, tops };
}

function csvNumber(v: number): string {
  return Number.isFinite(v) ? String(v) : '';
}

export function fitnessCsv(records: readonly GenerationPoint[]): string {
  const lines = ['generation,best,mean,median'];
  for (const r of records) lines.push([r.generation, r.best, r.mean, r.median].map(csvNumber).join(','));
  return `${lines.join('\n')}\n`;
}

/** One row per generation, one column per species (its size; 0 when absent). */
export function speciesCsv(records: readonly GenerationPoint[]): string {
  const s = speciesStack(records);
  const lines = [['generation', ...s.ids.map((id) => `species_${id}`)].join(',')];
  s.x.forEach((g, i) => lines.push([g, ...s.sizes.map((row) => row[i]!)].join(',')));
  return `${lines.join('\n')}\n`;
}
