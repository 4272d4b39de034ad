/** Colours shared by the canvas views: a dark ground, orange for positive, blue for negative. */
export const VIEW_COLORS = {
  background: '#0f1419',
  panel: '#161e26',
  panelBorder: '#2a3642',
  text: '#d3dce4',
  mutedText: '#8796a5',
  positive: [255, 150, 50] as const,
  negative: [60, 165, 255] as const,
  neutral: [46, 55, 64] as const,
  nodeOutline: '#66788a',
  highlight: '#ffffff',
} as const;

export type Rgb = readonly [number, number, number];

export function rgba(c: Rgb, a: number): string {
  return `rgba(${c[0]},${c[1]},${c[2]},${Math.round(a * 1000) / 1000})`;
}

/**
 * `steps + 1` fills for values −1..1 (neutral at 0), precomputed so a frame builds no strings:
 * index with activationFillIndex.
 */
export function activationFills(steps = 200): string[] {
  const out: string[] = [];
  for (let i = 0; i <= steps; i++) {
    const v = (i / steps) * 2 - 1;
    const to = v >= 0 ? VIEW_COLORS.positive : VIEW_COLORS.negative;
    const t = Math.abs(v);
    const mix = (k: number): number => Math.round(VIEW_COLORS.neutral[k]! + (to[k]! - VIEW_COLORS.neutral[k]!) * t);
    out.push(`rgb(${mix(0)},${mix(1)},${mix(2)})`);
  }
  return out;
}

/** Index into activationFills(steps) for a value (clamped to [−1, 1]; NaN → neutral). */
export function activationFillIndex(v: number, steps = 200): number {
  if (!(v === v)) return steps / 2;
  const c = v < -1 ? -1 : v > 1 ? 1 : v;
  return Math.round(((c + 1) / 2) * steps);
}

export function formatCount(n: number): string {
  return n.toLocaleString('en-US');
}
