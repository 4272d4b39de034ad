/**
 * The "run experiment live" session: src/control's responsiveness run (walk and stand alternating
 * every 5 s, the thesis's first switching experiment) with the drive slots' controllers, stepped
 * by the app's loop like any session, analysed by src/control when it ends. The HUD's strip chart
 * marks every switch, as in drive mode.
 */
import { analyseResponsiveness, responsivenessRun, type ResponsivenessResult } from '../../control/responsiveness';
import {
  responsivenessSettings,
  type ResponsivenessSettings,
  type ResponsivenessSettingsInput,
} from '../../control/settings';
import type { ControllerPair } from '../../control/drivers';
import type { SwitchingRun } from '../../control/switching-run';
import type { Vec3Out } from '../../sim/spider-api';
import type { Episode } from '../../sim/episode';
import { EpisodeSession } from '../episode-session';
import type { SimSession } from '../session';
import type { SwitchMark } from './drive-session';

/** The thesis's response times (s) by switch and threshold. */
export const THESIS_RESPONSE_TIMES: Readonly<Record<string, number>> = {
  'walk-to-stand 1': 0.41,
  'walk-to-stand 0.1': 1.54,
  'stand-to-walk 0.5': 0.09,
  'stand-to-walk 1.5': 0.65,
};

export class ExperimentSession extends EpisodeSession implements SimSession {
  readonly settings: ResponsivenessSettings;
  private run: SwitchingRun;
  private readonly start: Vec3Out = { x: 0, y: 0, z: 0 };
  private readonly p: Vec3Out = { x: 0, y: 0, z: 0 };
  private resultNow: ResponsivenessResult | null = null;

  constructor(
    private readonly pair: ControllerPair,
    input: ResponsivenessSettingsInput = {},
  ) {
    super();
    this.settings = responsivenessSettings(input);
    this.run = responsivenessRun(pair, this.settings);
    this.run.episode.spider.sternumPosition(this.start);
  }

  protected get episode(): Episode {
    return this.run.episode;
  }
  get controllerName(): string {
    return this.run.switcher.active;
  }
  get done(): boolean {
    return this.run.done;
  }
  /** Scored fraction of the schedule, 0..1. */
  get progress(): number {
    return this.run.stepCount / this.run.totalSteps;
  }
  get result(): ResponsivenessResult | null {
    return this.resultNow;
  }
  slotLabel(slot: string): string {
    return slot === 'stand' || slot === 'walk' ? this.pair[slot].label : slot;
  }
  distance(): number {
    this.run.episode.spider.sternumPosition(this.p);
    return Math.hypot(this.p.x - this.start.x, this.p.z - this.start.z);
  }
  /** Switches so far, at their spider times (the preparation second included). */
  get switches(): readonly SwitchMark[] {
    const prep = this.run.episode.settings.preparationSeconds;
    return this.run
      .phases()
      .slice(1)
      .map((ph) => ({ time: prep + ph.start * this.run.dt, slot: ph.role }));
  }

  /** Steps the switching schedule (not the bare episode) and analyses the run once it is done. */
  override step(): void {
    if (this.resultNow || this.failure) return;
    if (!this.run.step() && this.run.done) {
      if (this.run.end !== 'completed') this.failure = `${this.run.end}: ${this.run.reason ?? ''}`;
      this.resultNow = analyseResponsiveness(this.run, this.pair, this.settings);
    }
  }
  /** Starts the experiment again from a fresh spider. */
  reset(): void {
    this.run = responsivenessRun(this.pair, this.settings);
    this.run.episode.spider.sternumPosition(this.start);
    this.resultNow = null;
    this.failure = null;
  }
}

/** One line per threshold: our first-crossing mean (reached/switches) beside the thesis's. */
export function describeResponsiveness(r: ResponsivenessResult): string[] {
  return r.thresholds.map((t) => {
    const key = `${t.switch} ${t.threshold}`;
    const s = t.first;
    const ours = s.mean === null ? 'never reached' : `${s.mean.toFixed(2)} s`;
    const thesis = THESIS_RESPONSE_TIMES[key];
    return `${t.switch.replace('-to-', '→')} at ${t.threshold}: ${ours} (${s.reached}/${s.reached + s.missed})${thesis !== undefined ? ` · thesis ${thesis} s` : ''}`;
  });
}
