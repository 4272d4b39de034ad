/**
 * An image strip of a run, like the thesis's figure series: N frames at evenly spaced simulated
 * times, each with its time written on it, composed side by side (wrapping into rows) on one
 * canvas. The caller steps and renders the simulation (`frameAt`); this only collects and lays out.
 */
export interface StripOptions {
  /** Frames in the strip. */
  frames: number;
  /** Simulated seconds between frames. */
  every: number;
  /** Frames per row. */
  columns: number;
  /** Width of one frame in the strip, px (height follows the source's aspect). */
  frameWidth: number;
  title: string;
}

export const DEFAULT_STRIP: StripOptions = { frames: 8, every: 1, columns: 4, frameWidth: 320, title: '' };

/** The simulated times of the frames: every, 2·every, ... (the first after `start`). */
export function stripTimes(start: number, o: Pick<StripOptions, 'frames' | 'every'>): number[] {
  return Array.from({ length: o.frames }, (_, i) => start + (i + 1) * o.every);
}

/**
 * `frameAt(t)` must advance the simulation to time t and render it onto `source`; it is awaited,
 * so it may yield to the page between frames.
 */
export async function composeImageStrip(
  source: HTMLCanvasElement,
  times: readonly number[],
  frameAt: (t: number) => Promise<void>,
  o: StripOptions,
): Promise<HTMLCanvasElement> {
  const w = o.frameWidth;
  const h = Math.max(1, Math.round((w * source.height) / Math.max(1, source.width)));
  const cols = Math.max(1, Math.min(o.columns, times.length));
  const rows = Math.ceil(times.length / cols);
  const titleH = o.title ? 26 : 0;
  const out = document.createElement('canvas');
  out.width = cols * w;
  out.height = rows * h + titleH;
  const g = out.getContext('2d');
  if (!g) throw new Error('no 2D canvas context for the image strip');
  g.fillStyle = '#fff';
  g.fillRect(0, 0, out.width, out.height);
  if (o.title) {
    g.fillStyle = '#222';
    g.font = '15px system-ui, sans-serif';
    g.fillText(o.title, 8, 18);
  }
  for (let i = 0; i < times.length; i++) {
    await frameAt(times[i]!);
    const x = (i % cols) * w;
    const y = titleH + Math.floor(i / cols) * h;
    g.drawImage(source, x, y, w, h);
    g.strokeStyle = '#fff';
    g.strokeRect(x + 0.5, y + 0.5, w - 1, h - 1);
    const label = `t = ${times[i]!.toFixed(2)} s`;
    g.font = 'bold 14px system-ui, sans-serif';
    g.fillStyle = 'rgb(0 0 0 / 0.55)';
    g.fillRect(x + 6, y + 6, g.measureText(label).width + 10, 20);
    g.fillStyle = '#fff';
    g.fillText(label, x + 11, y + 21);
  }
  return out;
}
