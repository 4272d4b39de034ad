import { describe, expect, it } from 'vitest';
import {
  chooseSlot,
  loadBundledChampions,
  scriptedFill,
  SLOT_NAMES,
  slotSpec,
} from '../../../src/app/drive/champion-slots';
import { DriveSession } from '../../../src/app/drive/drive-session';
import type { Controller } from '../../../src/sim/controller';

/** A slot whose controller counts how often it acted and was reset. */
function countingFill(label: string) {
  const stats = { acts: 0, resets: 0 };
  return {
    stats,
    fill: {
      origin: 'loaded' as const,
      label,
      file: null,
      connections: 0,
      create(): Controller {
        return {
          reset() {
            stats.resets++;
          },
          act(_i: Float64Array, _t: number, out: Float64Array) {
            stats.acts++;
            out.fill(0);
          },
        };
      },
    },
  };
}

describe('DriveSession', () => {
  it('switches slots without touching the body, logs each switch, and resets to a fresh spider', () => {
    const stand = countingFill('A');
    const walk = countingFill('B');
    const s = new DriveSession({ stand: stand.fill, walk: walk.fill }, 'stand');
    expect(s.controllerName).toBe('stand');
    for (let i = 0; i < 70; i++) s.step(); // 60 preparation steps, then 10 scored
    expect(stand.stats.acts).toBe(10);
    const before = s.sternumPosition({ x: 0, y: 0, z: 0 });
    const t = s.time;
    s.setController('walk');
    expect(s.time).toBe(t);
    expect(s.sternumPosition({ x: 0, y: 0, z: 0 })).toEqual(before);
    expect(walk.stats.resets).toBeGreaterThan(0); // the incoming network starts clean
    s.step();
    expect(walk.stats.acts).toBe(1);
    s.setController('walk'); // already active: not a switch
    expect(s.switches).toEqual([{ time: t, slot: 'walk' }]);
    expect(() => s.setController('fly')).toThrow(/unknown drive slot 'fly'/);
    s.reset();
    expect(s.time).toBe(0);
    expect(s.switches).toEqual([]);
    expect(s.controllerName).toBe('walk');
    expect(s.health()).toBeNull();
  });

  it('assigning the active slot takes over at once', () => {
    const a = countingFill('A');
    const b = countingFill('B');
    const s = new DriveSession({ stand: a.fill, walk: scriptedFill('walk') }, 'stand');
    for (let i = 0; i < 61; i++) s.step();
    const actsBefore = a.stats.acts;
    s.assign('stand', b.fill);
    s.step();
    expect(a.stats.acts).toBe(actsBefore);
    expect(b.stats.acts).toBe(1);
    expect(s.fill('stand').label).toBe('B');
  });

  it('the scripted stand-ins: the sine gait walks forward and the rest pose stops it', () => {
    const s = new DriveSession({ stand: scriptedFill('stand'), walk: scriptedFill('walk') }, 'stand');
    for (let i = 0; i < 60; i++) s.step();
    s.setController('walk');
    for (let i = 0; i < 300; i++) s.step();
    expect(s.distance()).toBeGreaterThan(1);
    s.setController('stand');
    for (let i = 0; i < 120; i++) s.step();
    const p0 = s.sternumPosition({ x: 0, y: 0, z: 0 });
    for (let i = 0; i < 30; i++) s.step();
    const p1 = s.sternumPosition({ x: 0, y: 0, z: 0 });
    expect(Math.hypot(p1.x - p0.x, p1.z - p0.z) / 0.5).toBeLessThan(0.1);
  });
});

describe('loadBundledChampions', () => {
  it('falls back to the scripted stand-ins, with a note each, when the files are missing or not genomes; a slot without one stays empty, quietly', async () => {
    const fetcher = (async (url: string) =>
      url.endsWith('stand.json')
        ? new Response('nope', { status: 404 })
        : new Response('<!doctype html><html></html>', { status: 200 })) as unknown as typeof fetch;
    const r = await loadBundledChampions('./', fetcher);
    for (const slot of SLOT_NAMES) expect(r.fills[slot].origin).toBe(slotSpec(slot).standIn ? 'scripted' : 'empty');
    expect(r.notes).toHaveLength(2);
    expect(r.notes.join('\n')).toMatch(/HTTP 404/);
  });

  it('an invalid genome file is a fallback too, named in the note', async () => {
    const fetcher = (async () =>
      new Response('{"format":"spider-evolution/genome","version":1}', { status: 200 })) as unknown as typeof fetch;
    const r = await loadBundledChampions('./', fetcher);
    expect(r.fills.walk.origin).toBe('scripted');
    expect(r.notes.find((n) => n.includes('walk'))).toMatch(/genomes\/walk\.json/);
  });
});

describe('DriveSession turning', () => {
  const DEG = Math.PI / 180;

  it('a held turn moves the heading command at 60°/s, at most 60° past the turn made; a takeover restarts it from 0', () => {
    // The sine gait ignores the yaw input, so the body hardly turns and the command meets its limit.
    const s = new DriveSession({ stand: scriptedFill('stand'), walk: scriptedFill('walk') }, 'walk');
    s.turn = 1;
    for (let i = 0; i < 60; i++) s.step(); // the preparation second: nothing is commanded yet
    expect(s.headingCommand).toBe(0);
    for (let i = 0; i < 30; i++) s.step(); // half a second held
    expect(s.headingCommand).toBeCloseTo(30 * DEG, 6);
    for (let i = 0; i < 120; i++) s.step(); // two more seconds: held at the limit
    const turned = s.headingCommand;
    expect(turned).toBeGreaterThan(50 * DEG);
    expect(turned).toBeLessThan(70 * DEG);
    expect(s.commandedHeading).not.toBeNull();
    s.turn = 0;
    s.step();
    expect(s.headingCommand).toBeCloseTo(turned, 1); // letting go leaves the command where it was
    s.turn = -1;
    for (let i = 0; i < 30; i++) s.step();
    expect(s.headingCommand).toBeLessThan(turned - 25 * DEG); // the right turn brings it back
    s.setController('stand');
    expect(s.headingCommand).toBe(0);
    s.turn = 0;
    s.step();
    expect(Math.abs(s.headingCommand)).toBeLessThan(1e-9);
    expect(s.commandedHeading).toBeNull();
  });

  it('an empty slot cannot be switched to; chooseSlot prefers a slot holding a genome', () => {
    const steer = countingFill('S');
    const s = new DriveSession({}, 'stand');
    expect(s.fill('steer').origin).toBe('empty');
    expect(() => s.setController('steer')).toThrow(/steer slot is empty/);
    expect(chooseSlot(s.allFills, 'walk', null)).toBe('walk');
    expect(chooseSlot(s.allFills, 'walk', 'left')).toBe('walk');
    expect(chooseSlot(s.allFills, 'stand', 'right')).toBe('stand');
    s.assign('steer', steer.fill);
    expect(chooseSlot(s.allFills, 'walk', null)).toBe('steer');
    expect(chooseSlot(s.allFills, 'stand', null)).toBe('stand');
    s.setController('steer');
    expect(s.controllerName).toBe('steer');
  });

  it('a turning slot serves walking with its turn held, after steer and before the walker', () => {
    const left = countingFill('L');
    const s = new DriveSession({}, 'stand');
    expect(chooseSlot(s.allFills, 'walk', 'left')).toBe('walk'); // no turning genome: the walker turns by command
    s.assign('turn-left', left.fill);
    expect(chooseSlot(s.allFills, 'walk', 'left')).toBe('turn-left');
    expect(chooseSlot(s.allFills, 'walk', 'right')).toBe('turn-right'); // the left genome, mirrored
    expect(chooseSlot(s.allFills, 'walk', null)).toBe('walk');
    expect(chooseSlot(s.allFills, 'stand', 'left')).toBe('stand');
    s.assign('steer', countingFill('S').fill);
    expect(chooseSlot(s.allFills, 'walk', 'left')).toBe('steer');
  });

  it("a turning slot without a genome drives as its twin's mirror image, and follows it", () => {
    const left = countingFill('L');
    const s = new DriveSession({ 'turn-left': left.fill }, 'stand');
    expect(s.fill('turn-right')).toMatchObject({ origin: 'mirrored', label: 'L (mirrored)' });
    expect(chooseSlot(s.allFills, 'walk', 'right')).toBe('turn-right');
    for (let i = 0; i < 61; i++) s.step();
    s.setController('turn-right');
    const acts = left.stats.acts;
    s.step();
    expect(left.stats.acts).toBe(acts + 1); // the mirror is the left genome, acting on reflected inputs
    const right = countingFill('R');
    s.assign('turn-right', right.fill); // a genome of its own replaces the mirror
    expect(s.fill('turn-right').origin).toBe('loaded');
    s.assign('turn-left', scriptedFill('turn-left')); // now the left slot mirrors the right
    expect(s.fill('turn-left')).toMatchObject({ origin: 'mirrored', label: 'R (mirrored)' });
    s.assign('turn-right', scriptedFill('turn-right')); // no genome on either side: both empty
    expect(s.fill('turn-left').origin).toBe('empty');
    expect(s.fill('turn-right').origin).toBe('empty');
  });
});
