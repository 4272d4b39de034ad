/**
 * Where the substrate view draws things, in CSS pixels, without a canvas: three panels side by
 * side (inputs z=−1, hidden z=0, outputs z=1), each node at its substrate (x, y) — so rows come
 * out sorted by y (misc at the top, then contact, Tarsus, Tibia, Patella, Femur, Trochanter) and
 * columns by x (L1 L2 L3 L4 | R4 R3 R2 R1, the spider's left legs on the left, front legs
 * outermost, mirrored as on the body). Rows and columns are labelled when the substrate is the body grid.
 */
import { miscInputName } from '../../core/layout/bilateral-misc';
import { LEG_NAMES, LEG_X, ROWS } from '../../core/layout/body-grid';
import {
  Layer,
  isBodyGridLayer,
  nodeCount,
  nodePoint,
  type Point,
  type Substrate,
} from '../../core/hyperneat/substrate';
import type { NetworkData } from '../../core/network/network-data';

/**
 * The substrate as a network places its nodes: an ES-HyperNEAT network (es-decode.ts) carries every
 * node's point, and its hidden neurons (how many varies per genome) replace the substrate's hidden
 * grid, so they are drawn where the quadtree put them. Other networks: the substrate itself.
 */
export function substrateOfNetwork(
  s: Substrate,
  net: NetworkData & { dims?: number; points?: Float64Array },
): Substrate {
  const { dims, points } = net;
  if (dims === undefined || points === undefined) return s;
  const hidden: Point[] = [];
  for (let v = s.inputs.length + s.outputs.length; v < net.nodeCount; v++)
    hidden.push(Array.from(points.subarray(v * dims, (v + 1) * dims)));
  return { ...s, hidden };
}

export interface Panel {
  layer: Layer;
  title: string;
  x: number;
  y: number;
  w: number;
  h: number;
}

export interface SubstrateLayout {
  width: number;
  height: number;
  /** Per node in network order (inputs, outputs, hidden). */
  nodeX: Float64Array;
  nodeY: Float64Array;
  radius: number;
  /** Drawn left to right: inputs, hidden, outputs. */
  panels: Panel[];
  rowLabels: { text: string; y: number }[];
  columnLabels: { text: string; x: number; y: number }[];
  bodyGrid: boolean;
}

export interface LayoutMargins {
  top: number;
  bottom: number;
}

/** Is every layer the 7×8 body grid in slot order (so rows and columns can be named)? */
export function isBodyGridSubstrate(s: Substrate): boolean {
  return isBodyGridLayer(s.inputs) && isBodyGridLayer(s.hidden) && isBodyGridLayer(s.outputs);
}

const PANEL_ORDER = [
  { layer: Layer.Input, title: 'inputs' },
  { layer: Layer.Hidden, title: 'hidden' },
  { layer: Layer.Output, title: 'outputs' },
] as const;

export function layoutSubstrate(
  s: Substrate,
  width: number,
  height: number,
  margins: LayoutMargins = { top: 48, bottom: 36 },
): SubstrateLayout {
  const bodyGrid = isBodyGridSubstrate(s);
  const n = nodeCount(s);
  let xMin = Infinity;
  let xMax = -Infinity;
  let yMin = Infinity;
  let yMax = -Infinity;
  for (let v = 0; v < n; v++) {
    const p = nodePoint(s, v);
    const x = p[0] ?? 0;
    const y = p[1] ?? 0;
    xMin = Math.min(xMin, x);
    xMax = Math.max(xMax, x);
    yMin = Math.min(yMin, y);
    yMax = Math.max(yMax, y);
  }
  if (!(xMax > xMin)) [xMin, xMax] = [xMin - 1, xMin + 1];
  if (!(yMax > yMin)) [yMin, yMax] = [yMin - 1, yMin + 1];

  const left = bodyGrid ? 78 : 12;
  const right = 12;
  const gap = 16;
  const pw = Math.max(30, (width - left - right - 2 * gap) / 3);
  const ph = Math.max(30, height - margins.top - margins.bottom);
  // node spacing in the body grid: 8 columns over x ∈ [−1, 1] (closest 0.28 apart), 7 rows
  const cols = bodyGrid
    ? 8
    : Math.max(2, Math.ceil(Math.sqrt(Math.max(s.inputs.length, s.hidden.length, s.outputs.length))));
  const rows = bodyGrid ? 7 : cols;
  const radius = Math.max(2.5, Math.min(pw / cols, ph / rows) * 0.3);
  const pad = radius * 2.2;
  const panels: Panel[] = PANEL_ORDER.map((p, i) => ({ ...p, x: left + i * (pw + gap), y: margins.top, w: pw, h: ph }));
  const panelOf = new Map(panels.map((p) => [p.layer, p]));
  const mapX = (panel: Panel, x: number): number => panel.x + pad + ((x - xMin) / (xMax - xMin)) * (panel.w - 2 * pad);
  const mapY = (panel: Panel, y: number): number => panel.y + pad + ((yMax - y) / (yMax - yMin)) * (panel.h - 2 * pad);

  const nodeX = new Float64Array(n);
  const nodeY = new Float64Array(n);
  const ni = s.inputs.length;
  const no = s.outputs.length;
  for (let v = 0; v < n; v++) {
    const layer = v < ni ? Layer.Input : v < ni + no ? Layer.Output : Layer.Hidden;
    const panel = panelOf.get(layer)!;
    const p = nodePoint(s, v);
    nodeX[v] = mapX(panel, p[0] ?? 0);
    nodeY[v] = mapY(panel, p[1] ?? 0);
  }

  const rowLabels: { text: string; y: number }[] = [];
  const columnLabels: { text: string; x: number; y: number }[] = [];
  if (bodyGrid) {
    const first = panels[0]!;
    for (const row of ROWS) rowLabels.push({ text: row.name, y: mapY(first, row.y) });
    for (const panel of panels) {
      LEG_NAMES.forEach((leg, k) =>
        columnLabels.push({ text: leg, x: mapX(panel, LEG_X[k]!), y: panel.y + panel.h + 12 }),
      );
    }
  }
  return { width, height, nodeX, nodeY, radius, panels, rowLabels, columnLabels, bodyGrid };
}

/** The node under (px, py) within `slack` node radii, or −1. */
export function nodeAt(layout: SubstrateLayout, px: number, py: number, slack = 1.6): number {
  const r2 = (layout.radius * slack) ** 2;
  let best = -1;
  let bestD = r2;
  for (let v = 0; v < layout.nodeX.length; v++) {
    const d = (layout.nodeX[v]! - px) ** 2 + (layout.nodeY[v]! - py) ** 2;
    if (d <= bestD) {
      bestD = d;
      best = v;
    }
  }
  return best;
}

/** A node's name for the read-out: "input · Femur L2", "input · misc L4 (yaw)", "hidden 12 (x, y)". */
export function describeNode(s: Substrate, node: number, bodyGrid = isBodyGridSubstrate(s)): string {
  const ni = s.inputs.length;
  const no = s.outputs.length;
  const [layer, index] =
    node < ni ? ['input', node] : node < ni + no ? ['output', node - ni] : ['hidden', node - ni - no];
  if (bodyGrid) {
    const row = ROWS[Math.floor(index / LEG_NAMES.length)]!.name;
    const leg = LEG_NAMES[index % LEG_NAMES.length]!;
    const misc = layer === 'input' && row === 'misc' ? miscInputName(index, s.symmetry === 'bilateral') : undefined;
    const use = misc ? ` (${misc})` : layer === 'input' && row === 'misc' ? ' (unused)' : '';
    return `${layer} · ${row} ${leg}${use}`;
  }
  const p = nodePoint(s, node);
  return `${layer} ${index} (${p.map((c) => c.toFixed(2)).join(', ')})`;
}
