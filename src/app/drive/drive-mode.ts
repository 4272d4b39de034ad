/**
 * Drive mode put together: the session with the stand and walk slots, the keys, the HUD, and
 * putting the selected genome into a slot. Keys act through AppCore, like the panel and the hook.
 */
import type { AppCore } from '../app-core';
import type { CurrentGenome } from '../genome-io/current-genome';
import { parseGenomeFile } from '../../evolution/genome-files';
import {
  type BundledChampions,
  chooseSlot,
  genomeFill,
  isSlotName,
  type Move,
  SLOT_NAMES,
  type SlotName,
  slotSpec,
  type TurnSide,
} from './champion-slots';
import { bindDriveKeys, type DriveAction, type DriveInput } from './drive-keys';
import { createTouchPad } from './drive-touch';
import { createDriveHud, type DriveHud } from './drive-hud';
import { DriveSession } from './drive-session';
import { describeResponsiveness, ExperimentSession } from './experiment-session';
import { CourseSession, describeCourse } from './course-session';

/** Where slot assignments are kept between visits (the app's IndexedDB store). */
export interface SlotStore {
  saveGenome(name: string, text: string): Promise<unknown>;
  loadGenome(name: string): Promise<{ text: string } | null>;
  deleteGenome(name: string): Promise<void>;
}

export interface DriveMode {
  readonly session: DriveSession;
  readonly hud: DriveHud;
  /** Drive mode on or off (keys and HUD). */
  setActive(on: boolean): void;
  /** Per frame, with the speed read-out. */
  update(speed: number, wallDt: number): void;
  /** Puts the selected genome into a slot; returns what happened (for the message line). */
  assignSelected(slot: SlotName): string;
  /** The last action's message (turning, assignment), for the test hook. */
  readonly message: string | null;
  /** Puts the genomes saved in the slots on an earlier visit back (bundled ones stay otherwise). */
  restoreSlots(store: SlotStore): Promise<void>;
  /** Back to the bundled champions (or stand-ins), forgetting saved assignments. */
  resetSlots(): void;
  /** The live experiment: starts it (cycles default to the thesis's 10). */
  runExperiment(cycles?: number): void;
  /** The live experiment's state, or null when none ran. */
  experiment(): { running: boolean; progress: number; lines: string[] } | null;
  /** A pilot drives a built-in course live (default the square) with the slots' controllers. */
  runCourse(name?: string): void;
  /** The live course's state, or null when none ran. */
  course(): { running: boolean; reached: number; waypoints: number; lines: string[] } | null;
  readonly notes: readonly string[];
}

/** `parent` holds the HUD; the touch pad goes into `padParent` (the page's overlay, not a scrolling column). */
export function createDriveMode(
  parent: HTMLElement,
  core: AppCore,
  champions: BundledChampions,
  genome: CurrentGenome,
  padParent: HTMLElement = parent,
): DriveMode {
  const session = new DriveSession(champions.fills, 'stand');
  let store: SlotStore | null = null;
  let message: string | null = null;
  const say = (text: string): void => {
    message = text;
    hud.flash(text);
  };
  const assignSelected = (slot: SlotName): string => {
    const g = genome.value;
    if (!g) {
      say('No genome is loaded: load one (file, drop, share link) or take an evolution champion first.');
      return message!;
    }
    session.assign(slot, genomeFill(g.file, 'loaded', g.source));
    say(`${g.source} now drives the ${slot} slot (kept for your next visit).`);
    void store?.saveGenome(slot, g.text).catch(() => say(`Could not keep the ${slot} slot for the next visit.`));
    return message!;
  };
  let experiment: ExperimentSession | null = null;
  let course: CourseSession | null = null;
  let reported = false;
  /** What the course's HUD lines were last written for (waypoint, second, done). */
  let courseLinesKey = '';
  /** The live show on screen now (the experiment or the course), or null while driving. */
  const showing = (): ExperimentSession | CourseSession | null =>
    experiment && core.current === experiment ? experiment : course && core.current === course ? course : null;
  const runExperiment = (cycles = 10): void => {
    experiment = new ExperimentSession(session.allFills, { cycles }); // a slot fill is a controller spec
    reported = false;
    core.setSession(experiment, 'drive');
    core.play();
    say('Experiment: walk and stand alternate every 5 s; press any drive key to go back to driving.');
  };
  const runCourse = (name = 'square'): void => {
    course = new CourseSession(session.allFills, name);
    reported = false;
    courseLinesKey = '';
    core.setSession(course, 'drive');
    core.play();
    say(`Course ${name}: a pilot holds ↑ and ← / → like the keys; press any drive key to go back to driving.`);
  };
  const resetSlots = (): void => {
    for (const slot of SLOT_NAMES) {
      session.assign(slot, champions.fills[slot]);
      void store?.deleteGenome(slot).catch(() => {});
    }
    // A slot that is empty again (steer without a bundled genome) hands over to the one serving its move.
    const active = session.controllerName as SlotName;
    if (session.fill(active).origin === 'empty')
      session.setController(chooseSlot(session.allFills, slotSpec(active).move, null));
    say('Every slot holds its bundled champion (or its stand-in) again.');
  };
  const hud = createDriveHud(
    parent,
    (slot) => assignSelected(slot),
    () => runExperiment(),
    () => resetSlots(),
    () => runCourse(),
  );
  hud.setNotes(champions.notes);
  genome.onChange((g) => hud.setAssignable(g ? g.source : null));

  /** Turns held now, the latest last: it steers while both are down. */
  const turns: TurnSide[] = [];
  const setTurn = (): TurnSide | null => {
    const turn = turns[turns.length - 1] ?? null;
    session.turn = turn === 'left' ? 1 : turn === 'right' ? -1 : 0;
    return turn;
  };
  /** The slot that serves this move and the held turn drives (a switch only if it is another). */
  const drive = (move: Move): void => {
    const slot = chooseSlot(session.allFills, move, setTurn());
    if (slot !== session.controllerName) core.setController(slot);
  };
  const currentMove = (): Move =>
    isSlotName(session.controllerName) ? slotSpec(session.controllerName).move : 'stand';
  const turnSide = (action: DriveAction): TurnSide | null =>
    action === 'turn-left' ? 'left' : action === 'turn-right' ? 'right' : null;
  const press = (action: DriveAction): void => {
    const side = turnSide(action);
    if (side !== null && !turns.includes(side)) turns.push(side);
    if (showing()) {
      core.setSession(session, 'drive'); // any key ends the experiment's or the course's show
      core.play();
      setTurn();
      return;
    }
    if (core.current !== session) return;
    if (action === 'reset') core.reset();
    else drive(side === null ? (action as Move) : currentMove());
  };
  const release = (action: DriveAction): void => {
    const side = turnSide(action);
    if (side === null) return;
    const i = turns.indexOf(side);
    if (i >= 0) turns.splice(i, 1);
    if (core.current === session) drive(currentMove());
    else setTurn();
  };
  const input: DriveInput = { press, release };
  const keys = bindDriveKeys(input);
  const touch = createTouchPad(padParent, input);

  return {
    session,
    hud,
    setActive(on) {
      keys.setEnabled(on);
      hud.show(on);
      touch.show(on);
    },
    update(speed, wallDt) {
      const show = showing();
      hud.update(show ?? session, speed, wallDt);
      if (show instanceof ExperimentSession && !reported) {
        const r = show.result;
        if (r) {
          reported = true;
          hud.setExperiment(describeResponsiveness(r));
        } else hud.setExperiment([`experiment running: ${(show.progress * 100).toFixed(0)} %`]);
      } else if (show instanceof CourseSession && !reported) {
        // The lines change with the waypoint and the second; the figures scan the whole run, so not every frame.
        const key = `${show.reached} ${Math.floor(show.time)} ${show.done}`;
        if (key !== courseLinesKey) {
          courseLinesKey = key;
          reported = show.done;
          hud.setExperiment(describeCourse(show));
        }
      }
    },
    async restoreSlots(s) {
      store = s;
      for (const slot of SLOT_NAMES) {
        try {
          const saved = await s.loadGenome(slot);
          if (!saved) continue;
          const file = parseGenomeFile(saved.text, `saved ${slot} slot`);
          session.assign(slot, genomeFill(file, 'loaded', `saved ${slot} genome (${file.provenance.source})`));
        } catch (e) {
          say(
            `The saved ${slot} slot could not be used (${(e as Error).message.split('\n')[0]}); the bundled one stays.`,
          );
        }
      }
    },
    resetSlots,
    runExperiment,
    experiment() {
      if (!experiment) return null;
      const r = experiment.result;
      return { running: r === null, progress: experiment.progress, lines: r ? describeResponsiveness(r) : [] };
    },
    runCourse,
    course() {
      if (!course) return null;
      return {
        running: !course.done,
        reached: course.reached,
        waypoints: course.course.waypoints.length,
        lines: describeCourse(course),
      };
    },
    assignSelected,
    get message() {
      return message;
    },
    notes: champions.notes,
  };
}

export { SLOT_NAMES };
