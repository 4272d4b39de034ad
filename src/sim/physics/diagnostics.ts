/** Measures of how well a hinge holds: axis misalignment, pivot separation, excursion past a limit. */
import { Vec3 } from 'cannon-es';
import type { SpiderHinge } from './hinge';

const _a = new Vec3();
const _b = new Vec3();

/** Angle (degrees) between the hinge axis as the child sees it and as the parent sees it. */
export function hingeTiltDeg(h: SpiderHinge): number {
  h.bodyA.quaternion.vmult(h.axisInChild, _a);
  h.bodyB.quaternion.vmult(h.axisInParent, _b);
  const c = Math.min(1, Math.max(-1, _a.dot(_b)));
  return (Math.acos(c) * 180) / Math.PI;
}

/** Distance between the pivot on the child and the pivot on the parent (world units). */
export function pivotGap(h: SpiderHinge): number {
  h.bodyA.quaternion.vmult(h.pivotA, _a);
  _a.vadd(h.bodyA.position, _a);
  h.bodyB.quaternion.vmult(h.pivotB, _b);
  _b.vadd(h.bodyB.position, _b);
  return _a.distanceTo(_b);
}

/** Degrees past the nearer limit (0 inside the range or for an unlimited hinge). */
export function limitViolationDeg(h: SpiderHinge, angle = h.readAngle()): number {
  if (!h.limited) return 0;
  const past = Math.max(h.lower - angle, angle - h.upper, 0);
  return (past * 180) / Math.PI;
}
