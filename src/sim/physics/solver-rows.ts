/**
 * The solver's rows as flat typed arrays: each cannon equation's Jacobian, M⁻¹Jᵀ and scalars are
 * packed once per step, so that an iteration is a few multiply-adds per row instead of cannon's
 * method calls and a 3×3 product. Also the per-body velocity accumulators the rows write into.
 */
import { ContactEquation, FrictionEquation, type Equation, type World } from 'cannon-es';

/** cannon's equation subclasses declare computeB(h); the base class types it as (a, b, h). */
export interface RowEquation {
  computeB(h: number): number;
}

export class SolverRows {
  private cap = 0;
  J = new Float64Array(0); // 12 per row: spatialA, rotA, spatialB, rotB
  MJ = new Float64Array(0); // 6 per row: invI_A·rotA, invI_B·rotB
  rowF = new Float64Array(0); // 6 per row: B, invC, eps, min, max, invMassA, (invMassB at +6)
  rowBody = new Int32Array(0); // 2 per row
  rowContact = new Int32Array(0); // friction row → its contact row, else −1
  lambda = new Float64Array(0);
  vl = new Float64Array(0); // 6 per body: vlambda, wlambda
  /** 6 per body: scratch for a block solve's velocity change (as long as vl). */
  dv = new Float64Array(0);
  /** linkFriction's scratch: the step's contact and friction row indices. */
  private readonly contactRows: number[] = [];
  private readonly frictionRows: number[] = [];

  /** Room for n rows and nb bodies. */
  ensure(n: number, nb: number): void {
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
    }
  }

  /** Packs equation c as row r (λ = 0, no contact link); `coulomb` normalises friction directions. */
  pack(r: number, c: Equation, h: number, coulomb: boolean): void {
    const { J, MJ, rowF, rowBody, rowContact, lambda } = this;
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

  /** Links each friction row to its contact row (rowContact), for the Coulomb bound. */
  linkFriction(eqs: readonly Equation[]): void {
    // Contacts and friction pairs both appear in narrowphase order; pair them up in sequence.
    // The index lists are reused between steps (emptied, not reallocated).
    const contacts = this.contactRows;
    const frictions = this.frictionRows;
    contacts.length = 0;
    frictions.length = 0;
    for (let r = 0; r < eqs.length; r++) {
      const e = eqs[r]!;
      if (e instanceof ContactEquation) contacts.push(r);
      else if (e instanceof FrictionEquation) frictions.push(r);
    }
    if (frictions.length !== 2 * contacts.length) return; // unexpected layout: keep cannon's bounds
    for (let k = 0; k < contacts.length; k++) {
      const cr = contacts[k]!;
      const c = eqs[cr] as ContactEquation;
      for (let side = 0; side < 2; side++) {
        const fr = frictions[2 * k + side]!;
        const f = eqs[fr] as FrictionEquation;
        if (f.bi === c.bi && f.bj === c.bj && f.ri.almostEquals(c.ri, 0)) this.rowContact[fr] = cr;
      }
    }
  }

  /** Adds the accumulated velocity changes to the bodies (scaled by their linear/angular factors). */
  applyVelocities(bodies: World['bodies']): void {
    const vl = this.vl;
    for (let i = 0; i < bodies.length; i++) {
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
  }
}
