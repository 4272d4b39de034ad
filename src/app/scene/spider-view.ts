/**
 * The spider as three.js meshes: one mesh per rigid body, the same boxes, sphere and cone the
 * physics uses, posed every frame from the simulation's body poses. It only reads poses; it never
 * touches the simulation.
 */
import * as THREE from 'three';
import type { BodyVisual, ShapeVisual, Side } from './body-visual';

/** Body colours: dark centre; warm left legs, cool right legs, each segment a little lighter outward. */
const CENTRE_COLOURS: Record<string, number> = {
  Sternum: 0x3a2d26,
  Abdomin: 0x4b3527,
  Eye: 0x1f1a17,
};
const CENTRE_DEFAULT = 0x33281f;
const LEG_BASE: Record<Exclude<Side, 'center'>, number> = { left: 0xa8662a, right: 0x35708a };

export interface SpiderView {
  readonly group: THREE.Group;
  /** Poses as SpiderSim.readBodyPoses writes them: (px, py, pz, qx, qy, qz, qw) per body. */
  update(poses: Float64Array): void;
  dispose(): void;
}

export function createSpiderView(bodies: readonly BodyVisual[]): SpiderView {
  const group = new THREE.Group();
  group.name = 'spider';
  const materials = new Map<string, THREE.MeshStandardMaterial>();
  const geometries: THREE.BufferGeometry[] = [];
  const meshes: THREE.Mesh[] = [];

  for (const body of bodies) {
    const geometry = geometryFor(body.shape);
    geometries.push(geometry);
    const mesh = new THREE.Mesh(geometry, materialFor(body, materials));
    mesh.name = body.name;
    mesh.castShadow = true;
    mesh.receiveShadow = true;
    mesh.matrixAutoUpdate = true;
    group.add(mesh);
    meshes.push(mesh);
  }

  return {
    group,
    update(poses: Float64Array): void {
      if (poses.length < meshes.length * 7) {
        throw new Error(`body poses hold ${poses.length / 7} bodies, the view has ${meshes.length}`);
      }
      for (let i = 0; i < meshes.length; i++) {
        const m = meshes[i]!;
        const o = i * 7;
        m.position.set(poses[o]!, poses[o + 1]!, poses[o + 2]!);
        m.quaternion.set(poses[o + 3]!, poses[o + 4]!, poses[o + 5]!, poses[o + 6]!);
      }
    },
    dispose(): void {
      group.removeFromParent();
      for (const g of geometries) g.dispose();
      for (const m of materials.values()) m.dispose();
      materials.clear();
    },
  };
}

function geometryFor(shape: ShapeVisual): THREE.BufferGeometry {
  switch (shape.type) {
    case 'box': {
      const [x, y, z] = shape.halfExtents;
      return new THREE.BoxGeometry(2 * x, 2 * y, 2 * z);
    }
    case 'sphere':
      return new THREE.SphereGeometry(shape.radius, 32, 20);
    case 'cone': {
      // three's cone stands on +y with its apex up; the physics cone points along local +z.
      const g = new THREE.ConeGeometry(shape.radius, shape.height, 24);
      g.rotateX(Math.PI / 2);
      return g;
    }
  }
}

function materialFor(body: BodyVisual, cache: Map<string, THREE.MeshStandardMaterial>): THREE.MeshStandardMaterial {
  const key = body.side === 'center' ? `c:${body.name}` : `${body.side}:${body.segment}`;
  let material = cache.get(key);
  if (!material) {
    const colour = new THREE.Color();
    if (body.side === 'center') {
      colour.setHex(CENTRE_COLOURS[body.name] ?? CENTRE_DEFAULT);
    } else {
      // Proximal segments darker, distal lighter: the joints read without outlines.
      colour.setHex(LEG_BASE[body.side]).lerp(new THREE.Color(0xffffff), 0.07 * body.segment);
      colour.multiplyScalar(body.segment % 2 === 0 ? 1 : 0.88);
    }
    material = new THREE.MeshStandardMaterial({
      color: colour,
      roughness: body.side === 'center' ? 0.55 : 0.65,
      metalness: 0.05,
    });
    cache.set(key, material);
  }
  return material;
}
