/**
 * Who drives a switching episode: a stander and a walker, and optionally a turning controller per
 * side that drives while that turn is held and the body is asked to walk (↑ with ← or →). Without
 * one, the walker drives the turn through the heading command alone. The same rule as the drive
 * mode's slots (src/app/drive/champion-slots.ts), for the course pilot and the switching runs.
 */
import type { ControllerSpec } from '../controllers/controller-spec';
import { mirroredSpec } from '../controllers/mirror';
import type { Turn } from './heading-commander';

/** What the schedule asks for: standing or walking (a turn is held on top of it). */
export type Role = 'stand' | 'walk';
export const ROLES: readonly Role[] = ['stand', 'walk'];

export type TurnRole = 'turn-left' | 'turn-right';
export const TURN_ROLES: readonly TurnRole[] = ['turn-left', 'turn-right'];

/** The switcher's names: a role, or the turning controller of a side. */
export type Driver = Role | TurnRole;

export type ControllerPair = Readonly<Record<Role, ControllerSpec>>;
/** Stand and walk, and the turning controllers there are. */
export type ControllerSet = ControllerPair & Readonly<Partial<Record<TurnRole, ControllerSpec>>>;

/**
 * The set with a missing side's turning controller as the mirror image of the other side's (the
 * body is left-right symmetric: src/controllers/mirror.ts); unchanged with both sides or none.
 */
export function withMirroredTurns(controllers: ControllerSet): ControllerSet {
  const left = controllers['turn-left'];
  const right = controllers['turn-right'];
  if (left && !right) return { ...controllers, 'turn-right': mirroredSpec(left) };
  if (right && !left) return { ...controllers, 'turn-left': mirroredSpec(right) };
  return controllers;
}

/** The turning controller's role for a held turn (+1 left, −1 right). */
export const turnRole = (turn: Turn): TurnRole => (turn > 0 ? 'turn-left' : 'turn-right');

/** Who drives `role` with `turn` held: the side's turning controller while walking, when there is one. */
export function driverFor(controllers: ControllerSet, role: Role, turn: Turn): Driver {
  if (role !== 'walk' || turn === 0) return role;
  const side = turnRole(turn);
  return controllers[side] ? side : 'walk';
}

/** The set's specs by driver, only those present (what attachSwitcher takes). */
export function driverSpecs(controllers: ControllerSet): Partial<Record<Driver, ControllerSpec>> {
  const out: Partial<Record<Driver, ControllerSpec>> = { stand: controllers.stand, walk: controllers.walk };
  for (const side of TURN_ROLES) {
    const spec = controllers[side];
    if (spec) out[side] = spec;
  }
  return out;
}

/** Each present driver's label (for reports). */
export function driverLabels(controllers: ControllerSet): Partial<Record<Driver, string>> {
  const out: Partial<Record<Driver, string>> = {};
  for (const [name, spec] of Object.entries(driverSpecs(controllers))) out[name as Driver] = spec.label;
  return out;
}
