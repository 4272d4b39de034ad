import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { decodeGenome } from '../../src/core/hyperneat/decode';
import { parseNetworkControllerSettings } from '../../src/core/hyperneat/controller-settings';
import { NetworkController, spiderControllerFromGenome } from '../../src/controllers/network-controller';
import { THESIS_SUBSTRATE } from '../../src/core/hyperneat/substrate';
import { parseMultineatGenome } from '../../src/core/genome-io/multineat-genome';
import { RecurrentNetwork } from '../../src/core/network/recurrent-network';

const walker = parseMultineatGenome(
  readFileSync(new URL('../fixtures/thesis/WalkingChampion.genome', import.meta.url), 'utf8'),
);
const inputsAt = (step: number): Float64Array =>
  Float64Array.from({ length: 56 }, (_, i) => Math.sin(0.37 * i + 0.1 * step));

describe('NetworkController', () => {
  it('flush: each step is flush, write inputs, k activations, read outputs 56..111', () => {
    const data = decodeGenome(walker, THESIS_SUBSTRATE);
    const ctl = new NetworkController(data, { activationsPerStep: 8 });
    const ref = new RecurrentNetwork(data);
    const out = new Float64Array(56);
    for (let step = 0; step < 4; step++) {
      const x = inputsAt(step);
      ctl.act(x, step / 60, out);
      ref.flush();
      ref.setInputs(x);
      for (let k = 0; k < 8; k++) ref.activate();
      expect([...out]).toEqual([...ref.values.slice(56, 112)]);
    }
  });

  it('keep: state carries over between steps until reset()', () => {
    const data = decodeGenome(walker, THESIS_SUBSTRATE);
    const keep = spiderControllerFromGenome(walker, THESIS_SUBSTRATE, {
      activationsPerStep: 2,
      recurrentState: 'keep',
    });
    const ref = new RecurrentNetwork(data);
    const out = new Float64Array(56);
    for (let step = 0; step < 3; step++) {
      keep.act(inputsAt(step), 0, out);
      ref.setInputs(inputsAt(step));
      ref.activate();
      ref.activate();
    }
    expect([...out]).toEqual([...ref.values.slice(56, 112)]);
    const flushEach = spiderControllerFromGenome(walker, THESIS_SUBSTRATE, { activationsPerStep: 2 });
    const outFlush = new Float64Array(56);
    for (let step = 0; step < 3; step++) flushEach.act(inputsAt(step), 0, outFlush);
    expect([...out]).not.toEqual([...outFlush]); // the walker's recurrent links do matter
    keep.reset();
    keep.act(inputsAt(2), 0, out);
    flushEach.act(inputsAt(2), 0, outFlush);
    expect([...out]).toEqual([...outFlush]);
  });

  it('validates settings: defaults fill gaps, unknown keys and bad values are named', () => {
    expect(parseNetworkControllerSettings({})).toEqual({ activationsPerStep: 4, recurrentState: 'flush' });
    expect(parseNetworkControllerSettings({ activationsPerStep: undefined, recurrentState: 'keep' })).toEqual({
      activationsPerStep: 4,
      recurrentState: 'keep',
    });
    expect(() => parseNetworkControllerSettings('fast')).toThrow(/invalid controller settings/);
    expect(() => parseNetworkControllerSettings({ activationsPerStep: 0, recurrentState: 'hold', colour: 1 })).toThrow(
      /activationsPerStep: .*recurrentState: .*colour/s,
    );
  });
});

describe('NetworkController outputOrigin', () => {
  const data = decodeGenome(walker, THESIS_SUBSTRATE);
  const origin = Float64Array.from({ length: 56 }, (_, i) => (i % 7) / 10 - 0.3);

  it("'rest-pose' adds the given outputs to the network's; 'mid-range' (the default) does not", () => {
    const plain = new NetworkController(data, { activationsPerStep: 8 });
    const shifted = new NetworkController(data, { activationsPerStep: 8, outputOrigin: 'rest-pose' }, origin);
    const a = new Float64Array(56);
    const b = new Float64Array(56);
    plain.act(inputsAt(3), 0.05, a);
    shifted.act(inputsAt(3), 0.05, b);
    for (let i = 0; i < 56; i++) expect(b[i]).toBe(a[i]! + origin[i]!);
    const ignored = new NetworkController(data, { activationsPerStep: 8, outputOrigin: 'mid-range' }, origin);
    ignored.act(inputsAt(3), 0.05, b);
    expect([...b]).toEqual([...a]);
  });

  it("'rest-pose' without the rest-pose outputs is refused with a message that says where they come from", () => {
    expect(() => new NetworkController(data, { outputOrigin: 'rest-pose' })).toThrow(
      /rest-pose outputs.*spiderNetworkController/,
    );
    expect(() => parseNetworkControllerSettings({ outputOrigin: 'middle' })).toThrow(/outputOrigin/);
  });
});

describe('NetworkController heading', () => {
  const data = decodeGenome(walker, THESIS_SUBSTRATE);
  const YAW = 2; // MISC_SLOTS.yaw
  const withYaw = (step: number, yaw: number) => {
    const v = inputsAt(step);
    v[YAW] = yaw;
    return v;
  };
  const run = (c: NetworkController, yaws: number[]) =>
    yaws.map((yaw, k) => {
      const out = new Float64Array(56);
      c.act(withYaw(k, yaw), 0, out);
      return Array.from(out);
    });

  it("'takeover' measures the yaw input from the first step after a reset, wrapped to (−1, 1]", () => {
    const world = new NetworkController(data, { activationsPerStep: 8 });
    const takeover = new NetworkController(data, { activationsPerStep: 8, heading: 'takeover' });
    // Facing 0.3 at the takeover and turning on: the network sees 0, 0.1, 0.2.
    expect(run(takeover, [0.3, 0.4, 0.5])).toEqual(run(world, [0, 0.1, 0.2]));
    // Across the ±1 seam (±180°): 0.9 → −0.95 is a turn of +0.15, not −1.85.
    takeover.reset();
    const seam = run(takeover, [0.9, -0.95]);
    world.reset();
    const expected = run(world, [0, 0.15]);
    seam[1]!.forEach((v, i) => expect(v).toBeCloseTo(expected[1]![i]!, 12));
    // After a reset the reference is taken again.
    takeover.reset();
    expect(run(takeover, [-0.6])).toEqual(run(world, [0]));
  });

  it("'world' (the default) passes the yaw through, and bad values are named", () => {
    const world = new NetworkController(data, { activationsPerStep: 8, heading: 'world' });
    const plain = new NetworkController(data, { activationsPerStep: 8 });
    expect(run(world, [0.3, -0.7])).toEqual(run(plain, [0.3, -0.7]));
    expect(run(plain, [0.3])).not.toEqual(run(plain, [0]));
    expect(() => parseNetworkControllerSettings({ heading: 'north' })).toThrow(/heading/);
  });

  it('yawGain scales the yaw input after the heading reference, clamped to [−1, 1]', () => {
    const world = new NetworkController(data, { activationsPerStep: 8 });
    const gained = new NetworkController(data, { activationsPerStep: 8, yawGain: 3 });
    expect(run(gained, [0.1, -0.2, 0.5, -0.9])).toEqual(run(world, [0.1 * 3, -0.2 * 3, 1, -1]));
    // with 'takeover': measured from the takeover heading first, then scaled
    const both = new NetworkController(data, { activationsPerStep: 8, heading: 'takeover', yawGain: 2 });
    expect(run(both, [0.3, 0.4, 0.9])).toEqual(run(world, [0, (0.4 - 0.3) * 2, 1]));
    expect(() => parseNetworkControllerSettings({ yawGain: 0 })).toThrow(/yawGain/);
    expect(() => parseNetworkControllerSettings({ yawGain: -1 })).toThrow(/yawGain/);
  });

  it('turnInputGain writes the gained heading error times the clock into the turn slots, before yawGain', () => {
    const world = new NetworkController(data, { activationsPerStep: 8 });
    const turning = new NetworkController(data, { activationsPerStep: 8, heading: 'takeover', turnInputGain: 4 });
    const SIN = 3; // MISC_SLOTS.sin2t
    const COS = 7; // MISC_SLOTS.cos2t
    const expectedAt = (k: number, error: number) => {
      const v = withYaw(k, error);
      const u = Math.max(-1, Math.min(1, 4 * error));
      v[4] = u * v[SIN]!; // TURN_SLOTS.sin
      v[5] = u * v[COS]!; // TURN_SLOTS.cos
      const out = new Float64Array(56);
      world.act(v, 0, out);
      return Array.from(out);
    };
    // errors 0, 0.1 and 0.5 (clamped to 1) from the takeover heading 0.2
    const got = run(turning, [0.2, 0.3, 0.7]);
    world.reset();
    expect(got).toEqual([expectedAt(0, 0), expectedAt(1, 0.1), expectedAt(2, 0.5)]);
    // on course the turn slots hold 0 (as the sensors leave them): the plain network's walk
    turning.reset();
    world.reset();
    const onCourse = run(turning, [0.4, 0.4]);
    world.reset();
    expect(onCourse).toEqual([expectedAt(0, 0), expectedAt(1, 0)]);
    expect(() => parseNetworkControllerSettings({ turnInputGain: 0 })).toThrow(/turnInputGain/);
    expect(() => parseNetworkControllerSettings({ turnInputGain: 2, inputLayout: 'bilateral' })).toThrow(
      /turnInputGain needs the thesis input layout/,
    );
  });
});
