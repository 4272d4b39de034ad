/**
 * The drive mode's slots and what fills them: a genome (a bundled champion or one the user loaded)
 * decoded into a network controller, or — while no genome is there — the slot's scripted stand-in
 * (rest pose for stand, sine gait for walk), marked as such so the HUD can say so. A slot without
 * a stand-in (steer, turn-left, turn-right) stays empty until a genome fills it, and its command
 * falls back to another: without a turning genome the walker turns by the heading command alone.
 */
import type { GenomeFile } from '../../core/genome-io/genome-file';
import { parseGenomeFile } from '../../evolution/genome-files';
import { genomeFileSpec, type ControllerSpec } from '../../controllers/controller-spec';
import { IDLE, SCRIPTED_CONTROLLERS, type ScriptedName } from '../../controllers/scripted-controllers';
import { mirroredSpec } from '../../controllers/mirror';

/** What the driver asks for: the body moving (↑) or standing (↓), and a turn held (← / →) or none. */
export type Move = 'walk' | 'stand';
export type TurnSide = 'left' | 'right';

export interface SlotSpec {
  readonly name: string;
  /** The command it serves. */
  readonly move: Move;
  /** Only while this turn is held (a turn-left or turn-right controller); absent: any turn or none. */
  readonly turn?: TurnSide;
  /** Drives while no genome fills the slot; null: the slot is empty then and another serves its command. */
  readonly standIn: ScriptedName | null;
  /** What it is for (the HUD's button title). */
  readonly about: string;
}

/**
 * One line per slot. For each command the first slot in this list that serves it and holds a
 * genome drives; failing that, the first that serves it with a stand-in. A bundled genome comes
 * from public/genomes/<name>.json; the user can put any loaded genome into any slot.
 */
export const SLOTS = [
  { name: 'stand', move: 'stand', standIn: 'rest-pose', about: 'stands (↓ / Space)' },
  { name: 'steer', move: 'walk', standIn: null, about: 'walks and follows the heading command (↑, ← / →)' },
  { name: 'turn-left', move: 'walk', turn: 'left', standIn: null, about: 'walks a left curve (↑ with ←)' },
  { name: 'turn-right', move: 'walk', turn: 'right', standIn: null, about: 'walks a right curve (↑ with →)' },
  { name: 'walk', move: 'walk', standIn: 'sine-gait', about: 'walks (↑) while the steer slot is empty' },
] as const satisfies readonly SlotSpec[];

export type SlotName = (typeof SLOTS)[number]['name'];
export const SLOT_NAMES: readonly SlotName[] = SLOTS.map((s) => s.name);

export function isSlotName(name: string): name is SlotName {
  return (SLOT_NAMES as readonly string[]).includes(name);
}
export function slotSpec(slot: SlotName): SlotSpec {
  return SLOTS.find((s) => s.name === slot)!;
}

/**
 * Where a slot's controller came from ('empty': nothing; the slot is never switched to;
 * 'mirrored': a turning slot without a genome, driving as the other side's mirror image).
 */
export type SlotOrigin = 'bundled' | 'loaded' | 'mirrored' | 'scripted' | 'empty';

/** A controller spec (its `label` the HUD's: "bundled walk champion", "sine gait (stand-in)", a file name) and where it came from. */
export interface SlotFill extends ControllerSpec {
  origin: SlotOrigin;
  /** The genome file, when the slot holds a genome. */
  file: GenomeFile | null;
  /** Substrate connections of the decoded network (0 for a scripted stand-in). */
  connections: number;
}

/** What a slot holds while no genome is there: its stand-in (the rest pose stands, the sine gait walks), or nothing. */
export function scriptedFill(slot: SlotName): SlotFill {
  const standIn = slotSpec(slot).standIn;
  if (standIn === null) return { origin: 'empty', label: 'empty', file: null, connections: 0, create: () => IDLE };
  const scripted = SCRIPTED_CONTROLLERS[standIn];
  return {
    origin: 'scripted',
    label: `${scripted.title} (stand-in)`,
    file: null,
    connections: 0,
    create: scripted.create,
  };
}

/** A slot filled by a genome file: decoded once; each `create` gets its own network (its own state). */
export function genomeFill(file: GenomeFile, origin: 'bundled' | 'loaded', label: string): SlotFill {
  return { ...genomeFileSpec(label, file), origin, file };
}

const holdsGenome = (f: SlotFill): boolean =>
  f.origin === 'bundled' || f.origin === 'loaded' || f.origin === 'mirrored';

/** The other side's turning slot. */
const TWIN: Readonly<Partial<Record<SlotName, SlotName>>> = { 'turn-left': 'turn-right', 'turn-right': 'turn-left' };
/** The other side's turning slot, for a turning slot; null for any other. */
export const turningTwin = (slot: SlotName): SlotName | null => TWIN[slot] ?? null;

/**
 * The fill a turning slot without a genome of its own gets: the mirror image of the other side's
 * genome (src/controllers/mirror.ts: the body is left-right symmetric), or nothing when that one
 * holds none either. Null for a slot that keeps its fill (any other slot, or one holding a genome).
 */
export function mirroredFill(fills: Readonly<Record<SlotName, SlotFill>>, slot: SlotName): SlotFill | null {
  const twin = TWIN[slot];
  const own = fills[slot];
  if (!twin || (own.origin !== 'empty' && own.origin !== 'mirrored')) return null;
  const other = fills[twin];
  if (other.origin !== 'bundled' && other.origin !== 'loaded') return scriptedFill(slot);
  return { ...mirroredSpec(other), origin: 'mirrored', file: null, connections: other.connections };
}

/**
 * The slot that serves (move, turn) now: the first in SLOTS that serves it and holds a genome, else
 * the first that serves it with a stand-in (a slot naming a turn serves only while that turn is held).
 */
export function chooseSlot(fills: Readonly<Record<SlotName, SlotFill>>, move: Move, turn: TurnSide | null): SlotName {
  const specs: readonly SlotSpec[] = SLOTS;
  const serving = specs.filter((s) => s.move === move && (s.turn === undefined || s.turn === turn));
  const fill = (s: SlotSpec): SlotFill => fills[s.name as SlotName];
  const pick = serving.find((s) => holdsGenome(fill(s))) ?? serving.find((s) => fill(s).origin !== 'empty');
  if (!pick) throw new Error(`no drive slot serves '${move}'`);
  return pick.name as SlotName;
}

export interface BundledChampions {
  fills: Record<SlotName, SlotFill>;
  /** One line per slot that fell back to its stand-in, saying why (shown on screen). */
  notes: string[];
}

/**
 * Fetches public/genomes/<slot>.json for every slot. A missing or invalid file is not an error
 * of the app: that slot gets its scripted stand-in and a note (a slot without a stand-in just
 * stays empty when its file is missing; an invalid one is still worth a note).
 */
export async function loadBundledChampions(baseUrl: string, fetcher: typeof fetch = fetch): Promise<BundledChampions> {
  const fills = {} as Record<SlotName, SlotFill>;
  const notes: string[] = [];
  await Promise.all(
    SLOT_NAMES.map(async (slot) => {
      const url = `${baseUrl}genomes/${slot}.json`;
      let found = false;
      try {
        const res = await fetcher(url, { cache: 'no-cache' });
        if (!res.ok) throw new Error(`HTTP ${res.status}`);
        const text = await res.text();
        // A static host that answers every path with the page (SPA fallback) is a missing file too.
        if (!text.trimStart().startsWith('{')) throw new Error('not found');
        found = true;
        const file = parseGenomeFile(text, `genomes/${slot}.json`);
        fills[slot] = genomeFill(file, 'bundled', `bundled ${slot} champion`);
      } catch (e) {
        fills[slot] = scriptedFill(slot);
        if (fills[slot].origin === 'empty' && !found) return;
        notes.push(
          `No bundled ${slot} champion (${(e as Error).message.split('\n')[0]}): using the ${fills[slot].label}.`,
        );
      }
    }),
  );
  return { fills, notes };
}
