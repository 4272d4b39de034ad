/**
 * The WebGL canvas: renderer settings (shadows, colour management, pixel ratio capped at 2 so a
 * 4K laptop does not render four times the pixels it needs) and resizing with its container.
 */
import * as THREE from 'three';
import { QUALITIES, type Quality } from '../quality';

export interface Viewport {
  readonly renderer: THREE.WebGLRenderer;
  readonly canvas: HTMLCanvasElement;
  /** Called with the new aspect ratio whenever the container changes size. */
  onResize(listener: (aspect: number) => void): void;
  render(scene: THREE.Scene, camera: THREE.Camera): void;
  dispose(): void;
}

export function createViewport(container: HTMLElement, quality: Quality = QUALITIES.high): Viewport {
  const MAX_PIXEL_RATIO = quality.maxPixelRatio;
  // preserveDrawingBuffer lets tests and "save image" read the canvas after a frame.
  const renderer = new THREE.WebGLRenderer({ antialias: quality.antialias, preserveDrawingBuffer: true });
  renderer.setPixelRatio(Math.min(window.devicePixelRatio || 1, MAX_PIXEL_RATIO));
  renderer.shadowMap.enabled = quality.shadows;
  renderer.shadowMap.type = THREE.PCFShadowMap;
  renderer.outputColorSpace = THREE.SRGBColorSpace;
  renderer.toneMapping = THREE.ACESFilmicToneMapping;
  renderer.toneMappingExposure = 1.0;
  const canvas = renderer.domElement;
  canvas.id = 'viewport';
  container.appendChild(canvas);

  const listeners: ((aspect: number) => void)[] = [];
  const resize = (): void => {
    const w = Math.max(1, container.clientWidth);
    const h = Math.max(1, container.clientHeight);
    renderer.setPixelRatio(Math.min(window.devicePixelRatio || 1, MAX_PIXEL_RATIO));
    renderer.setSize(w, h, true);
    for (const l of listeners) l(w / h);
  };
  const observer = new ResizeObserver(resize);
  observer.observe(container);
  resize();

  return {
    renderer,
    canvas,
    onResize(listener) {
      listeners.push(listener);
      listener(Math.max(1, container.clientWidth) / Math.max(1, container.clientHeight));
    },
    render(scene, camera) {
      renderer.render(scene, camera);
    },
    dispose() {
      observer.disconnect();
      listeners.length = 0;
      renderer.dispose();
      canvas.remove();
    },
  };
}
