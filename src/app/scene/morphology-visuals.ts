/** The renderer's view of the project's morphology: shape and place of each body, in body order. */
import type { Morphology } from '../../sim/morphology/morphology';
import type { BodyVisual } from './body-visual';

export function visualsFromMorphology(m: Morphology): BodyVisual[] {
  return m.bodies.map((b) => ({ name: b.name, side: b.side, segment: b.segmentIndex ?? -1, shape: b.shape }));
}
