/**
 * The trainer's `--method`, `--search` and `--supg`: which decoder turns a CPPN into a controller
 * (docs/es-hyperneat.md), what selection rewards (docs/novelty.md) and whether the CPPN paints
 * SUPG outputs (docs/supg.md). Each flag, when given, replaces what --settings or --recipe say;
 * their own settings blocks (`esHyperneat`, `novelty`, a `supg` object) come from the settings
 * file or take their defaults. Absent, a run is as before.
 */
import { DECODE_METHODS } from '../core/hyperneat/network-decoder';
import { SEARCH_MODES } from '../core/novelty/combine';
import type { RunSettingsOverrides } from '../evolution/run-settings';
import { UsageError } from './args';

export const METHOD_SEARCH_USAGE = `  --method M       ${DECODE_METHODS.join('|')}: the thesis's fixed hidden grid (default), or hidden neurons
                   placed where the CPPN's pattern varies (settings: "esHyperneat" in --settings)
  --search S       ${SEARCH_MODES.join('|')}: what selection rewards (default objective;
                   settings: "novelty" in --settings; docs/novelty.md)
  --supg           single-unit pattern generators: the CPPN paints each joint's output over time,
                   restarted when its leg's foot touches down (settings: "supg": {…} in --settings;
                   docs/supg.md)`;

function choice(name: string, value: string | boolean | undefined, choices: readonly string[]): string | undefined {
  if (value === undefined) return undefined;
  if (typeof value !== 'string' || !choices.includes(value))
    throw new UsageError(`--${name} must be one of ${choices.join(', ')}, got '${String(value)}'`);
  return value;
}

/**
 * The overrides --method, --search and --supg make (none when absent). --supg keeps a settings
 * file's `supg` object (its SUPG settings) and otherwise turns the defaults on.
 */
export function methodSearchOverrides(
  values: {
    method?: string | boolean;
    search?: string | boolean;
    supg?: string | boolean;
  },
  fromFile: Pick<RunSettingsOverrides, 'supg'> = {},
): Pick<RunSettingsOverrides, 'method' | 'search' | 'supg'> {
  const method = choice('method', values.method, DECODE_METHODS);
  const search = choice('search', values.search, SEARCH_MODES);
  const file = fromFile.supg;
  const supg = values.supg === true ? (typeof file === 'object' && file !== null ? file : true) : undefined;
  return {
    ...(method !== undefined ? { method } : {}),
    ...(search !== undefined ? { search } : {}),
    ...(supg !== undefined ? { supg } : {}),
  };
}
