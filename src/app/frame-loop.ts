/**
 * The display's heartbeat: requestAnimationFrame with wall time in seconds. The callback gets the
 * time since the previous frame; what happens in a frame is the caller's business.
 */
export interface FrameLoop {
  stop(): void;
}

export function startFrameLoop(onFrame: (wallTime: number, wallDt: number) => void): FrameLoop {
  let last = -1;
  let handle = 0;
  let running = true;
  const tick = (now: number): void => {
    if (!running) return;
    const t = now / 1000;
    const dt = last < 0 ? 0 : t - last;
    last = t;
    onFrame(t, dt);
    handle = requestAnimationFrame(tick);
  };
  handle = requestAnimationFrame(tick);
  return {
    stop() {
      running = false;
      cancelAnimationFrame(handle);
    },
  };
}
