// The live course in drive mode: which slots the pilot drives with (the slots' own rule), and the
// session stepping the course pilot with the HUD's read-outs.
import { describe, expect, it } from 'vitest';
import { scriptedFill, SLOT_NAMES, type SlotFill, type SlotName } from '../../../src/app/drive/champion-slots';
import { CourseSession, courseControllers, describeCourse } from '../../../src/app/drive/course-session';
import { SCRIPTED_CONTROLLERS } from '../../../src/controllers/scripted-controllers';

const standIns = (): Record<SlotName, SlotFill> =>
  Object.fromEntries(SLOT_NAMES.map((s) => [s, scriptedFill(s)])) as Record<SlotName, SlotFill>;

/** A slot holding "a genome": the sine gait under a loaded origin, so that the slot rule counts it. */
const loaded = (label: string): SlotFill => ({
  origin: 'loaded',
  label,
  file: null,
  connections: 0,
  create: SCRIPTED_CONTROLLERS['sine-gait'].create,
});

describe('courseControllers', () => {
  it('drives with the slots that would serve the keys: stand-ins, and a turning slot only when it holds a genome', () => {
    const plain = courseControllers(standIns());
    expect(Object.keys(plain.set).sort()).toEqual(['stand', 'walk']);
    expect(plain.slots).toEqual({ stand: 'stand', walk: 'walk' });

    const fills = { ...standIns(), 'turn-left': loaded('curve left') };
    const withLeft = courseControllers(fills);
    expect(withLeft.slots).toEqual({ stand: 'stand', walk: 'walk', 'turn-left': 'turn-left' });
    expect(withLeft.set['turn-left']!.label).toBe('curve left');

    // a steering genome serves ↑ and both turns: it walks, and no turning slot is used
    const steer = courseControllers({ ...fills, steer: loaded('steerer') });
    expect(steer.slots).toEqual({ stand: 'stand', walk: 'steer' });
  });
});

describe('CourseSession', () => {
  it('steps the pilot on the square: the course line, progress lines, and a reset to a fresh start', () => {
    const s = new CourseSession(standIns(), 'square');
    expect(s.course.name).toBe('square');
    expect(s.courseLine.length).toBe(2 * (s.course.waypoints.length + 1)); // from the start (0, 0)
    for (let i = 0; i < 120; i++) s.step(); // the preparation second, then one scored second
    expect(s.time).toBeCloseTo(2, 6);
    expect(s.controllerName).toBe('walk');
    expect(s.slotLabel('walk')).toBe('sine gait (stand-in)');
    expect(s.health()).toBeNull();
    expect(s.done).toBe(false);
    expect(describeCourse(s)[0]).toMatch(/^course square running: 0\/4 waypoints, 1 s$/);
    expect(s.distance()).toBeGreaterThan(0.05); // the sine gait walks
    s.reset();
    expect(s.time).toBe(0);
    expect(() => new CourseSession(standIns(), 'moon')).toThrow(/no course 'moon' \(square, figure8\)/);
  });
});
