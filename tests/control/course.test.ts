import { describe, expect, it } from 'vitest';
import { FIGURE8, SQUARE, coursePolyline, distanceToPolyline, parseCourse } from '../../src/control/course';
import { DEFAULT_HEADING_COMMANDER, HeadingCommander, commanderSettingsFor } from '../../src/control/heading-commander';
import { wrapAngle } from '../../src/core/math/angles';

const DEG = Math.PI / 180;

describe('courses', () => {
  it('the square has four 6-unit legs back to the start', () => {
    const line = coursePolyline(SQUARE);
    expect(Array.from(line)).toEqual([0, 0, 0, 6, 6, 6, 6, 0, 0, 0]);
    expect(FIGURE8.waypoints).toHaveLength(8);
  });

  it('measures the distance to the course line', () => {
    const line = coursePolyline(SQUARE);
    expect(distanceToPolyline(line, 0.5, 3)).toBeCloseTo(0.5, 12); // beside the first leg
    expect(distanceToPolyline(line, 3, 3)).toBeCloseTo(3, 12); // the middle of the square
    expect(distanceToPolyline(line, -1, 7)).toBeCloseTo(Math.SQRT2, 12); // outside the first corner
  });

  it('validates a course file and names the field', () => {
    const ok = parseCourse({ format: 'spider-evolution/course', version: 1, name: 'line', waypoints: [[0, 5]] });
    expect(ok.reachRadius).toBe(0.75);
    expect(() =>
      parseCourse({ format: 'spider-evolution/course', version: 1, name: 'x', waypoints: [[0, Number.NaN]] }, 'c.json'),
    ).toThrow(/c\.json: waypoints\[0\]\[1\]/);
    expect(() =>
      parseCourse({ format: 'spider-evolution/course', version: 1, name: 'x', waypoints: [], extra: 1 }),
    ).toThrow(/waypoints.*; .*extra|extra.*waypoints/s);
  });
});

describe('HeadingCommander', () => {
  const dt = 0.1;
  it('moves the command at the set rate while a turn is held, from 0 at each takeover', () => {
    const h = new HeadingCommander({ rate: 60 * DEG, maxLead: 1000 });
    let heading = 1; // any world heading
    for (let i = 0; i < 10; i++) h.update(1, heading, dt);
    expect(h.command).toBeCloseTo(60 * DEG, 12);
    for (let i = 0; i < 5; i++) h.update(-1, heading, dt);
    expect(h.command).toBeCloseTo(30 * DEG, 12);
    h.reset();
    heading = 2;
    expect(h.update(0, heading, dt)).toBe(0);
  });

  it('keeps the command within maxLead of the turn actually made, across ±180°', () => {
    const h = new HeadingCommander({ rate: 90 * DEG, maxLead: 45 * DEG });
    let heading = 170 * DEG;
    for (let i = 0; i < 20; i++) h.update(1, heading, dt); // the body does not turn
    expect(h.command).toBeCloseTo(45 * DEG, 12);
    for (let i = 0; i < 20; i++) {
      heading = heading + 5 * DEG; // now it turns left 50°/s, wrapping past 180°
      if (heading > Math.PI) heading -= 2 * Math.PI;
      h.update(1, heading, dt);
    }
    expect(h.turnedSinceTakeover).toBeCloseTo(100 * DEG, 9);
    expect(h.command).toBeCloseTo(145 * DEG, 9);
    expect(wrapAngle(-170 * DEG - 170 * DEG)).toBeCloseTo(20 * DEG, 12);
  });

  it('a command left beyond the lead moves back at once when the other key is held', () => {
    // The drive test's case: ← held, let go, the body then turns right until the command is more
    // than maxLead ahead of it; holding → must bring the command back from the first step.
    const h = new HeadingCommander({ rate: 60 * DEG, maxLead: 60 * DEG });
    let heading = 0;
    for (let i = 0; i < 10; i++) h.update(1, heading, dt); // 60° asked, the body stands still
    for (let i = 0; i < 10; i++) h.update(0, (heading -= 2 * DEG), dt); // the body turns 20° right
    expect(h.command).toBeCloseTo(60 * DEG, 12); // not dragged down with it
    expect(h.command).toBeGreaterThan(h.turnedSinceTakeover + 60 * DEG);
    h.update(-1, heading, dt);
    expect(h.command).toBeCloseTo(54 * DEG, 12);
    for (let i = 0; i < 10; i++) h.update(-1, heading, dt);
    expect(h.command).toBeCloseTo(-6 * DEG, 9);
    // Symmetric on the right.
    const r = new HeadingCommander({ rate: 60 * DEG, maxLead: 60 * DEG });
    heading = 0;
    for (let i = 0; i < 10; i++) r.update(-1, heading, dt);
    for (let i = 0; i < 10; i++) r.update(0, (heading += 2 * DEG), dt);
    r.update(1, heading, dt);
    expect(r.command).toBeCloseTo(-54 * DEG, 12);
  });

  it('commands a controller as it was trained: its steer rate and lead, else the keys', () => {
    expect(commanderSettingsFor(undefined)).toBe(DEFAULT_HEADING_COMMANDER);
    expect(commanderSettingsFor({})).toBe(DEFAULT_HEADING_COMMANDER);
    const trained = commanderSettingsFor({ command: { rateDegrees: 24, maxLeadDegrees: 30 } });
    expect(trained.rate).toBeCloseTo(24 * DEG, 12);
    expect(trained.maxLead).toBeCloseTo(30 * DEG, 12);
    expect(commanderSettingsFor({ command: { rateDegrees: 24 } }).maxLead).toBeCloseTo(Math.PI, 12);
    // A takeover may change how the command moves from then on.
    const h = new HeadingCommander();
    h.reset(trained);
    for (let i = 0; i < 10; i++) h.update(1, 0.5 + i * 0.1, dt); // the body turns faster than asked
    expect(h.command).toBeCloseTo(24 * DEG, 12);
    expect(() => h.reset({ rate: 0, maxLead: 1 })).toThrow(/positive/);
  });
});
