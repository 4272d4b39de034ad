/**
 * The drive mode's heads-up display: active controller (and what fills it), speed, distance, a
 * note line (stand-ins, assignments), the speed strip chart with switch marks, the heading and a
 * top-down trail of the path, the key legend, and buttons to put the loaded genome into a slot.
 * Plain DOM over the 3D view.
 */
import type { SwitchMark } from './drive-session';
import { DRIVE_LEGEND } from './drive-keys';
import { SLOT_NAMES, type SlotName, slotSpec } from './champion-slots';
import { SpeedHistory } from './speed-history';
import { createSpeedStrip } from './speed-strip';
import { createTrailView } from './drive-trail';
import { TrailHistory } from './trail-history';
import type { Vec3Out } from '../../sim/spider-api';

/** What the HUD reads: the drive session, or the live experiment run with the same slots. */
export interface HudSource {
  readonly time: number;
  readonly controllerName: string;
  slotLabel(slot: string): string;
  distance(): number;
  readonly switches: readonly SwitchMark[];
  sternumPosition(out: Vec3Out): Vec3Out;
  /** The sternum's yaw (radians, counter-clockwise seen from above). */
  heading(): number;
  /** The world heading the controller is asked for (radians), or null while no turn is commanded. */
  readonly commandedHeading?: number | null;
  /** The heading command (radians since the takeover). */
  readonly headingCommand: number;
  /** A course being driven, as (x, z) pairs, drawn under the trail. */
  readonly courseLine?: Float64Array;
}

const DEG = 180 / Math.PI;
/** Degrees wrapped to (−180, 180], as whole numbers. */
const degrees = (rad: number): number => {
  const d = Math.round(((((rad * DEG) % 360) + 540) % 360) - 180);
  return d === -180 ? 180 : d;
};

/** Text and the strip chart refresh at this period (wall seconds): layout is not free. */
const REFRESH = 0.1;
/** A transient note (e.g. about turning) stays this long (wall seconds). */
const NOTE_SECONDS = 3;

export interface DriveHud {
  readonly element: HTMLElement;
  show(on: boolean): void;
  /** Per frame: the session, the speed read-out and the wall seconds since the last frame. */
  update(session: HudSource, speed: number, wallDt: number): void;
  /** The experiment's line (progress, then results), or null to hide it. */
  setExperiment(lines: readonly string[] | null): void;
  /** A message shown for a few seconds. */
  flash(text: string): void;
  /** Permanent notes (the bundled champions that are missing). */
  setNotes(notes: readonly string[]): void;
  /** Enables the "assign the loaded genome" buttons, naming the genome, or disables them (null). */
  setAssignable(label: string | null): void;
}

function el<K extends keyof HTMLElementTagNameMap>(tag: K, cls?: string, text?: string): HTMLElementTagNameMap[K] {
  const e = document.createElement(tag);
  if (cls) e.className = cls;
  if (text !== undefined) e.textContent = text;
  return e;
}

export function createDriveHud(
  parent: HTMLElement,
  onAssign: (slot: SlotName) => void,
  onExperiment: () => void,
  onResetSlots: () => void,
  onCourse: () => void,
): DriveHud {
  const root = el('section', 'hud');
  root.id = 'drive-hud';
  root.setAttribute('aria-label', 'drive mode');
  const title = el('h2', '', 'Drive');
  const controller = el('div', 'hud-row');
  controller.id = 'hud-controller';
  const numbers = el('div', 'hud-row');
  const speedEl = el('span');
  speedEl.id = 'hud-speed';
  const distEl = el('span');
  distEl.id = 'hud-distance';
  numbers.append('speed ', speedEl, ' · distance ', distEl);
  const strip = createSpeedStrip();
  const trailView = createTrailView();
  const headingEl = el('div', 'hud-heading');
  headingEl.id = 'hud-heading';
  const trailRow = el('div', 'hud-trail-row');
  trailRow.append(trailView.canvas, headingEl);
  const flashEl = el('div', 'hud-flash');
  flashEl.id = 'hud-flash';
  flashEl.setAttribute('role', 'status');
  const notesEl = el('div', 'hud-notes');
  notesEl.id = 'hud-notes';
  const legend = el('dl', 'hud-legend');
  for (const [key, what] of DRIVE_LEGEND) legend.append(el('dt', '', key), el('dd', '', what));
  const assign = el('div', 'hud-assign');
  const assignLabel = el('span', '', 'loaded genome → ');
  const buttons = SLOT_NAMES.map((slot) => {
    const b = el('button', '', slot);
    b.type = 'button';
    b.id = `assign-${slot}`;
    b.title = `the ${slot} slot ${slotSpec(slot).about}`;
    b.disabled = true;
    b.addEventListener('click', () => onAssign(slot));
    return b;
  });
  const bundled = el('button', '', 'bundled');
  bundled.type = 'button';
  bundled.id = 'assign-bundled';
  bundled.title = 'put the bundled champions back in every slot';
  bundled.addEventListener('click', () => onResetSlots());
  assign.append(assignLabel, ...buttons, ' · ', bundled);
  const experiment = el('div', 'hud-experiment');
  const experimentButton = el('button', '', 'Run the switching experiment live');
  experimentButton.type = 'button';
  experimentButton.id = 'run-experiment';
  experimentButton.title = 'walk and stand alternate every 5 s; response times at the thesis thresholds';
  experimentButton.addEventListener('click', () => onExperiment());
  const experimentOut = el('div', 'hud-experiment-out');
  experimentOut.id = 'experiment-result';
  const courseButton = el('button', '', 'Drive the square course live');
  courseButton.type = 'button';
  courseButton.id = 'run-course';
  courseButton.title =
    'a pilot walks four 6-unit legs turning left with the keys’ commands (the turning slots when they hold genomes)';
  courseButton.addEventListener('click', () => onCourse());
  experiment.append(experimentButton, ' ', courseButton, experimentOut);
  root.append(title, controller, numbers, strip.canvas, trailRow, flashEl, notesEl, legend, assign, experiment);
  parent.appendChild(root);

  const history = new SpeedHistory(20);
  const trail = new TrailHistory(60);
  const at: Vec3Out = { x: 0, y: 0, z: 0 };
  let lastHeading = '';
  let since = Infinity;
  let flashLeft = 0;
  let lastController = '';

  return {
    element: root,
    show(on) {
      root.hidden = !on;
    },
    update(session, speed, wallDt) {
      history.push(session.time, speed);
      session.sternumPosition(at);
      trail.push(session.time, at.x, at.z);
      if (flashLeft > 0) {
        flashLeft -= wallDt;
        if (flashLeft <= 0) flashEl.textContent = '';
      }
      since += wallDt;
      if (since < REFRESH || root.hidden) return;
      since = 0;
      const slot = session.controllerName;
      const text = `controller: ${slot} — ${session.slotLabel(slot)}`;
      if (text !== lastController) controller.textContent = lastController = text;
      speedEl.textContent = `${speed.toFixed(2)} /s`;
      distEl.textContent = session.distance().toFixed(2);
      strip.draw(history, session.switches);
      const heading = session.heading();
      const commanded = session.commandedHeading ?? null;
      trailView.draw(trail, session.time, at.x, at.z, heading, commanded, session.courseLine ?? null);
      const command = Math.round(session.headingCommand * DEG);
      const headingText = `heading ${degrees(heading)}°\nturn command ${command > 0 ? '+' : ''}${command}°${commanded === null ? '' : `\n(asked ${degrees(commanded)}°)`}`;
      if (headingText !== lastHeading) headingEl.textContent = lastHeading = headingText;
    },
    setExperiment(lines) {
      experimentOut.replaceChildren(...(lines ?? []).map((l) => el('p', '', l)));
    },
    flash(text) {
      flashEl.textContent = text;
      flashLeft = NOTE_SECONDS;
    },
    setNotes(notes) {
      notesEl.replaceChildren(...notes.map((n) => el('p', '', n)));
    },
    setAssignable(label) {
      assignLabel.textContent = label ? `${label} → ` : 'loaded genome → ';
      for (const b of buttons) b.disabled = label === null;
    },
  };
}
