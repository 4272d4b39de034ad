/**
 * Which mode the app is in and which session each mode shows. Sessions live as long as the app:
 * leaving drive mode and coming back finds the spider where it was. Views that belong to one mode
 * (the drive HUD, the evolve panel) are told when their mode comes and goes.
 */
import type { AppCore, AppMode } from './app-core';
import type { SimSession } from './session';

export const APP_MODES: readonly AppMode[] = ['drive', 'evolve', 'sandbox'];

export interface ModeViews {
  /** The session a mode shows now (evolve's changes as champions arrive). */
  session(mode: AppMode): SimSession;
  /** Called after every mode change, with the new mode. */
  entered(mode: AppMode): void;
}

export class ModeSwitch {
  constructor(
    private readonly core: AppCore,
    private readonly views: ModeViews,
  ) {}

  get mode(): AppMode {
    return this.core.mode;
  }

  set(mode: AppMode): void {
    if (!APP_MODES.includes(mode)) throw new Error(`unknown mode '${String(mode)}'; known: ${APP_MODES.join(', ')}`);
    const session = this.views.session(mode);
    if (mode !== this.core.mode || session !== this.core.current) {
      const playing = this.core.state().playing;
      this.core.setSession(session, mode);
      if (playing) this.core.play();
    }
    this.views.entered(mode);
  }

  /** The mode's session changed (a new champion replay): show it if that mode is on. */
  refresh(mode: AppMode): void {
    if (this.core.mode === mode && this.views.session(mode) !== this.core.current) this.set(mode);
  }
}
