/**
 * The body grid: the one layout shared by the simulation's sensors and actuators and by the
 * HyperNEAT substrate. Each of the substrate's three layers is a 7×8 grid laid out like the
 * body: one column per leg, one row per kind of signal.
 *
 * Slot order (the index into a 56-value input or output vector) is row-major, rows in the order
 * the thesis program wrote them (its substrate files list them this way: misc, contact, then the
 * five joints alphabetically), columns L1..L4 then R1..R4. Keeping that order makes our decoded
 * networks comparable link for link with MultiNEAT's decodes of the thesis champions.
 */

export const LEG_NAMES = ['L1', 'L2', 'L3', 'L4', 'R1', 'R2', 'R3', 'R4'] as const;
export type LegName = (typeof LEG_NAMES)[number];
export const LEG_COUNT = 8;

/** Column x coordinate of each leg, front leg outermost (thesis substrate files). */
export const LEG_X: readonly number[] = [-1, -0.71, -0.42, -0.14, 1, 0.71, 0.42, 0.14];

/** Leg segments from the body outwards; every segment has one actuated hinge. */
export const SEGMENT_NAMES = ['Trochanter', 'Femur', 'Patella', 'Tibia', 'Tarsus'] as const;
export type SegmentName = (typeof SEGMENT_NAMES)[number];
export const SEGMENT_COUNT = 5;

export type RowName = 'misc' | 'contact' | SegmentName;

/** Rows in slot order, with their y coordinate on the substrate. */
export const ROWS: readonly { readonly name: RowName; readonly y: number }[] = [
  { name: 'misc', y: 1.0 },
  { name: 'contact', y: 0.66 },
  { name: 'Femur', y: -0.66 },
  { name: 'Patella', y: -0.33 },
  { name: 'Tarsus', y: 0.33 },
  { name: 'Tibia', y: 0.0 },
  { name: 'Trochanter', y: -1.0 },
];
export const ROW_COUNT = 7;
export const SLOT_COUNT = ROW_COUNT * LEG_COUNT; // 56

/** z coordinate of each substrate layer. */
export const LAYER_Z = { input: -1, hidden: 0, output: 1 } as const;

/** Misc row: which column holds which body signal (the thesis program used slots 0, 1, 2, 3, 7). */
export const MISC_SLOTS = { pitch: 0, roll: 1, yaw: 2, sin2t: 3, cos2t: 7 } as const;

/**
 * Misc slots the sensors leave 0 and a controller with turnInputGain fills (thesis layout): the
 * heading error times the clock (core/hyperneat/controller-settings.ts).
 */
export const TURN_SLOTS = { sin: 4, cos: 5 } as const;

export function rowIndex(name: RowName): number {
  const idx = ROWS.findIndex((r) => r.name === name);
  if (idx < 0) throw new Error(`unknown body-grid row '${name}'`);
  return idx;
}

/** Slot of (row, leg column) in a 56-value vector. */
export function slotOf(row: RowName, leg: number): number {
  return rowIndex(row) * LEG_COUNT + leg;
}

/** Slot of the joint of `segment` on `leg` (0..7 for L1..R4), for inputs and outputs alike. */
export function jointSlot(leg: number, segment: number): number {
  return slotOf(SEGMENT_NAMES[segment]!, leg);
}

/** Slot of the foot-contact input of `leg`. */
export function contactSlot(leg: number): number {
  return slotOf('contact', leg);
}

/** Substrate coordinates (x, y) of a slot. */
export function slotXY(slot: number): { x: number; y: number } {
  const row = ROWS[Math.floor(slot / LEG_COUNT)];
  if (!row || slot < 0) throw new Error(`slot ${slot} outside 0..${SLOT_COUNT - 1}`);
  return { x: LEG_X[slot % LEG_COUNT]!, y: row.y };
}
