/**
 * A loaded foot on a tilted plane: a tarsus-sized box carrying one eighth of the spider's weight,
 * resting on a static plane tilted by `angleDeg`, solved as the spider's world is (FlatSolver).
 * Returns how far it slid down the slope in `seconds`.
 */
import { Body, Box, Plane, Quaternion, Vec3, World } from 'cannon-es';
import { FlatSolver } from '../../../src/sim/physics/solver';

export interface FrictionRig {
  angleDeg: number;
  /** Coulomb friction with μ = friction (ours) or cannon-es's μ·g·(reduced mass) bound. */
  coulomb: boolean;
  friction: number;
  mass?: number;
  seconds?: number;
  iterations?: number;
}

export function slideDistance(r: FrictionRig): number {
  const dt = 1 / 60;
  const world = new World();
  world.gravity.set(0, -9.81, 0);
  world.dt = dt;
  world.defaultContactMaterial.friction = r.friction;
  world.defaultContactMaterial.restitution = 0;
  const solver = new FlatSolver({ coulomb: r.coulomb, friction: r.friction });
  solver.iterations = r.iterations ?? 4;
  world.solver = solver;
  const tilt = new Quaternion().setFromAxisAngle(new Vec3(0, 0, 1), (r.angleDeg * Math.PI) / 180);
  const ground = new Body({ mass: 0, type: Body.STATIC });
  ground.addShape(new Plane());
  ground.quaternion.copy(tilt.mult(new Quaternion().setFromEuler(-Math.PI / 2, 0, 0)));
  world.addBody(ground);
  const half = new Vec3(0.34, 0.08, 0.1); // TarsusL1's box
  const foot = new Body({ mass: r.mass ?? 8 }); // 65 kg spider / 8 feet
  foot.addShape(new Box(half));
  foot.quaternion.copy(tilt);
  foot.position.copy(tilt.vmult(new Vec3(0, half.y - 1e-3, 0)));
  world.addBody(foot);
  const start = foot.position.clone();
  const steps = Math.round((r.seconds ?? 2) / dt);
  for (let k = 0; k < steps; k++) world.step(dt);
  return foot.position.distanceTo(start);
}
