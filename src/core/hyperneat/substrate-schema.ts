/**
 * What a substrate in a file may hold (genome files, run settings, checkpoints): the schema both
 * validate with. Stricter than what the decoder accepts (substrateProblems in substrate.ts, which
 * follows MultiNEAT and pads mixed-dimension points with zeros): in a file, every point has the same
 * number of coordinates, no two nodes share a point (the CPPN could not tell them apart), and
 * coordinates stay within ±MAX_COORDINATE — beyond that a coordinate is a typo, not a layout.
 */
import { z } from 'zod';
import { ACTIVATION_COUNT } from '../cppn/activation';

export const MAX_COORDINATE = 1e6;

export const activationIdSchema = z
  .number()
  .int()
  .min(0)
  .max(ACTIVATION_COUNT - 1);

const point = z.array(z.number().min(-MAX_COORDINATE).max(MAX_COORDINATE)).min(1);

const LAYERS = ['inputs', 'hidden', 'outputs'] as const;

export const substrateSchema = z
  .object({
    inputs: z.array(point).min(1),
    hidden: z.array(point),
    outputs: z.array(point).min(1),
    links: z
      .object({
        inputHidden: z.boolean(),
        inputOutput: z.boolean(),
        hiddenHidden: z.boolean(),
        hiddenOutput: z.boolean(),
        outputHidden: z.boolean(),
        outputOutput: z.boolean(),
        loopedHidden: z.boolean(),
        loopedOutput: z.boolean(),
      })
      .strict(),
    hiddenActivation: activationIdSchema,
    outputActivation: activationIdSchema,
    maxWeight: z.number().positive(),
    symmetry: z.literal('bilateral').optional(),
  })
  .strict()
  .superRefine((s, ctx) => {
    // The odd points out are those off the most common dimension (a typo is rarely the majority).
    const counts = new Map<number, number>();
    for (const name of LAYERS) for (const p of s[name]) counts.set(p.length, (counts.get(p.length) ?? 0) + 1);
    const [dims, count] = [...counts].reduce((a, b) => (b[1] > a[1] ? b : a));
    const seen = new Map<string, string>();
    for (const name of LAYERS) {
      s[name].forEach((p, i) => {
        const at = `${name}[${i}]`;
        if (p.length !== dims) {
          ctx.addIssue({
            code: 'custom',
            path: [name, i],
            message: `has ${p.length} coordinates where ${count} other points have ${dims}: every point needs the same number`,
          });
          return;
        }
        const key = p.join(',');
        const first = seen.get(key);
        if (first !== undefined)
          ctx.addIssue({ code: 'custom', path: [name, i], message: `the same point as ${first} ([${key}])` });
        else seen.set(key, at);
      });
    }
  });
