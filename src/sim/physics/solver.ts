/**
 * A projected Gauss–Seidel solver over flat typed arrays, a drop-in for cannon-es's GSSolver.
 *
 * Same equations and the same update as GSSolver (with `order: 'cannon'`, `coulomb: false` and no
 * warm start it gives bit-identical results, which a test checks), but each row's Jacobian and
 * M⁻¹Jᵀ are packed once per step (solver-rows.ts), so an iteration is a few multiply-adds per row
 * (row-impulses.ts) instead of method calls and a 3×3 product. This file orders the rows and runs
 * the step; the hinge tree's exact block (tree-coupling.ts) and its position correction
 * (tree-projection.ts) live apart. Options:
 *  - coulomb: bound each friction row by μ × its contact's current normal impulse (Coulomb's law,
 *    as Bullet does) instead of cannon's μ·g·(reduced mass) per step;
 *  - order 'joints-first': joint rows, then contacts, then friction (friction sees the normal
 *    impulse of the same iteration);
 *  - warmStart: start each persistent (joint) row from a fraction of its last impulse.
 */
import { ContactEquation, FrictionEquation, Solver, type Equation, type World } from 'cannon-es';
import { applyWarmStart, storeMultipliers, sweepRows } from './row-impulses';
import { SolverRows } from './solver-rows';
import { TreeCoupling } from './tree-coupling';
import { TreeProjection } from './tree-projection';
import type { TreeHinge } from './tree-solve';

export interface FlatSolverOptions {
  coulomb?: boolean;
  /** Friction coefficient for Coulomb mode. */
  friction?: number;
  order?: 'cannon' | 'joints-first';
  /** 0 = off; else the fraction of last step's impulse each joint row starts from. */
  warmStart?: number;
}

const NO_TREE_ROW_SET: ReadonlySet<Equation> = new Set();
const NO_TREE_ROWS: readonly Equation[] = [];

export class FlatSolver extends Solver {
  iterations = 10;
  tolerance = 1e-7;
  coulomb: boolean;
  friction: number;
  order: 'cannon' | 'joints-first';
  warmStart: number;

  private readonly rows = new SolverRows();
  private ordered: Equation[] = [];
  private tree: TreeCoupling | null = null;
  private projection: TreeProjection | null = null;

  constructor(options: FlatSolverOptions = {}) {
    super();
    this.coulomb = options.coulomb ?? false;
    this.friction = options.friction ?? 0.3;
    this.order = options.order ?? 'cannon';
    this.warmStart = options.warmStart ?? 0;
  }

  /**
   * Solve these hinges' bilateral rows (rows[k] = the HINGE_ROWS rows of hinge k) exactly each iteration
   * (see tree-solve.ts) instead of row by row. Bodies are world.bodies indices.
   */
  useTree(
    bodies: readonly number[],
    root: number,
    hinges: readonly TreeHinge[],
    rows: readonly Equation[][],
    constraints: readonly { update(): void }[] = [],
  ): void {
    this.tree = new TreeCoupling(bodies, root, hinges, rows, constraints);
    this.projection = new TreeProjection(this.tree);
  }

  /** Rows in solve order. */
  private arrange(): Equation[] {
    const eqs = this.equations;
    const out = this.ordered;
    out.length = 0;
    const tree = this.tree?.rowSet ?? NO_TREE_ROW_SET;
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
    const treeRows = this.tree?.rows ?? NO_TREE_ROWS;
    for (let i = 0; i < treeRows.length; i++) out.push(treeRows[i]!);
    return out;
  }

  override solve(dt: number, world: World): number {
    const eqs = this.arrange();
    const n = eqs.length;
    const bodies = world.bodies;
    const nb = bodies.length;
    if (n === 0) return 0;
    for (let i = 0; i < nb; i++) bodies[i]!.updateSolveMassProperties();
    const rows = this.rows;
    rows.ensure(n, nb);
    const tree = this.tree;
    tree?.ensureBodies(nb);
    const h = dt;
    const coulomb = this.coulomb;

    for (let r = 0; r < n; r++) rows.pack(r, eqs[r]!, h, coulomb);
    if (this.coulomb) rows.linkFriction(eqs);
    rows.vl.fill(0, 0, nb * 6);
    if (this.warmStart > 0) applyWarmStart(rows, eqs, this.warmStart);

    const nT = tree ? tree.rows.length : 0;
    const nS = n - nT;
    if (tree) tree.prepare(rows, bodies, nS);
    const mu = this.friction;
    const tolSquared = this.tolerance * this.tolerance;
    let iter = 0;
    for (iter = 0; iter !== this.iterations; iter++) {
      let tot = sweepRows(rows, nS, coulomb, mu);
      if (tree) tot += tree.blockStep(rows, nS);
      if (tot * tot < tolSquared) break;
    }

    if (tree) tree.recordSaturation(rows, nS);
    rows.applyVelocities(bodies);
    storeMultipliers(rows, eqs, 1 / h, this.warmStart);
    return iter;
  }

  /**
   * Post-stabilisation of the tree's hinges (see tree-projection.ts): moves the bodies so that the
   * hinge rows' position errors vanish; returns the largest error found (before correcting), 0
   * without a tree.
   */
  project(world: World, tolerance = 0, refactor = true): number {
    return this.projection ? this.projection.project(world, tolerance, refactor) : 0;
  }
}
