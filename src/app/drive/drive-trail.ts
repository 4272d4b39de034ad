/**
 * The drive HUD's top-down trail on a small 2D canvas: the path over the last minute, centred on
 * the spider, seen from above with the spawn heading (+z) up — so the spider's left (+x) is drawn
 * on the left — an arrow for the way the body faces and a dashed line for the heading it is asked
 * for while a turn is commanded; under it, a course's line when one is being driven. The scale
 * grows to keep the whole path (and the course) in view.
 */
import type { TrailHistory } from './trail-history';

export interface TrailView {
  readonly canvas: HTMLCanvasElement;
  /**
   * `heading` and `commanded` in radians (counter-clockwise seen from above); commanded null: none.
   * `course`: a course line as (x, z) pairs, or null.
   */
  draw(
    trail: TrailHistory,
    now: number,
    x: number,
    z: number,
    heading: number,
    commanded: number | null,
    course?: Float64Array | null,
  ): void;
}

/** Half the span of ground the view shows at least (units). */
const MIN_HALF = 2;

export function createTrailView(size = 96): TrailView {
  const canvas = document.createElement('canvas');
  const ratio = Math.min(2, window.devicePixelRatio || 1);
  canvas.width = canvas.height = Math.round(size * ratio);
  canvas.style.width = canvas.style.height = `${size}px`;
  canvas.className = 'trail-view';
  canvas.id = 'hud-trail';
  canvas.setAttribute('role', 'img');
  canvas.setAttribute('aria-label', 'path seen from above');
  const g = canvas.getContext('2d');
  if (!g) throw new Error('no 2D canvas context for the trail');
  const c = size / 2;

  return {
    canvas,
    draw(trail, now, x0, z0, heading, commanded, course = null) {
      let half = MIN_HALF;
      trail.forEach(now, (x, z) => {
        half = Math.max(half, Math.abs(x - x0) * 1.1, Math.abs(z - z0) * 1.1);
      });
      if (course)
        for (let i = 0; i < course.length; i += 2)
          half = Math.max(half, Math.abs(course[i]! - x0) * 1.1, Math.abs(course[i + 1]! - z0) * 1.1);
      const k = (c - 4) / half;
      // Seen from above with +z up, +x (the spider's left) is on the left of the picture.
      const px = (x: number): number => c - (x - x0) * k;
      const py = (z: number): number => c - (z - z0) * k;
      g.setTransform(ratio, 0, 0, ratio, 0, 0);
      g.clearRect(0, 0, size, size);
      g.fillStyle = 'rgb(255 255 255 / 0.6)';
      g.fillRect(0, 0, size, size);
      // A grid line every 1, 5 or 25 units, whichever leaves a few on screen.
      const step = half > 12 ? 25 : half > 3 ? 5 : 1;
      g.strokeStyle = 'rgb(0 0 0 / 0.1)';
      g.beginPath();
      for (let v = Math.ceil((x0 - half) / step) * step; v <= x0 + half; v += step) {
        g.moveTo(px(v), 0);
        g.lineTo(px(v), size);
      }
      for (let v = Math.ceil((z0 - half) / step) * step; v <= z0 + half; v += step) {
        g.moveTo(0, py(v));
        g.lineTo(size, py(v));
      }
      g.stroke();
      if (course && course.length >= 4) {
        g.strokeStyle = 'rgb(46 125 50 / 0.8)';
        g.lineWidth = 2;
        g.setLineDash([4, 2]);
        g.beginPath();
        g.moveTo(px(course[0]!), py(course[1]!));
        for (let i = 2; i < course.length; i += 2) g.lineTo(px(course[i]!), py(course[i + 1]!));
        g.stroke();
        g.setLineDash([]);
      }
      g.strokeStyle = '#1c4f82';
      g.lineWidth = 1.5;
      g.beginPath();
      let first = true;
      trail.forEach(now, (x, z) => {
        if (first) g.moveTo(px(x), py(z));
        else g.lineTo(px(x), py(z));
        first = false;
      });
      g.lineTo(c, c);
      g.stroke();
      // Direction (x, z) = (sin yaw, cos yaw): yaw 0 points up, a left turn (yaw > 0) leans left.
      const ray = (yaw: number, length: number): void => {
        g.beginPath();
        g.moveTo(c, c);
        g.lineTo(c - Math.sin(yaw) * length, c - Math.cos(yaw) * length);
        g.stroke();
      };
      if (commanded !== null) {
        g.strokeStyle = '#e8590c';
        g.setLineDash([3, 3]);
        ray(commanded, c - 6);
        g.setLineDash([]);
      }
      g.strokeStyle = '#1f2428';
      g.lineWidth = 2;
      ray(heading, 14);
      g.fillStyle = '#1f2428';
      g.beginPath();
      g.arc(c, c, 3, 0, Math.PI * 2);
      g.fill();
      g.lineWidth = 1;
      g.font = '10px system-ui, sans-serif';
      g.fillText(`${step} u grid`, 3, size - 3);
    },
  };
}
