import { describe, expect, it } from 'vitest';
import { parseCourse } from '../../src/control/course';
import { runCourse } from '../../src/control/course-run';
import { SCRIPTED_CONTROLLERS } from '../../src/controllers/scripted-controllers';

const specs = { stand: SCRIPTED_CONTROLLERS['rest-pose'], walk: SCRIPTED_CONTROLLERS['sine-gait'] };
const line = (z: number, timeLimitSeconds: number) =>
  parseCourse({ format: 'spider-evolution/course', version: 1, name: 'line', waypoints: [[0, z]], timeLimitSeconds });

describe('course run', () => {
  it('the scripted gait walks a straight course to its end, on the line, and stops there', () => {
    const r = runCourse(line(2, 20), specs, 1);
    expect(r.finished).toBe(true);
    expect(r.waypointsReached).toBe(1);
    expect(r.seconds).toBeLessThan(20);
    expect(r.falls).toBe(0);
    expect(r.maxPathError).toBeLessThan(1);
    expect(r.speed).toBeGreaterThan(0.1);
    expect(runCourse(line(2, 20), specs, 1)).toEqual(r); // a pure function of its inputs
  });

  it('stands a moment drawn from the seed before walking, so seeds are different runs', () => {
    const [a, b] = [1, 2].map((seed) => runCourse(line(2, 20), specs, seed));
    for (const r of [a!, b!]) {
      expect(r.standSeconds).toBeGreaterThanOrEqual(0.5);
      expect(r.standSeconds).toBeLessThanOrEqual(2);
      expect(r.seconds).toBeGreaterThan(r.standSeconds);
    }
    expect(a!.standSeconds).not.toBe(b!.standSeconds);
    expect(a!.seconds).not.toBe(b!.seconds);
  });

  it('reports an unfinished course when time runs out', () => {
    const r = runCourse(line(50, 2), specs, 1);
    expect(r.finished).toBe(false);
    expect(r.waypointsReached).toBe(0);
    expect(r.seconds).toBeCloseTo(2, 6);
  });
});
