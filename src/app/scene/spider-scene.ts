/**
 * The whole 3D view put together: canvas, stage (ground, grid, lights), the spider's meshes and
 * the orbit camera. `draw` takes poses the simulation already produced; nothing here steps it.
 */
import type { BodyVisual } from './body-visual';
import { createCameraRig, type CameraRig } from './camera-rig';
import { createSpiderView } from './spider-view';
import { createStage } from './stage';
import { createViewport } from './viewport';

export interface SpiderScene {
  readonly camera: CameraRig;
  readonly canvas: HTMLCanvasElement;
  /** Pose the meshes, move camera and sun with the sternum, render one frame. */
  draw(poses: Float64Array, sternum: { x: number; y: number; z: number }, wallDt: number): void;
  /** Snap the camera to the sternum (after a reset). */
  jumpTo(sternum: { x: number; y: number; z: number }): void;
  dispose(): void;
}

export function createSpiderScene(container: HTMLElement, bodies: readonly BodyVisual[]): SpiderScene {
  const viewport = createViewport(container);
  const stage = createStage(viewport.renderer);
  const spider = createSpiderView(bodies);
  stage.scene.add(spider.group);
  const camera = createCameraRig(viewport.canvas);
  viewport.onResize((aspect) => camera.setAspect(aspect));

  return {
    camera,
    canvas: viewport.canvas,
    draw(poses, sternum, wallDt) {
      spider.update(poses);
      camera.update(sternum.x, sternum.y, sternum.z, wallDt);
      stage.follow(sternum.x, 0, sternum.z);
      viewport.render(stage.scene, camera.camera);
    },
    jumpTo(sternum) {
      camera.jumpTo(sternum.x, sternum.y, sternum.z);
    },
    dispose() {
      spider.dispose();
      camera.dispose();
      stage.dispose();
      viewport.dispose();
    },
  };
}
