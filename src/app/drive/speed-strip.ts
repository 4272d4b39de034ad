/**
 * The drive HUD's strip chart on a small 2D canvas: speed over the last seconds as a line, a
 * vertical mark at each switch (green into walk, orange into stand). Redrawn a few times a second.
 */
import type { SpeedHistory, SpeedMarkLike } from './speed-history';

const MARK_COLOURS: Record<string, string> = { walk: '#2f9e44', stand: '#e8590c' };

export interface SpeedStrip {
  readonly canvas: HTMLCanvasElement;
  draw(history: SpeedHistory, marks: readonly SpeedMarkLike[]): void;
}

export function createSpeedStrip(width = 260, height = 70): SpeedStrip {
  const canvas = document.createElement('canvas');
  const ratio = Math.min(2, window.devicePixelRatio || 1);
  canvas.width = Math.round(width * ratio);
  canvas.height = Math.round(height * ratio);
  canvas.style.width = `${width}px`;
  canvas.style.height = `${height}px`;
  canvas.className = 'speed-strip';
  const g = canvas.getContext('2d');
  if (!g) throw new Error('no 2D canvas context for the speed chart');

  return {
    canvas,
    draw(history, marks) {
      g.setTransform(ratio, 0, 0, ratio, 0, 0);
      g.clearRect(0, 0, width, height);
      g.fillStyle = 'rgb(255 255 255 / 0.6)';
      g.fillRect(0, 0, width, height);
      const t1 = history.newestTime;
      const t0 = t1 - history.span;
      const top = Math.max(1, Math.ceil(history.max() * 2) / 2);
      const x = (t: number): number => ((t - t0) / history.span) * (width - 2) + 1;
      const y = (v: number): number => height - 12 - (v / top) * (height - 20);
      // Scale line and label.
      g.strokeStyle = 'rgb(0 0 0 / 0.15)';
      g.beginPath();
      g.moveTo(0, y(top));
      g.lineTo(width, y(top));
      g.stroke();
      g.fillStyle = '#333';
      g.font = '10px system-ui, sans-serif';
      g.fillText(`${top.toFixed(1)} /s`, 3, y(top) + 10);
      g.fillText(`speed, last ${history.span} s`, 3, height - 2);
      for (const m of marks) {
        if (m.time < t0) continue;
        g.strokeStyle = MARK_COLOURS[m.slot] ?? '#555';
        g.beginPath();
        g.moveTo(x(m.time), 2);
        g.lineTo(x(m.time), height - 12);
        g.stroke();
      }
      g.strokeStyle = '#1c4f82';
      g.lineWidth = 1.5;
      g.beginPath();
      let first = true;
      history.forEach((t, v) => {
        if (first) g.moveTo(x(t), y(v));
        else g.lineTo(x(t), y(v));
        first = false;
      });
      g.stroke();
      g.lineWidth = 1;
    },
  };
}
