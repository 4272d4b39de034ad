/**
 * "Show population" in evolve mode: while a generation is evaluated, up to 8 of the evaluations
 * running in the workers appear as ghosts behind the champion replay (streamed poses: see
 * src/evolution/evaluation-stream.ts), each labelled with its genome id, species and running score.
 * The toggle (on by default) and leaving evolve mode stop the stream at the workers and dispose the
 * ghosts; a generation's end clears them. The champion replay stays where it was, in front.
 */
import * as THREE from 'three';
import type { PoseFrame } from '../../evolution/evaluation-stream';
import type { BodyVisual } from '../scene/body-visual';
import { createPopulationView, type PopulationView } from '../scene/population-view';
import type { SpiderScene } from '../scene/spider-scene';
import type { PopulationListener } from './evolution-session';
import { MAX_LANES, PopulationLanes, type LaneInfo } from './population-lanes';

export interface PopulationWatchDeps {
  scene: SpiderScene;
  bodies: readonly BodyVisual[];
  /** The toggle goes just before this element of the evolve panel. */
  before: HTMLElement;
  /** Starts (a listener) or stops (null) the run's streaming. */
  watch(listener: PopulationListener | null): void;
}

/** A shown lane, for the test hook. */
export interface ShownLane extends LaneInfo {
  label: string;
  sternum: { x: number; y: number; z: number };
}

export interface PopulationWatch {
  /** Evolve mode entered (true) or left (false). */
  setActive(on: boolean): void;
  /** A generation's evaluation begins (its genomes' species); the last one's ghosts go. */
  generationStart(species: ReadonlyMap<number, number>): void;
  /** The generation was evaluated (or the run reset): no ghosts until the next one streams. */
  clear(): void;
  /** Per rendered frame: pose the ghosts, place the labels. */
  update(): void;
  state(): { shown: boolean; lanes: ShownLane[] };
}

/** Labels' text changes at most this often (wall seconds); their place follows every frame. */
const LABEL_PERIOD = 0.1;

function laneColour(species: number | null): number {
  const hue = ((((species ?? 0) * 0.618034) % 1) + 1) % 1;
  return new THREE.Color().setHSL(hue, 0.6, 0.55).getHex();
}

export function labelText(l: LaneInfo): string {
  const score = l.score === null ? 'preparing' : l.score.toFixed(2);
  return `#${l.id} · sp ${l.species ?? '?'} · ${score}${l.done ? ' ✓' : ''}`;
}

export function createPopulationWatch(deps: PopulationWatchDeps): PopulationWatch {
  const { scene, bodies } = deps;
  const sternum = Math.max(
    0,
    bodies.findIndex((b) => b.name === 'Sternum'),
  );
  const lanes = new PopulationLanes(bodies.length);
  const poses = new Float64Array(bodies.length * 7);
  const point = new THREE.Vector3();
  /** Each lane's sternum as last posed (x, y, z): the labels follow it without blending again. */
  const heads = new Float64Array(MAX_LANES * 3);
  /** Each label's transform as last written, so an unmoved label costs no style change. */
  const placed = new Array<string>(MAX_LANES).fill('');
  let view: PopulationView | null = null;
  let labels: HTMLElement[] = [];
  let labelLayer: HTMLElement | null = null;
  let active = false;
  let drawn = -1;
  let sinceText = Infinity;
  let lastUpdate = 0;
  const colours = new Array<number>(MAX_LANES).fill(-1);

  const toggle = document.createElement('input');
  toggle.type = 'checkbox';
  toggle.id = 'evolve-show-population';
  toggle.checked = true;
  toggle.style.width = 'auto';
  const row = document.createElement('label');
  row.className = 'population-row';
  row.title = 'while a generation is evaluated, show up to 8 of the spiders being evaluated now, behind the replay';
  row.append(toggle, ' show population');
  deps.before.before(row);

  const listener: PopulationListener = (id: number, frame: PoseFrame) => lanes.frame(id, frame, now());
  const now = (): number => performance.now() / 1000;

  const show = (): void => {
    if (view) return;
    view = createPopulationView(bodies, MAX_LANES);
    scene.add(view.group);
    labelLayer = document.createElement('div');
    labelLayer.id = 'population-labels';
    labelLayer.style.cssText = 'position:absolute;inset:0;pointer-events:none;overflow:hidden;';
    labels = Array.from({ length: MAX_LANES }, () => {
      const el = document.createElement('div');
      el.className = 'population-label';
      el.style.cssText =
        'position:absolute;left:0;top:0;font:11px/1.2 system-ui,sans-serif;color:#fff;background:rgba(20,20,30,.55);' +
        'padding:1px 4px;border-radius:3px;white-space:nowrap;';
      el.hidden = true;
      labelLayer!.append(el);
      return el;
    });
    (scene.canvas.parentElement ?? document.body).append(labelLayer);
    colours.fill(-1);
    placed.fill('');
    drawn = -1;
    deps.watch(listener);
  };

  const hide = (): void => {
    deps.watch(null);
    lanes.clear();
    if (!view) return;
    view.dispose();
    view = null;
    labelLayer?.remove();
    labelLayer = null;
    labels = [];
    scene.invalidate();
  };

  const refresh = (): void => (active && toggle.checked ? show() : hide());
  toggle.addEventListener('change', refresh);

  return {
    setActive(on) {
      active = on;
      refresh();
    },
    generationStart(species) {
      lanes.generation(species);
    },
    clear() {
      lanes.clear();
    },
    update() {
      if (!view) return;
      const t = now();
      sinceText += t - lastUpdate;
      lastUpdate = t;
      const infos = lanes.infos();
      let moving = false;
      for (let i = 0; i < MAX_LANES; i++) moving ||= lanes.moving(i, t);
      if (moving || lanes.changes !== drawn) {
        drawn = lanes.changes;
        for (let i = 0; i < MAX_LANES; i++) {
          const info = infos[i];
          if (!info || !lanes.posesAt(i, t, poses)) {
            view.setLane(i, null);
            continue;
          }
          const c = laneColour(info.species);
          if (colours[i] !== c) {
            colours[i] = c;
            view.setColour(i, c);
          }
          view.setLane(i, poses);
          heads.set(poses.subarray(sternum * 7, sternum * 7 + 3), i * 3);
        }
        view.commit();
        // Between generations (no lane shown) the ghost meshes are not drawn at all.
        view.group.visible = infos.some((l) => l !== null);
        scene.invalidate();
      }
      // Labels: over each ghost's sternum, wherever the camera is now.
      const camera = scene.camera.camera;
      const w = scene.canvas.clientWidth;
      const h = scene.canvas.clientHeight;
      const text = sinceText >= LABEL_PERIOD;
      if (text) sinceText = 0;
      for (let i = 0; i < MAX_LANES; i++) {
        const el = labels[i]!;
        const info = infos[i];
        if (info) point.set(heads[i * 3]!, heads[i * 3 + 1]! + 1.4, heads[i * 3 + 2]!).project(camera);
        const hidden = !info || point.z > 1 || point.z < -1;
        if (el.hidden !== hidden) el.hidden = hidden;
        if (hidden || !info) continue;
        const at = `translate(${Math.round(((point.x + 1) / 2) * w)}px, ${Math.round(((1 - point.y) / 2) * h)}px) translate(-50%, -100%)`;
        if (placed[i] !== at) {
          placed[i] = at;
          el.style.transform = at;
        }
        if (text || el.textContent === '') el.textContent = labelText(info);
      }
    },
    state() {
      const t = now();
      const shown: ShownLane[] = [];
      for (const info of lanes.infos()) {
        if (!info || !lanes.posesAt(info.lane, t, poses)) continue;
        const o = sternum * 7;
        shown.push({ ...info, label: labelText(info), sternum: { x: poses[o]!, y: poses[o + 1]!, z: poses[o + 2]! } });
      }
      return { shown: view !== null, lanes: shown };
    },
  };
}
