// A controller's mirror image: the sensor vector reflected (legs swapped, roll and yaw negated),
// the outputs' legs swapped back, and on the real rig the bundled walker's mirror still walks.
import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { contactSlot, jointSlot, LEG_COUNT, MISC_SLOTS, SLOT_COUNT } from '../../src/core/layout/body-grid';
import { type ControllerSpec, genomeFileSpec } from '../../src/controllers/controller-spec';
import { episodeController } from '../../src/controllers/episode-switcher';
import { MirroredController, mirroredSpec, mirrorInputs } from '../../src/controllers/mirror';
import { IDLE } from '../../src/controllers/scripted-controllers';
import { parseGenomeFile } from '../../src/evolution/genome-files';
import type { Controller } from '../../src/sim/controller';
import { Episode } from '../../src/sim/episode';

const ramp = () => Float64Array.from({ length: SLOT_COUNT }, (_, i) => (i + 1) / 100);

describe('mirrorInputs', () => {
  it('swaps each left leg with its right twin, negates roll and yaw, keeps pitch and the clock; twice is the identity', () => {
    const v = ramp();
    const m = mirrorInputs(v, new Float64Array(SLOT_COUNT));
    for (let leg = 0; leg < LEG_COUNT; leg++) {
      const twin = (leg + LEG_COUNT / 2) % LEG_COUNT;
      expect(m[contactSlot(leg)]).toBe(v[contactSlot(twin)]);
      for (let seg = 0; seg < 5; seg++) expect(m[jointSlot(leg, seg)]).toBe(v[jointSlot(twin, seg)]);
    }
    expect(m[MISC_SLOTS.pitch]).toBe(v[MISC_SLOTS.pitch]);
    expect(m[MISC_SLOTS.roll]).toBe(-v[MISC_SLOTS.roll]!);
    expect(m[MISC_SLOTS.yaw]).toBe(-v[MISC_SLOTS.yaw]!);
    expect(m[MISC_SLOTS.sin2t]).toBe(v[MISC_SLOTS.sin2t]);
    expect(m[MISC_SLOTS.cos2t]).toBe(v[MISC_SLOTS.cos2t]);
    expect(mirrorInputs(m, new Float64Array(SLOT_COUNT))).toEqual(v);
  });
});

describe('MirroredController', () => {
  it('gives the original the mirrored inputs and swaps its outputs back', () => {
    const seen: Float64Array[] = [];
    let resets = 0;
    // Outputs that depend on the inputs asymmetrically: out[i] = 2·in[i] + the yaw input.
    const inner: Controller = {
      reset: () => void resets++,
      act(inputs, _t, outputs) {
        seen.push(inputs.slice());
        for (let i = 0; i < SLOT_COUNT; i++) outputs[i] = 2 * inputs[i]! + inputs[MISC_SLOTS.yaw]!;
      },
    };
    const c = new MirroredController(inner);
    const v = ramp();
    const out = new Float64Array(SLOT_COUNT);
    c.act(v, 0, out);
    const mv = mirrorInputs(v, new Float64Array(SLOT_COUNT));
    expect(seen[0]).toEqual(mv);
    // The mirror's left trochanter does what the original's right one did in the mirrored world.
    const l1 = jointSlot(0, 0);
    const r1 = jointSlot(LEG_COUNT / 2, 0);
    expect(out[l1]).toBeCloseTo(2 * mv[r1]! + mv[MISC_SLOTS.yaw]!, 12);
    expect(out[r1]).toBeCloseTo(2 * mv[l1]! + mv[MISC_SLOTS.yaw]!, 12);
    c.reset();
    expect(resets).toBe(1);
  });

  it('refuses a controller on the thesis raw attitude (its angles do not flip by sign)', () => {
    const spec = { label: 'raw', create: () => IDLE, sensors: { attitude: 'thesis-raw', clock: 'constant' } } as const;
    expect(() => mirroredSpec(spec)).toThrow(/raw: only a controller with the normalised attitude can be mirrored/);
  });

  it("on the rig: the bundled walker's mirror walks as far (the body is symmetric, the physics nearly so)", () => {
    const file = parseGenomeFile(readFileSync('public/genomes/walk.json', 'utf8'), 'walk.json');
    const spec = genomeFileSpec('walk', file);
    const walk = (s: ControllerSpec) => {
      const ep = new Episode(IDLE, { task: 'walk' }, 1, { seconds: 8, ignoreTaskStop: true });
      ep.setController(episodeController(ep, s), true);
      while (ep.step());
      return ep.spider.sternumPosition({ x: 0, y: 0, z: 0 });
    };
    const original = walk(spec);
    const mirror = walk(mirroredSpec(spec));
    expect(mirroredSpec(spec).label).toBe('walk (mirrored)');
    expect(original.z).toBeGreaterThan(8);
    expect(mirror.z).toBeGreaterThan(0.8 * original.z);
  });
});
