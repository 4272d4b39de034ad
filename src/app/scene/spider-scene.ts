/**
 * The whole 3D view put together: canvas, stage (ground, grid, lights), the spider's meshes and
 * the orbit camera. `draw` takes poses the simulation already produced; nothing here steps it.
 */
import type * as THREE from 'three';
import type { BodyVisual } from './body-visual';
import { createCameraRig, type CameraRig } from './camera-rig';
import { createSpiderView } from './spider-view';
import { createStage } from './stage';
import { createViewport } from './viewport';
import { QUALITIES, type Quality } from '../quality';

export interface SpiderScene {
  readonly camera: CameraRig;
  /** The canvas now (a quality change that switches antialiasing replaces it). */
  readonly canvas: HTMLCanvasElement;
  readonly quality: Quality;
  /** The pixel ratio the canvas renders at now. */
  readonly pixelRatio: number;
  /** Renders at another quality level from the next frame on. */
  setQuality(quality: Quality): void;
  /** Render now whatever the meshes show (for picture export after posing them). */
  renderNow(poses: Float64Array, sternum: { x: number; y: number; z: number }): void;
  /**
   * Pose the meshes, move camera and sun with the sternum, and render — but only when something
   * changed (`simChanged`, the camera moved, the canvas resized): a paused app draws nothing.
   * Returns whether it rendered.
   */
  draw(poses: Float64Array, sternum: { x: number; y: number; z: number }, wallDt: number, simChanged: boolean): boolean;
  /** Adds something more to draw (the population view's ghosts); remove it with removeFromParent(). */
  add(object: THREE.Object3D): void;
  /** What the scene shows changed outside `draw`'s poses (the ghosts moved): the next draw renders. */
  invalidate(): void;
  /** Snap the camera to the sternum (after a reset). */
  jumpTo(sternum: { x: number; y: number; z: number }): void;
  dispose(): void;
}

export function createSpiderScene(
  container: HTMLElement,
  bodies: readonly BodyVisual[],
  quality: Quality = QUALITIES.high,
): SpiderScene {
  const viewport = createViewport(container, quality);
  const stage = createStage(viewport.renderer, quality.shadows);
  const spider = createSpiderView(bodies);
  stage.scene.add(spider.group);
  // On the container, not the canvas: the canvas may be replaced (setQuality); pointer events bubble.
  const camera = createCameraRig(container);
  let dirty = true;
  viewport.onResize((aspect) => {
    camera.setAspect(aspect);
    dirty = true;
  });

  return {
    camera,
    get canvas() {
      return viewport.canvas;
    },
    get quality() {
      return viewport.quality;
    },
    get pixelRatio() {
      return viewport.pixelRatio;
    },
    setQuality(quality) {
      if (quality === viewport.quality) return;
      viewport.setQuality(quality);
      stage.setShadows(quality.shadows);
      dirty = true;
    },
    draw(poses, sternum, wallDt, simChanged) {
      const moved = camera.update(sternum.x, sternum.y, sternum.z, wallDt);
      if (!(dirty || simChanged || moved)) return false;
      dirty = false;
      spider.update(poses);
      stage.follow(sternum.x, 0, sternum.z);
      viewport.render(stage.scene, camera.camera);
      return true;
    },
    renderNow(poses, sternum) {
      camera.update(sternum.x, sternum.y, sternum.z, 1);
      spider.update(poses);
      stage.follow(sternum.x, 0, sternum.z);
      viewport.render(stage.scene, camera.camera);
      dirty = true;
    },
    add(object) {
      stage.scene.add(object);
      dirty = true;
    },
    invalidate() {
      dirty = true;
    },
    jumpTo(sternum) {
      camera.jumpTo(sternum.x, sternum.y, sternum.z);
      dirty = true;
    },
    dispose() {
      spider.dispose();
      camera.dispose();
      stage.dispose();
      viewport.dispose();
    },
  };
}
