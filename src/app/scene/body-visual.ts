/**
 * What the renderer needs to know about one rigid body: its collision shape (drawn as is, so the
 * picture is the physics) and where it sits on the spider (for its colour). Built from the
 * project's morphology by `visualsFromMorphology`; kept separate so the scene never depends on the
 * morphology file's full type.
 */

export type ShapeVisual =
  | { type: 'box'; halfExtents: readonly [number, number, number] }
  | { type: 'sphere'; radius: number }
  /** A cone along the body's local +z axis, apex at +height/2, base at -height/2. */
  | { type: 'cone'; radius: number; height: number };

export type Side = 'left' | 'right' | 'center';

export interface BodyVisual {
  name: string;
  side: Side;
  /** 0..4 for trochanter..tarsus; -1 for the centre bodies. */
  segment: number;
  shape: ShapeVisual;
}
