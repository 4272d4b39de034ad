/**
 * A run's SUPG switch (docs/supg.md): `supg` is absent or false (no SUPGs, the default), true (the
 * SUPG defaults: the 40 joints, foot-contact trigger) or an object of SUPG settings. Stored with
 * every key filled in, and only when on, so a run without SUPGs keeps its settings, logs,
 * checkpoints and champion files byte for byte.
 */
import { supgSettingsSchema, type SupgSettings } from '../core/hyperneat/supg-settings';
import { formatIssues } from '../core/validation/issues';

/** The SUPG part of run settings (and of genome files): present only when on. */
export interface SupgRunSettings {
  supg?: SupgSettings;
}

/** Parses `supg` of raw run settings; problems are named by field. */
export function parseSupgRunSettings(raw: { supg?: unknown }): { settings: SupgRunSettings; problems: string[] } {
  const v = raw.supg;
  if (v === undefined || v === false) return { settings: {}, problems: [] };
  if (v !== true && (v === null || typeof v !== 'object' || Array.isArray(v)))
    return {
      settings: {},
      problems: [`supg: expected true, false or an object of SUPG settings, got ${JSON.stringify(v)}`],
    };
  const r = supgSettingsSchema.safeParse(v === true ? {} : v);
  if (!r.success) return { settings: {}, problems: formatIssues(r.error, 'supg', { unknownKey: 'unknown setting' }) };
  return { settings: { supg: r.data }, problems: [] };
}
