/**
 * Rendering quality: what a frame costs on the GPU (and, with a software rasteriser, on the CPU).
 * 'high' is the default look; 'low' renders at pixel ratio 1 without shadows or antialiasing, for
 * slow machines and the frame-time benchmark. Chosen by `?quality=low|high` in the page's URL.
 */
export type QualityName = 'low' | 'high';

export interface Quality {
  name: QualityName;
  /** Upper bound on the device pixel ratio the canvas renders at. */
  maxPixelRatio: number;
  shadows: boolean;
  antialias: boolean;
}

export const QUALITIES: Readonly<Record<QualityName, Quality>> = {
  high: { name: 'high', maxPixelRatio: 2, shadows: true, antialias: true },
  low: { name: 'low', maxPixelRatio: 1, shadows: false, antialias: false },
};

/** The quality named in a URL query string ('high' when absent or unknown). */
export function readQuality(search: string): Quality {
  const name = new URLSearchParams(search).get('quality');
  return name === 'low' ? QUALITIES.low : QUALITIES.high;
}
