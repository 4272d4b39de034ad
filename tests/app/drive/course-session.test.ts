// The live course in drive mode: which slots the pilot drives with (the slots' own rule), and the
// session stepping the course pilot with the HUD's read-outs.
import { describe, expect, it } from 'vitest';
import { standingStartSeconds } from '../../../src/control/standing-start';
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
    // The preparation second, the pilot's standing start (drawn from the seed), one second of walking.
    const stand = Math.round(standingStartSeconds(1) * 60);
    for (let i = 0; i < 60 + stand; i++) s.step();
    expect(s.controllerName).toBe('stand');
    for (let i = 0; i < 60; i++) s.step();
    expect(s.time).toBeCloseTo((120 + stand) / 60, 6);
    expect(s.controllerName).toBe('walk');
    expect(s.slotLabel('walk')).toBe('sine gait (stand-in)');
    expect(s.health()).toBeNull();
    expect(s.done).toBe(false);
    expect(describeCourse(s)[0]).toBe(`course square running: 0/4 waypoints, ${((60 + stand) / 60).toFixed(0)} s`);
    expect(s.distance()).toBeGreaterThan(0.05); // the sine gait walks
    s.reset();
    expect(s.time).toBe(0);
    expect(() => new CourseSession(standIns(), 'moon')).toThrow(/no course 'moon' \(square, figure8\)/);
  });
});
