/**
 * Up to `lanes` ghost spiders in one go: the bodies of every ghost share a handful of instanced
 * meshes (one unit box, sphere and cone, each instance scaled to its body's shape), one
 * translucent material and no shadows, so eight extra spiders cost three draw calls. Each ghost is
 * tinted by its lane's colour (the population view colours by species). It only reads poses.
 */
import * as THREE from 'three';
import type { BodyVisual, ShapeVisual } from './body-visual';

export interface PopulationView {
  readonly group: THREE.Group;
  /** Poses lane `lane`'s ghost (7 values per body, world frame), or hides it (null). */
  setLane(lane: number, poses: Float64Array | null): void;
  /** The lane's tint (0xRRGGBB). */
  setColour(lane: number, colour: number): void;
  /** Pushes the changes of this frame's setLane/setColour calls to the GPU buffers. */
  commit(): void;
  dispose(): void;
}

type ShapeType = ShapeVisual['type'];

interface Batch {
  readonly mesh: THREE.InstancedMesh;
  /** The bodies (indices into the pose array) this batch draws, and each one's scale. */
  readonly bodies: number[];
  readonly scales: THREE.Vector3[];
  /** Per body: lighter or darker than the lane colour (the segments read apart). */
  readonly shades: number[];
}

const HIDDEN = new THREE.Matrix4().makeScale(0, 0, 0);

function unitGeometry(type: ShapeType): THREE.BufferGeometry {
  switch (type) {
    case 'box':
      return new THREE.BoxGeometry(1, 1, 1);
    case 'sphere':
      return new THREE.SphereGeometry(1, 16, 10);
    case 'cone': {
      // Along local +z as the physics cone (apex at +height/2), as spider-view.ts builds it.
      const g = new THREE.ConeGeometry(1, 1, 16);
      g.rotateX(Math.PI / 2);
      return g;
    }
  }
}

function scaleOf(shape: ShapeVisual): THREE.Vector3 {
  switch (shape.type) {
    case 'box':
      return new THREE.Vector3(2 * shape.halfExtents[0], 2 * shape.halfExtents[1], 2 * shape.halfExtents[2]);
    case 'sphere':
      return new THREE.Vector3(shape.radius, shape.radius, shape.radius);
    case 'cone':
      return new THREE.Vector3(shape.radius, shape.radius, shape.height);
  }
}

export function createPopulationView(bodies: readonly BodyVisual[], lanes: number): PopulationView {
  const group = new THREE.Group();
  group.name = 'population';
  const material = new THREE.MeshLambertMaterial({ transparent: true, opacity: 0.55 });
  const batches: Batch[] = [];
  for (const type of ['box', 'sphere', 'cone'] as const) {
    const members = bodies.map((b, i) => ({ b, i })).filter(({ b }) => b.shape.type === type);
    if (members.length === 0) continue;
    const mesh = new THREE.InstancedMesh(unitGeometry(type), material, members.length * lanes);
    mesh.name = `population-${type}`;
    mesh.castShadow = false;
    mesh.receiveShadow = false;
    // The instances move every frame; a bounding sphere computed once would cull them wrongly.
    mesh.frustumCulled = false;
    mesh.instanceMatrix.setUsage(THREE.DynamicDrawUsage);
    for (let k = 0; k < mesh.count; k++) mesh.setMatrixAt(k, HIDDEN);
    batches.push({
      mesh,
      bodies: members.map((m) => m.i),
      scales: members.map((m) => scaleOf(m.b.shape)),
      shades: members.map((m) => (m.b.side === 'center' ? 0.6 : m.b.segment % 2 === 0 ? 1 : 0.82)),
    });
    group.add(mesh);
  }
  const matrix = new THREE.Matrix4();
  const position = new THREE.Vector3();
  const quaternion = new THREE.Quaternion();
  const colour = new THREE.Color();
  let matricesChanged = true;
  let coloursChanged = false;
  for (let lane = 0; lane < lanes; lane++) setColour(lane, 0xffffff);

  function setColour(lane: number, hex: number): void {
    for (const b of batches) {
      for (let j = 0; j < b.bodies.length; j++) {
        colour.setHex(hex).multiplyScalar(b.shades[j]!);
        b.mesh.setColorAt(lane * b.bodies.length + j, colour);
      }
    }
    coloursChanged = true;
  }

  return {
    group,
    setLane(lane, poses) {
      for (const b of batches) {
        const n = b.bodies.length;
        for (let j = 0; j < n; j++) {
          if (poses === null) {
            b.mesh.setMatrixAt(lane * n + j, HIDDEN);
            continue;
          }
          const o = b.bodies[j]! * 7;
          position.set(poses[o]!, poses[o + 1]!, poses[o + 2]!);
          quaternion.set(poses[o + 3]!, poses[o + 4]!, poses[o + 5]!, poses[o + 6]!);
          matrix.compose(position, quaternion, b.scales[j]!);
          b.mesh.setMatrixAt(lane * n + j, matrix);
        }
      }
      matricesChanged = true;
    },
    setColour,
    commit() {
      for (const b of batches) {
        if (matricesChanged) b.mesh.instanceMatrix.needsUpdate = true;
        if (coloursChanged && b.mesh.instanceColor) b.mesh.instanceColor.needsUpdate = true;
      }
      matricesChanged = coloursChanged = false;
    },
    dispose() {
      group.removeFromParent();
      for (const b of batches) {
        b.mesh.geometry.dispose();
        b.mesh.dispose();
      }
      material.dispose();
    },
  };
}
