/**
 * A projected Gauss–Seidel solver over flat typed arrays, a drop-in for cannon-es's GSSolver.
 *
 * Same equations and the same update as GSSolver (with `order: 'cannon'`, `coulomb: false` and no
 * warm start it gives bit-identical results, which a test checks), but each row's Jacobian and
 * M⁻¹Jᵀ are packed once per step, so an iteration is a few multiply-adds per row instead of
 * method calls and a 3×3 product. Options:
 *  - coulomb: bound each friction row by μ × its contact's current normal impulse (Coulomb's law,
 *    as Bullet does) instead of cannon's μ·g·(reduced mass) per step;
 *  - order 'joints-first': joint rows, then contacts, then friction (friction sees the normal
 *    impulse of the same iteration);
 *  - warmStart: start each persistent (joint) row from a fraction of its last impulse.
 */
import { ContactEquation, FrictionEquation, RotationalMotorEquation, Solver, type Equation, type World } from 'cannon-es';
import { HINGE_ROWS, TreeSolver, type TreeHinge } from './tree-solve';

export interface FlatSolverOptions {
  coulomb?: boolean;
  /** Friction coefficient for Coulomb mode. */
  friction?: number;
  order?: 'cannon' | 'joints-first';
  /** 0 = off; else the fraction of last step's impulse each joint row starts from. */
  warmStart?: number;
}

/** cannon's equation subclasses declare computeB(h); the base class types it as (a, b, h). */
interface RowEquation {
  computeB(h: number): number;
}

/** Impulse remembered per persistent equation (joint rows), for warm starting. */
const lastImpulse = new WeakMap<Equation, number>();

export class FlatSolver extends Solver {
  iterations = 10;
  tolerance = 1e-7;
  coulomb: boolean;
  friction: number;
  order: 'cannon' | 'joints-first';
  warmStart: number;

  private cap = 0;
  private J = new Float64Array(0); // 12 per row: spatialA, rotA, spatialB, rotB
  private MJ = new Float64Array(0); // 6 per row: invI_A·rotA, invI_B·rotB
  private rowF = new Float64Array(0); // 6 per row: B, invC, eps, min, max, invMassA, (invMassB at +6)
  private rowBody = new Int32Array(0); // 2 per row
  private rowContact = new Int32Array(0); // friction row → its contact row, else −1
  private lambda = new Float64Array(0);
  private vl = new Float64Array(0); // 6 per body: vlambda, wlambda
  private ordered: Equation[] = [];
  private tree: TreeSolver | null = null;
  private treeRows: Equation[] = [];
  private treeSet = new Set<Equation>();
  private res = new Float64Array(0);
  private dv = new Float64Array(0);
  /** Tree rows whose impulse was fixed at a bound this step (taken out of the block). */
  private fixed = new Uint8Array(0);
  /** Tree rows that ended the last step at a bound. */
  private saturated = new Uint8Array(0);
  private treeConstraints: readonly { update(): void }[] = [];
  private projDx = new Float64Array(0);
  private dlTree = new Float64Array(0);
  private inertiaWorld = new Float64Array(0);
  private invMass = new Float64Array(0);

  constructor(options: FlatSolverOptions = {}) {
    super();
    this.coulomb = options.coulomb ?? false;
    this.friction = options.friction ?? 0.3;
    this.order = options.order ?? 'cannon';
    this.warmStart = options.warmStart ?? 0;
  }

  /**
   * Solve these hinges' bilateral rows (rows[k] = the 5 rows of hinge k) exactly each iteration
   * (see tree-solve.ts) instead of row by row. Bodies are world.bodies indices.
   */
  useTree(
    bodies: readonly number[],
    root: number,
    hinges: readonly TreeHinge[],
    rows: readonly Equation[][],
    constraints: readonly { update(): void }[] = [],
  ): void {
    this.tree = new TreeSolver(bodies, root, hinges);
    this.treeConstraints = constraints;
    this.projDx = new Float64Array(0);
    this.treeRows = rows.flatMap((r) => {
      if (r.length !== HINGE_ROWS) throw new Error(`a tree hinge needs ${HINGE_ROWS} rows`);
      return r;
    });
    this.treeSet = new Set(this.treeRows);
    this.res = new Float64Array(this.treeRows.length);
    this.fixed = new Uint8Array(this.treeRows.length);
    this.saturated = new Uint8Array(this.treeRows.length);
    this.dlTree = new Float64Array(this.treeRows.length);
  }

  private ensure(n: number, nb: number): void {
    if (n > this.cap) {
      const cap = Math.max(n, this.cap * 2, 64);
      this.J = new Float64Array(cap * 12);
      this.MJ = new Float64Array(cap * 6);
      this.rowF = new Float64Array(cap * 7);
      this.rowBody = new Int32Array(cap * 2);
      this.rowContact = new Int32Array(cap);
      this.lambda = new Float64Array(cap);
      this.cap = cap;
    }
    if (this.vl.length < nb * 6) {
      this.vl = new Float64Array(nb * 6);
      this.dv = new Float64Array(nb * 6);
      this.inertiaWorld = new Float64Array(nb * 9);
      this.invMass = new Float64Array(nb);
    }
  }

  /** Rows in solve order. */
  private arrange(): Equation[] {
    const eqs = this.equations;
    const out = this.ordered;
    out.length = 0;
    const tree = this.treeSet;
    if (this.order === 'cannon') {
      for (let i = 0; i < eqs.length; i++) if (!tree.has(eqs[i]!)) out.push(eqs[i]!);
    } else {
      for (let pass = 0; pass < 3; pass++) {
        for (let i = 0; i < eqs.length; i++) {
          const e = eqs[i]!;
          const kind = e instanceof FrictionEquation ? 2 : e instanceof ContactEquation ? 1 : 0;
          if (kind === pass && !tree.has(e)) out.push(e);
        }
      }
    }
    // The tree's rows go last, in hinge order (they must all be in the solver).
    for (let i = 0; i < this.treeRows.length; i++) out.push(this.treeRows[i]!);
    return out;
  }

  override solve(dt: number, world: World): number {
    const eqs = this.arrange();
    const n = eqs.length;
    const bodies = world.bodies;
    const nb = bodies.length;
    if (n === 0) return 0;
    for (let i = 0; i < nb; i++) bodies[i]!.updateSolveMassProperties();
    this.ensure(n, nb);
    const { J, MJ, rowF, rowBody, rowContact, lambda, vl } = this;
    const h = dt;
    const coulomb = this.coulomb;

    for (let r = 0; r < n; r++) {
      const c = eqs[r]!;
      const bi = c.bi;
      const bj = c.bj;
      // cannon's Vec3.tangents() does not normalise (|t| = cos of the slope on a tilted plane), which
      // would scale the Coulomb bound; unit friction directions make μ mean μ.
      if (coulomb && c instanceof FrictionEquation) c.t.normalize();
      rowF[r * 7] = (c as unknown as RowEquation).computeB(h); // subclasses take (h) only
      rowF[r * 7 + 1] = 1.0 / c.computeC();
      rowF[r * 7 + 2] = c.eps;
      rowF[r * 7 + 3] = c.minForce;
      rowF[r * 7 + 4] = c.maxForce;
      rowF[r * 7 + 5] = bi.invMassSolve;
      rowF[r * 7 + 6] = bj.invMassSolve;
      rowBody[r * 2] = bi.index;
      rowBody[r * 2 + 1] = bj.index;
      const GA = c.jacobianElementA;
      const GB = c.jacobianElementB;
      const o = r * 12;
      J[o] = GA.spatial.x;
      J[o + 1] = GA.spatial.y;
      J[o + 2] = GA.spatial.z;
      J[o + 3] = GA.rotational.x;
      J[o + 4] = GA.rotational.y;
      J[o + 5] = GA.rotational.z;
      J[o + 6] = GB.spatial.x;
      J[o + 7] = GB.spatial.y;
      J[o + 8] = GB.spatial.z;
      J[o + 9] = GB.rotational.x;
      J[o + 10] = GB.rotational.y;
      J[o + 11] = GB.rotational.z;
      const m = r * 6;
      // invI·rot, evaluated as Mat3.vmult does.
      let e = bi.invInertiaWorldSolve.elements;
      let x = GA.rotational.x;
      let y = GA.rotational.y;
      let z = GA.rotational.z;
      MJ[m] = e[0]! * x + e[1]! * y + e[2]! * z;
      MJ[m + 1] = e[3]! * x + e[4]! * y + e[5]! * z;
      MJ[m + 2] = e[6]! * x + e[7]! * y + e[8]! * z;
      e = bj.invInertiaWorldSolve.elements;
      x = GB.rotational.x;
      y = GB.rotational.y;
      z = GB.rotational.z;
      MJ[m + 3] = e[0]! * x + e[1]! * y + e[2]! * z;
      MJ[m + 4] = e[3]! * x + e[4]! * y + e[5]! * z;
      MJ[m + 5] = e[6]! * x + e[7]! * y + e[8]! * z;
      rowContact[r] = -1;
      lambda[r] = 0.0;
      if (!c.enabled) this.zeroRow(r); // a switched-off motor or limit row of a tree hinge
    }
    if (this.coulomb) this.linkFriction(eqs);
    vl.fill(0, 0, nb * 6);
    if (this.warmStart > 0) this.applyWarmStart(eqs);

    const tree = this.tree;
    const nT = tree ? this.treeRows.length : 0;
    const nS = n - nT;
    if (tree) this.prepareTree(bodies, nS);
    const mu = this.friction;
    const tolSquared = this.tolerance * this.tolerance;
    let iter = 0;
    for (iter = 0; iter !== this.iterations; iter++) {
      let tot = 0.0;
      for (let r = 0; r < nS; r++) {
        const o = r * 12;
        const f = r * 7;
        const ia = rowBody[r * 2]! * 6;
        const ib = rowBody[r * 2 + 1]! * 6;
        const GWl =
          J[o]! * vl[ia]! + J[o + 1]! * vl[ia + 1]! + J[o + 2]! * vl[ia + 2]! +
          (J[o + 3]! * vl[ia + 3]! + J[o + 4]! * vl[ia + 4]! + J[o + 5]! * vl[ia + 5]!) +
          (J[o + 6]! * vl[ib]! + J[o + 7]! * vl[ib + 1]! + J[o + 8]! * vl[ib + 2]! +
            (J[o + 9]! * vl[ib + 3]! + J[o + 10]! * vl[ib + 4]! + J[o + 11]! * vl[ib + 5]!));
        const lj = lambda[r]!;
        let dl = rowF[f + 1]! * (rowF[f]! - GWl - rowF[f + 2]! * lj);
        let lo = rowF[f + 3]!;
        let hi = rowF[f + 4]!;
        const cr = rowContact[r]!;
        if (coulomb && cr >= 0) {
          hi = mu * lambda[cr]!;
          lo = -hi;
        }
        if (lj + dl < lo) dl = lo - lj;
        else if (lj + dl > hi) dl = hi - lj;
        lambda[r] = lj + dl;
        tot += dl > 0.0 ? dl : -dl;
        const sa = rowF[f + 5]! * dl;
        const sb = rowF[f + 6]! * dl;
        const m = r * 6;
        vl[ia] = vl[ia]! + sa * J[o]!;
        vl[ia + 1] = vl[ia + 1]! + sa * J[o + 1]!;
        vl[ia + 2] = vl[ia + 2]! + sa * J[o + 2]!;
        vl[ib] = vl[ib]! + sb * J[o + 6]!;
        vl[ib + 1] = vl[ib + 1]! + sb * J[o + 7]!;
        vl[ib + 2] = vl[ib + 2]! + sb * J[o + 8]!;
        vl[ia + 3] = vl[ia + 3]! + dl * MJ[m]!;
        vl[ia + 4] = vl[ia + 4]! + dl * MJ[m + 1]!;
        vl[ia + 5] = vl[ia + 5]! + dl * MJ[m + 2]!;
        vl[ib + 3] = vl[ib + 3]! + dl * MJ[m + 3]!;
        vl[ib + 4] = vl[ib + 4]! + dl * MJ[m + 4]!;
        vl[ib + 5] = vl[ib + 5]! + dl * MJ[m + 5]!;
      }
      if (tree) tot += this.solveTree(nS);
      if (tot * tot < tolSquared) break;
    }

    if (tree) {
      for (let k = 0; k < nT; k++) {
        const f = (nS + k) * 7;
        const l = lambda[nS + k]!;
        this.saturated[k] = rowF[f + 4]! > rowF[f + 3]! && (l <= rowF[f + 3]! || l >= rowF[f + 4]!) ? 1 : 0;
      }
    }
    for (let i = 0; i < nb; i++) {
      const b = bodies[i]!;
      const k = i * 6;
      const lf = b.linearFactor;
      const af = b.angularFactor;
      b.velocity.x += vl[k]! * lf.x;
      b.velocity.y += vl[k + 1]! * lf.y;
      b.velocity.z += vl[k + 2]! * lf.z;
      b.angularVelocity.x += vl[k + 3]! * af.x;
      b.angularVelocity.y += vl[k + 4]! * af.y;
      b.angularVelocity.z += vl[k + 5]! * af.z;
    }
    const invDt = 1 / h;
    for (let r = 0; r < n; r++) {
      const e = eqs[r]!;
      e.multiplier = lambda[r]! * invDt;
      if (this.warmStart > 0 && !(e instanceof ContactEquation) && !(e instanceof FrictionEquation)) {
        lastImpulse.set(e, lambda[r]!);
      }
    }
    return iter;
  }

  /**
   * Post-stabilisation: after the step's integration, move the tree's bodies (positions and
   * orientations, not velocities) so that the hinge rows' position errors vanish, by one exact
   * tree solve of (J M⁻¹ Jᵀ) Δλ = −g. Light fast segments otherwise drift apart at their pivots.
   * Returns the largest error it found (before correcting); errors all within `tolerance` are
   * left alone (no solve). (refactor = false keeps the last factorisation: cheaper, but measured to let limit errors
   * reach 20°+ in the stress test, so every pass refactors by default.)
   */
  project(world: World, tolerance = 0, refactor = true): number {
    const tree = this.tree;
    if (!tree) return 0;
    let worst = 0;
    for (const c of this.treeConstraints) c.update();
    const rows = this.treeRows;
    const nT = rows.length;
    const h = world.dt;
    const res = this.res;
    for (let k = 0; k < nT; k++) {
      const e = rows[k]!;
      (e as unknown as RowEquation).computeB(h); // refreshes the Jacobian
      let g = 0;
      let live = e.enabled;
      if (e instanceof RotationalMotorEquation) {
        live = false; // a velocity row: nothing to project
      } else if (e instanceof ContactEquation) {
        const bi = e.bi, bj = e.bj, n = e.ni;
        g = n.x * (bj.position.x + e.rj.x - bi.position.x - e.ri.x) +
          n.y * (bj.position.y + e.rj.y - bi.position.y - e.ri.y) +
          n.z * (bj.position.z + e.rj.z - bi.position.z - e.ri.z);
      } else {
        const gap = (e as unknown as { gap: number }).gap;
        const unilateral = (e as unknown as { sign?: number }).sign !== undefined;
        g = unilateral ? Math.min(gap, 0) : gap;
        if (unilateral && gap >= 0) live = false;
      }
      const o = k * 12;
      const GA = e.jacobianElementA;
      const GB = e.jacobianElementB;
      tree.live[k] = live ? 1 : 0;
      if (live) {
        tree.Jh[o] = GA.spatial.x; tree.Jh[o + 1] = GA.spatial.y; tree.Jh[o + 2] = GA.spatial.z;
        tree.Jh[o + 3] = GA.rotational.x; tree.Jh[o + 4] = GA.rotational.y; tree.Jh[o + 5] = GA.rotational.z;
        tree.Jh[o + 6] = GB.spatial.x; tree.Jh[o + 7] = GB.spatial.y; tree.Jh[o + 8] = GB.spatial.z;
        tree.Jh[o + 9] = GB.rotational.x; tree.Jh[o + 10] = GB.rotational.y; tree.Jh[o + 11] = GB.rotational.z;
        tree.eps[k] = 1e-9;
        res[k] = -g;
        if (g > worst) worst = g;
        else if (-g > worst) worst = -g;
      } else {
        tree.Jh.fill(0, o, o + 12);
        tree.eps[k] = 1;
        res[k] = 0;
      }
    }
    if (worst <= tolerance) return worst; // already within tolerance: skip the solve
    const bodies = world.bodies;
    this.ensure(1, bodies.length);
    if (refactor) {
      for (let i = 0; i < bodies.length; i++) bodies[i]!.updateSolveMassProperties();
      this.fillMass(bodies);
      tree.factor(this.invMass, this.inertiaWorld);
    }
    if (this.projDx.length < bodies.length * 6) this.projDx = new Float64Array(bodies.length * 6);
    const dx = this.projDx;
    dx.fill(0);
    tree.solve(res, this.dlTree, dx);
    for (let i = 0; i < bodies.length; i++) {
      const b = bodies[i]!;
      if (b.invMassSolve === 0) continue;
      const k = i * 6;
      b.position.x += dx[k]!;
      b.position.y += dx[k + 1]!;
      b.position.z += dx[k + 2]!;
      const ax = dx[k + 3]!, ay = dx[k + 4]!, az = dx[k + 5]!;
      const q = b.quaternion;
      const qx = q.x, qy = q.y, qz = q.z, qw = q.w;
      q.x = qx + 0.5 * (ax * qw + ay * qz - az * qy);
      q.y = qy + 0.5 * (ay * qw + az * qx - ax * qz);
      q.z = qz + 0.5 * (az * qw + ax * qy - ay * qx);
      q.w = qw + 0.5 * (-ax * qx - ay * qy - az * qz);
      q.normalize();
      b.updateInertiaWorld(true);
      b.aabbNeedsUpdate = true;
    }
    return worst;
  }

  /** A row that takes no impulse (J = 0, λ fixed at 0). */
  private zeroRow(r: number): void {
    this.J.fill(0, r * 12, r * 12 + 12);
    this.MJ.fill(0, r * 6, r * 6 + 6);
    const f = r * 7;
    this.rowF[f] = 0;
    this.rowF[f + 1] = 1;
    this.rowF[f + 2] = 1;
    this.rowF[f + 3] = 0;
    this.rowF[f + 4] = 0;
  }

  /** Copies the tree rows' Jacobians and the bodies' mass into the tree solver and factors it. */
  private prepareTree(bodies: World['bodies'], nS: number): void {
    const tree = this.tree!;
    const nT = this.treeRows.length;
    tree.Jh.set(this.J.subarray(nS * 12, (nS + nT) * 12));
    for (let r = 0; r < nT; r++) tree.eps[r] = this.rowF[(nS + r) * 7 + 2]!;
    this.fixed.fill(0);
    for (let k = 0; k < nT; k++) tree.live[k] = this.treeRows[k]!.enabled ? 1 : 0;
    // A motor and a limit on the same hinge share one axis: in the block they would be linearly
    // dependent. Near a limit the motor leaves the block and is solved row by row (fixed = 2); so
    // does a motor that ended the last step at its torque bound (it most likely will again, and
    // discovering that in the active-set loop costs a refactorisation).
    for (let k = 0; k + HINGE_ROWS <= nT; k += HINGE_ROWS) {
      const motor = this.treeRows[k + 5]!;
      const limit = this.treeRows[k + 6]!;
      if (motor.enabled && (limit.enabled || this.saturated[k + 5])) {
        this.fixed[k + 5] = 2;
        tree.live[k + 5] = 0;
      }
    }
    this.fillMass(bodies);
    tree.factor(this.invMass, this.inertiaWorld);
  }

  /** invMass and world inertia (R·diag(I)·Rᵀ) of every body, for the tree's mass blocks. */
  private fillMass(bodies: World['bodies']): void {
    const Iw = this.inertiaWorld;
    for (let i = 0; i < bodies.length; i++) {
      const b = bodies[i]!;
      this.invMass[i] = b.invMassSolve;
      if (b.invMassSolve === 0) continue;
      // I_world = R·diag(I)·Rᵀ
      const q = b.quaternion;
      const x = q.x, y = q.y, z = q.z, w = q.w;
      const r00 = 1 - 2 * (y * y + z * z), r01 = 2 * (x * y - z * w), r02 = 2 * (x * z + y * w);
      const r10 = 2 * (x * y + z * w), r11 = 1 - 2 * (x * x + z * z), r12 = 2 * (y * z - x * w);
      const r20 = 2 * (x * z - y * w), r21 = 2 * (y * z + x * w), r22 = 1 - 2 * (x * x + y * y);
      const i0 = b.inertia.x, i1 = b.inertia.y, i2 = b.inertia.z;
      const o = i * 9;
      Iw[o] = r00 * i0 * r00 + r01 * i1 * r01 + r02 * i2 * r02;
      Iw[o + 1] = r00 * i0 * r10 + r01 * i1 * r11 + r02 * i2 * r12;
      Iw[o + 2] = r00 * i0 * r20 + r01 * i1 * r21 + r02 * i2 * r22;
      Iw[o + 3] = Iw[o + 1]!;
      Iw[o + 4] = r10 * i0 * r10 + r11 * i1 * r11 + r12 * i2 * r12;
      Iw[o + 5] = r10 * i0 * r20 + r11 * i1 * r21 + r12 * i2 * r22;
      Iw[o + 6] = Iw[o + 2]!;
      Iw[o + 7] = Iw[o + 5]!;
      Iw[o + 8] = r20 * i0 * r20 + r21 * i1 * r21 + r22 * i2 * r22;
    }
  }

  /**
   * One exact block step on the tree rows; returns Σ|Δλ|. Bounded rows (motors, limits) whose
   * total impulse would leave its bounds are fixed at the bound, taken out of the block, and the
   * block is solved again (a small active-set loop), so the rest of the tree answers exactly.
   */
  private solveTree(nS: number): number {
    const { J, rowF, rowBody, lambda, vl, res, dlTree, dv, fixed } = this;
    const tree = this.tree!;
    const nT = this.treeRows.length;
    let tot = 0;
    for (let k = 0; k < nT; k++) if (fixed[k] === 2) tot += this.scalarRow(nS + k);
    for (let round = 0; round < 4; round++) {
      for (let k = 0; k < nT; k++) {
        if (fixed[k]) {
          res[k] = 0;
          continue;
        }
        const r = nS + k;
        const o = r * 12;
        const ia = rowBody[r * 2]! * 6;
        const ib = rowBody[r * 2 + 1]! * 6;
        let GWl = 0;
        for (let t = 0; t < 6; t++) GWl += J[o + t]! * vl[ia + t]! + J[o + 6 + t]! * vl[ib + t]!;
        res[k] = rowF[r * 7]! - GWl - rowF[r * 7 + 2]! * lambda[r]!;
      }
      dv.fill(0);
      tree.solve(res, dlTree, dv);
      let violated = false;
      for (let k = 0; k < nT; k++) {
        if (fixed[k]) continue;
        const r = nS + k;
        const l = lambda[r]! + dlTree[k]!;
        if (l < rowF[r * 7 + 3]! || l > rowF[r * 7 + 4]!) violated = true;
      }
      if (!violated || round === 3) {
        for (let i = 0; i < vl.length; i++) vl[i] = vl[i]! + dv[i]!;
        for (let k = 0; k < nT; k++) {
          if (fixed[k]) continue;
          const r = nS + k;
          const d = dlTree[k]!;
          tot += d > 0 ? d : -d;
          const l = lambda[r]! + d;
          const lo = rowF[r * 7 + 3]!;
          const hi = rowF[r * 7 + 4]!;
          const lc = l < lo ? lo : l > hi ? hi : l;
          lambda[r] = l;
          if (lc !== l) this.addImpulse(r, lc - l);
        }
        return tot;
      }
      // Fix the offenders at their bounds (applied directly), drop them from the block, refactor.
      for (let k = 0; k < nT; k++) {
        if (fixed[k]) continue;
        const r = nS + k;
        const l = lambda[r]! + dlTree[k]!;
        const lo = rowF[r * 7 + 3]!;
        const hi = rowF[r * 7 + 4]!;
        if (l >= lo && l <= hi) continue;
        const bound = l < lo ? lo : hi;
        this.addImpulse(r, bound - lambda[r]!);
        tot += Math.abs(bound - lambda[r]!);
        fixed[k] = 1;
        tree.live[k] = 0;
      }
      tree.factor(this.invMass, this.inertiaWorld);
    }
    return tot;
  }

  /** Plain projected Gauss–Seidel update of row r; returns |Δλ|. */
  private scalarRow(r: number): number {
    const { J, rowF, rowBody, lambda, vl } = this;
    const o = r * 12;
    const f = r * 7;
    const ia = rowBody[r * 2]! * 6;
    const ib = rowBody[r * 2 + 1]! * 6;
    let GWl = 0;
    for (let t = 0; t < 6; t++) GWl += J[o + t]! * vl[ia + t]! + J[o + 6 + t]! * vl[ib + t]!;
    const lj = lambda[r]!;
    let dl = rowF[f + 1]! * (rowF[f]! - GWl - rowF[f + 2]! * lj);
    if (lj + dl < rowF[f + 3]!) dl = rowF[f + 3]! - lj;
    else if (lj + dl > rowF[f + 4]!) dl = rowF[f + 4]! - lj;
    this.addImpulse(r, dl);
    return dl > 0 ? dl : -dl;
  }

  /** Applies impulse x along row r to its two bodies (λ_r += x). */
  private addImpulse(r: number, x: number): void {
    const { J, MJ, rowF, rowBody, lambda, vl } = this;
    const f = r * 7;
    const o = r * 12;
    const m = r * 6;
    const ia = rowBody[r * 2]! * 6;
    const ib = rowBody[r * 2 + 1]! * 6;
    const sa = rowF[f + 5]! * x;
    const sb = rowF[f + 6]! * x;
    for (let t = 0; t < 3; t++) {
      vl[ia + t] = vl[ia + t]! + sa * J[o + t]!;
      vl[ib + t] = vl[ib + t]! + sb * J[o + 6 + t]!;
      vl[ia + 3 + t] = vl[ia + 3 + t]! + x * MJ[m + t]!;
      vl[ib + 3 + t] = vl[ib + 3 + t]! + x * MJ[m + 3 + t]!;
    }
    lambda[r] = lambda[r]! + x;
  }

  private linkFriction(eqs: readonly Equation[]): void {
    // Contacts and friction pairs both appear in narrowphase order; pair them up in sequence.
    const contacts: number[] = [];
    const frictions: number[] = [];
    for (let r = 0; r < eqs.length; r++) {
      const e = eqs[r]!;
      if (e instanceof ContactEquation) contacts.push(r);
      else if (e instanceof FrictionEquation) frictions.push(r);
    }
    if (frictions.length !== 2 * contacts.length) return; // unexpected layout: keep cannon's bounds
    for (let k = 0; k < contacts.length; k++) {
      const cr = contacts[k]!;
      const c = eqs[cr] as ContactEquation;
      for (const fr of [frictions[2 * k]!, frictions[2 * k + 1]!]) {
        const f = eqs[fr] as FrictionEquation;
        if (f.bi === c.bi && f.bj === c.bj && f.ri.almostEquals(c.ri, 0)) this.rowContact[fr] = cr;
      }
    }
  }

  private applyWarmStart(eqs: readonly Equation[]): void {
    const { J, MJ, rowF, rowBody, lambda, vl } = this;
    for (let r = 0; r < eqs.length; r++) {
      const prev = lastImpulse.get(eqs[r]!);
      if (prev === undefined || prev === 0) continue;
      const f = r * 7;
      let l0 = prev * this.warmStart;
      if (l0 < rowF[f + 3]!) l0 = rowF[f + 3]!;
      else if (l0 > rowF[f + 4]!) l0 = rowF[f + 4]!;
      lambda[r] = l0;
      const o = r * 12;
      const m = r * 6;
      const ia = rowBody[r * 2]! * 6;
      const ib = rowBody[r * 2 + 1]! * 6;
      const sa = rowF[f + 5]! * l0;
      const sb = rowF[f + 6]! * l0;
      for (let k = 0; k < 3; k++) {
        vl[ia + k] = vl[ia + k]! + sa * J[o + k]!;
        vl[ib + k] = vl[ib + k]! + sb * J[o + 6 + k]!;
        vl[ia + 3 + k] = vl[ia + 3 + k]! + l0 * MJ[m + k]!;
        vl[ib + 3 + k] = vl[ib + 3 + k]! + l0 * MJ[m + 3 + k]!;
      }
    }
  }
}
