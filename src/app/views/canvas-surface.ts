/**
 * A canvas that follows its CSS box and the device pixel ratio: a ResizeObserver keeps the
 * backing store at CSS size × devicePixelRatio and tells the view to lay out again. Shared by the
 * substrate and CPPN views. Drawing code works in CSS pixels (the transform carries the ratio).
 */
export class CanvasSurface {
  width = 0;
  height = 0;
  dpr = 1;
  private readonly observer: ResizeObserver | null;

  constructor(
    readonly canvas: HTMLCanvasElement,
    private readonly onResize: () => void,
    private readonly fallbackAspect = 0.45,
  ) {
    if (!canvas.style.display) canvas.style.display = 'block';
    if (!canvas.style.width) canvas.style.width = '100%';
    this.observer = typeof ResizeObserver === 'undefined' ? null : new ResizeObserver(() => this.onResize());
    this.observer?.observe(canvas);
  }

  /**
   * Re-measures: 'hidden' when the canvas has no box (display: none, a closed panel: nothing to
   * draw), 'changed' when the size or pixel ratio changed (the backing store was reset), else 'same'.
   */
  measure(): 'hidden' | 'changed' | 'same' {
    const dpr = (typeof window !== 'undefined' && window.devicePixelRatio) || 1;
    const w = this.canvas.clientWidth;
    let h = this.canvas.clientHeight;
    if (w === 0) return 'hidden';
    if (h < 10 && !this.canvas.style.height) {
      // no height from CSS: pick one from the width (and keep it, so layout does not feed back)
      h = Math.round(w * this.fallbackAspect);
      this.canvas.style.height = `${h}px`;
    }
    if (h === 0) return 'hidden';
    if (w === this.width && h === this.height && dpr === this.dpr) return 'same';
    this.width = w;
    this.height = h;
    this.dpr = dpr;
    this.canvas.width = Math.round(w * dpr);
    this.canvas.height = Math.round(h * dpr);
    return 'changed';
  }

  /** An offscreen canvas of the same backing size, drawn in CSS pixels. */
  layer(existing?: HTMLCanvasElement): HTMLCanvasElement {
    const c = existing ?? this.canvas.ownerDocument.createElement('canvas');
    c.width = this.canvas.width;
    c.height = this.canvas.height;
    const g = c.getContext('2d')!;
    g.setTransform(this.dpr, 0, 0, this.dpr, 0, 0);
    return c;
  }

  context(): CanvasRenderingContext2D {
    const g = this.canvas.getContext('2d');
    if (!g) throw new Error('this browser gives no 2D canvas context');
    g.setTransform(this.dpr, 0, 0, this.dpr, 0, 0);
    return g;
  }

  /** Pointer position in CSS pixels of the canvas. */
  pointer(e: PointerEvent | MouseEvent): { x: number; y: number } {
    const r = this.canvas.getBoundingClientRect();
    return { x: e.clientX - r.left, y: e.clientY - r.top };
  }

  destroy(): void {
    this.observer?.disconnect();
  }
}

export const VIEW_FONT = 'system-ui, -apple-system, "Segoe UI", sans-serif';
