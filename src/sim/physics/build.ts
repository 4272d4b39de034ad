/**
 * Builds the cannon-es world from a morphology: ground plane at y = 0, one body per morphology
 * body (file order, so runs built the same way are bit-identical), one SpiderHinge per joint.
 */
import { Body, Box, Cylinder, Plane, Quaternion, Sphere, Vec3, World, type Shape } from 'cannon-es';
import { detCos, detSin } from '../../core/math/det-math';
import type { BodyDef, Morphology } from '../morphology/morphology';
import { SpiderHinge } from './hinge';

export interface BuildSettings {
  gravity: number;
  friction: number;
  /** Every principal moment of inertia is raised to at least this (cures sagging, flipping hinges). */
  minInertia: number;
  physicsDt: number;
  /** SPOOK relaxation of the hinge rows. */
  jointRelaxation: number;
  /** 'spawn': legs straight, as the thesis program spawned; 'rest': the rest pose on the ground. */
  pose: 'spawn' | 'rest';
  /** Added to every body's y. */
  lift: number;
}

export interface BuiltWorld {
  world: World;
  ground: Body;
  /** Spider bodies in morphology order (world.bodies index = i + 1). */
  bodies: Body[];
  /** One per morphology joint, same order. */
  hinges: SpiderHinge[];
}

function shapeOf(def: BodyDef): { shape: Shape; orientation?: Quaternion } {
  const s = def.shape;
  if (s.type === 'box') return { shape: new Box(new Vec3(s.halfExtents[0], s.halfExtents[1], s.halfExtents[2])) };
  if (s.type === 'sphere') return { shape: new Sphere(s.radius) };
  // cannon-es has no cone: a cylinder with a tiny top (0 would make a degenerate face), turned so
  // that its +y (apex) is the body's +z.
  const cyl = detCylinder(0.01, s.radius, s.height, 16);
  return { shape: cyl, orientation: new Quaternion(Math.SQRT1_2, 0, 0, Math.SQRT1_2) };
}

/**
 * A cannon-es Cylinder whose vertices and axes are placed with det-math's sin/cos instead of the
 * constructor's Math.sin/cos (whose last bits differ between JS engines), by the constructor's own
 * formulas and order; the face normals, edges and bounding radius are then derived again.
 */
function detCylinder(radiusTop: number, radiusBottom: number, height: number, n: number): Cylinder {
  const cyl = new Cylinder(radiusTop, radiusBottom, height, n);
  const v = cyl.vertices;
  const place = (i: number, r: number, y: number, theta: number): void => {
    v[i]!.set(-r * detSin(theta), y, r * detCos(theta));
  };
  place(0, radiusBottom, -height * 0.5, 0);
  place(1, radiusTop, height * 0.5, 0);
  const axes = cyl.uniqueAxes!;
  let a = 0;
  for (let i = 0; i < n; i++) {
    const theta = ((2 * Math.PI) / n) * (i + 1);
    const thetaN = ((2 * Math.PI) / n) * (i + 0.5);
    if (i < n - 1) {
      place(2 * i + 2, radiusBottom, -height * 0.5, theta);
      place(2 * i + 3, radiusTop, height * 0.5, theta);
    }
    if (n % 2 === 1 || i < n / 2) axes[a++]!.set(-detSin(thetaN), 0, detCos(thetaN));
  }
  cyl.computeNormals();
  cyl.computeEdges();
  cyl.updateBoundingSphereRadius();
  cyl.worldVerticesNeedsUpdate = true;
  cyl.worldFaceNormalsNeedsUpdate = true;
  return cyl;
}

function v3(a: readonly number[]): Vec3 {
  return new Vec3(a[0], a[1], a[2]);
}

export function buildWorld(m: Morphology, s: BuildSettings): BuiltWorld {
  const world = new World();
  world.gravity.set(0, -s.gravity, 0);
  world.allowSleep = false;
  world.defaultContactMaterial.friction = s.friction;
  world.defaultContactMaterial.restitution = 0;
  world.dt = s.physicsDt;

  const ground = new Body({ mass: 0, type: Body.STATIC });
  ground.addShape(new Plane());
  // plane normal +z → +y: setFromEuler(−π/2, 0, 0)'s result, with det-math's sin/cos (not Math's)
  ground.quaternion.set(detSin(-Math.PI / 4), 0, 0, detCos(-Math.PI / 4));
  ground.position.set(0, m.world.groundHeight, 0);
  ground.collisionFilterGroup = 1;
  ground.collisionFilterMask = 0xffff;
  world.addBody(ground);

  const bodies = m.bodies.map((def) => {
    const { shape, orientation } = shapeOf(def);
    const body = new Body({ mass: def.mass, linearDamping: 0, angularDamping: 0 });
    body.addShape(shape, undefined, orientation);
    const I = def.inertia;
    body.inertia.set(Math.max(I[0], s.minInertia), Math.max(I[1], s.minInertia), Math.max(I[2], s.minInertia));
    body.invInertia.set(1 / body.inertia.x, 1 / body.inertia.y, 1 / body.inertia.z);
    const p = def.spawn.position;
    const q = def.spawn.quaternion;
    body.position.set(p[0], p[1], p[2]);
    body.quaternion.set(q[0], q[1], q[2], q[3]);
    body.updateInertiaWorld(true);
    body.collisionFilterGroup = def.collisionGroup;
    body.collisionFilterMask = def.collisionMask;
    world.addBody(body);
    return body;
  });

  // Hinges are built in the spawn pose, where every angle is 0.
  const hinges = m.joints.map((j) => {
    const child = bodies[j.child]!;
    const parent = bodies[j.parent]!;
    const hinge = new SpiderHinge({
      child,
      parent,
      pivotInChild: v3(j.pivotInChild),
      pivotInParent: v3(j.pivotInParent),
      axisInChild: v3(j.axisInChild),
      axisInParent: v3(j.axisInParent),
      lower: j.lower,
      upper: j.upper,
    });
    hinge.setStep(s.physicsDt, 1e7, s.jointRelaxation, s.jointRelaxation);
    // As in Bullet, a hinge does not stop its two bodies colliding; the collision masks do (the
    // thesis rig masks every parent-child pair). This also spares cannon a per-step scan.
    hinge.collideConnected = true;
    hinge.lookaheadStepsPerSecond = 1 / s.physicsDt;
    world.addConstraint(hinge);
    return hinge;
  });

  m.bodies.forEach((def, i) => {
    const body = bodies[i]!;
    const pose = s.pose === 'rest' ? def.restPose : def.spawn;
    body.position.set(pose.position[0], pose.position[1] + s.lift, pose.position[2]);
    body.quaternion.set(pose.quaternion[0], pose.quaternion[1], pose.quaternion[2], pose.quaternion[3]);
    body.quaternion.normalize();
    body.previousPosition.copy(body.position);
    body.interpolatedPosition.copy(body.position);
    body.previousQuaternion.copy(body.quaternion);
    body.interpolatedQuaternion.copy(body.quaternion);
    body.updateInertiaWorld(true);
    body.aabbNeedsUpdate = true;
  });
  return { world, ground, bodies, hinges };
}
