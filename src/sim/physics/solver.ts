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
import { ContactEquation, FrictionEquation, Solver, type Equation, type World } from 'cannon-es';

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

  constructor(options: FlatSolverOptions = {}) {
    super();
    this.coulomb = options.coulomb ?? false;
    this.friction = options.friction ?? 0.3;
    this.order = options.order ?? 'cannon';
    this.warmStart = options.warmStart ?? 0;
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
    if (this.vl.length < nb * 6) this.vl = new Float64Array(nb * 6);
  }

  /** Rows in solve order. */
  private arrange(): Equation[] {
    const eqs = this.equations;
    const out = this.ordered;
    out.length = 0;
    if (this.order === 'cannon') {
      for (let i = 0; i < eqs.length; i++) out.push(eqs[i]!);
      return out;
    }
    for (let pass = 0; pass < 3; pass++) {
      for (let i = 0; i < eqs.length; i++) {
        const e = eqs[i]!;
        const kind = e instanceof FrictionEquation ? 2 : e instanceof ContactEquation ? 1 : 0;
        if (kind === pass) out.push(e);
      }
    }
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

    for (let r = 0; r < n; r++) {
      const c = eqs[r]!;
      const bi = c.bi;
      const bj = c.bj;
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
    }
    if (this.coulomb) this.linkFriction(eqs);
    vl.fill(0, 0, nb * 6);
    if (this.warmStart > 0) this.applyWarmStart(eqs);

    const mu = this.friction;
    const coulomb = this.coulomb;
    const tolSquared = this.tolerance * this.tolerance;
    let iter = 0;
    for (iter = 0; iter !== this.iterations; iter++) {
      let tot = 0.0;
      for (let r = 0; r < n; r++) {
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
      if (tot * tot < tolSquared) break;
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
