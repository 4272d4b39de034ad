import { describe, expect, it } from 'vitest';
import { AppCore } from '../../src/app/app-core';
import { createTestHook } from '../../src/app/test-hook';
import { fakeSession } from '../fixtures/app/fake-session';

describe('test hook', () => {
  it('acts through AppCore and returns the new state', () => {
    const core = new AppCore('sandbox', fakeSession('rest', ['rest', 'sine']));
    const hook = createTestHook(core, () => {});
    expect(hook.controllers()).toEqual(['rest', 'sine']);
    expect(hook.setController('sine').controller).toBe('sine');
    expect(hook.play().playing).toBe(true);
    const s = hook.step(6);
    expect(s.playing).toBe(false);
    expect(s.simTime).toBeCloseTo(0.1, 12);
    expect(s.sternum.z).toBe(6);
    expect(hook.setSpeed(100).speedFactor).toBe(8);
    expect(hook.reset().simTime).toBe(0);
    expect(hook.perf().work.frames).toBe(0);
  });

  it('frames(n) resolves after n rendered frames', async () => {
    const core = new AppCore('sandbox', fakeSession('rest', ['rest', 'sine']));
    let frameCallback: () => void = () => {};
    const hook = createTestHook(core, (cb) => {
      frameCallback = cb;
    });
    let resolved = false;
    const done = hook.frames(3).then(() => {
      resolved = true;
    });
    frameCallback();
    frameCallback();
    await Promise.resolve();
    expect(resolved).toBe(false);
    frameCallback();
    await done;
    expect(resolved).toBe(true);
  });
});
