import { describe, expect, it } from 'vitest';
import { readFileSync } from 'node:fs';
import { runWalkingTurn, runWalkingTurnExperiment } from '../../src/control/walking-turn';
import { genomeFileSpec } from '../../src/controllers/controller-spec';
import { mirroredSpec } from '../../src/controllers/mirror';
import { SCRIPTED_CONTROLLERS } from '../../src/controllers/scripted-controllers';
import { parseGenomeFile } from '../../src/evolution/genome-files';

const bundled = (name: string) => {
  const path = new URL(`../../public/genomes/${name}.json`, import.meta.url);
  return genomeFileSpec(name, parseGenomeFile(readFileSync(path, 'utf8'), path.pathname));
};

describe('a controller commanded as it was trained', () => {
  it("carries its genome file's steer rate and lead, and its mirror keeps them", () => {
    const path = new URL('../../public/genomes/walk.json', import.meta.url);
    const file = parseGenomeFile(readFileSync(path, 'utf8'), 'walk.json');
    expect(genomeFileSpec('walk', file).command).toBeUndefined(); // the walker followed no schedule
    const steer = { ...(file.task!.steer as object), turnRateDegrees: 24, maxLeadDegrees: 60 };
    const turner = genomeFileSpec('turn', { ...file, task: { ...file.task, steer } });
    expect(turner.command).toEqual({ rateDegrees: 24, maxLeadDegrees: 60 });
    expect(mirroredSpec(turner).command).toEqual(turner.command);
  });
});

describe('the walking turn', () => {
  const set = { stand: bundled('stand'), walk: bundled('walk') };

  it('measures the straight walk before the key, and is a pure function of its inputs', () => {
    const r = runWalkingTurn(set, 'left', 1, { straightSeconds: 2, limitSeconds: 0.5 });
    expect(r.straightSpeed).toBeGreaterThan(0.5); // the bundled walker: ~1.5 units/s once under way
    expect(r.turnSpeed).toBeGreaterThan(0);
    expect(r.relativeSpeed).toBeCloseTo(r.turnSpeed / r.straightSpeed, 12);
    expect(r.turn90Seconds).toBeNull(); // the walker alone turns far slower than 90° in half a second
    expect(runWalkingTurn(set, 'left', 1, { straightSeconds: 2, limitSeconds: 0.5 })).toEqual(r);
    // Another seed stands for another moment first: another run.
    expect(runWalkingTurn(set, 'left', 2, { straightSeconds: 2, limitSeconds: 0.5 }).straightSpeed).not.toBe(
      r.straightSpeed,
    );
  });

  it('times the turn to 90° when one is made, and sums the runs', () => {
    // The scripted gait stands in for both sides here; a real turning controller is checked with
    // the bundled one (tests/evolution/bundled-champions.test.ts).
    const gait = SCRIPTED_CONTROLLERS['sine-gait'];
    const r = runWalkingTurnExperiment({ ...set, 'turn-left': gait }, ['left', 'right'], 1, 1, {
      straightSeconds: 2,
      limitSeconds: 0.5,
    });
    expect(r.runs.map((x) => x.side)).toEqual(['left', 'right']);
    expect(r.controllers['turn-left']).toBe(gait.label);
    expect(r.totals.runs).toBe(2);
    expect(r.totals.turned).toBe(r.runs.filter((x) => x.turn90Seconds !== null).length);
    expect(r.totals.falls).toBe(r.runs[0]!.falls + r.runs[1]!.falls);
    expect(() => runWalkingTurn(set, 'left', 1, { straightSeconds: 1 })).toThrow(/straightSeconds/);
  });
});
