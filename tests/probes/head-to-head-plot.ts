// Probe (not a test): issue 14 item 5's head-to-head, read back from its run logs. Reads
// docs/data/h2h/<arm>-s<seed>.log.jsonl (and <arm>-s<seed>.replay60.json where present), writes
// docs/img/head-to-head.svg (best 15-s distance per generation: median over seeds per arm, thin line per
// seed) and prints the markdown table rows of docs/future-work.md. Minutes are the wall time of the
// run's train commands, summed from commands.txt's END lines since its last fresh START (a resumed
// run's log keeps no evalSeconds of the generations before the resume).
// npx tsx tests/probes/head-to-head-plot.ts
import { existsSync, readdirSync, readFileSync, writeFileSync } from 'node:fs';
import { judgeWalker, WALKER_BAR } from '../../src/evolution/walker-bar';
import { median } from '../../src/core/math/median';

const DIR = 'docs/data/h2h';
const SVG = 'docs/img/head-to-head.svg';
const ARMS = [
  { key: 'hyperneat', label: 'HyperNEAT', colour: '#1f77b4' },
  { key: 'novelty', label: 'novelty search', colour: '#d62728' },
  { key: 'supg', label: 'SUPG', colour: '#2ca02c' },
  { key: 'es', label: 'ES-HyperNEAT', colour: '#9467bd' },
] as const;
const WALK_BAR_15S = WALKER_BAR.distance15;

interface LogLine {
  generation: number;
  best: number;
  bestSummary?: { distance_z_at_15s: number | null; distance_z: number };
}
interface Replay {
  seconds: number;
  distance_z: number;
  distance_z_at_15s: number;
  max_abs_x: number;
  vital_contact_s: number;
  fell: boolean;
  upright_s: number;
}
interface Run {
  arm: string;
  seed: number;
  /** The generation best's 15-s distance (the genome with the best task fitness). */
  distance: number[];
  minutes: number;
  replay: Replay | null;
}

/** Wall seconds per "<arm>-s<seed>", summed over that run's train commands since its last fresh start. */
function wallSeconds(): Map<string, number> {
  const wall = new Map<string, number>();
  for (const line of readFileSync(`${DIR}/commands.txt`, 'utf8').split('\n')) {
    const start = / START (\w+) s(\d+): /.exec(line);
    if (start && !line.includes('--resume')) wall.set(`${start[1]}-s${start[2]}`, 0);
    const end = / END (\w+) s(\d+) G=\d+ rc=0 wall=([\d.]+)/.exec(line);
    if (end) wall.set(`${end[1]}-s${end[2]}`, (wall.get(`${end[1]}-s${end[2]}`) ?? 0) + Number(end[3]));
  }
  return wall;
}

function readRuns(): Run[] {
  const runs: Run[] = [];
  const wall = wallSeconds();
  for (const name of readdirSync(DIR).sort()) {
    const m = /^(\w+)-s(\d+)\.log\.jsonl$/.exec(name);
    if (!m) continue;
    const lines = readFileSync(`${DIR}/${name}`, 'utf8')
      .split('\n')
      .filter((l) => l.trim() !== '')
      .map((l) => JSON.parse(l) as LogLine);
    const replayPath = `${DIR}/${m[1]}-s${m[2]}.replay60.json`;
    runs.push({
      arm: m[1]!,
      seed: Number(m[2]),
      distance: lines.map((l) => l.bestSummary?.distance_z_at_15s ?? l.bestSummary?.distance_z ?? 0),
      minutes: (wall.get(`${m[1]}-s${m[2]}`) ?? Number.NaN) / 60,
      replay: existsSync(replayPath) ? (JSON.parse(readFileSync(replayPath, 'utf8')) as Replay) : null,
    });
  }
  return runs;
}

function svg(runs: readonly Run[]): string {
  const W = 680;
  const H = 400;
  const L = 56;
  const R = 150;
  const T = 24;
  const B = 48;
  const gens = Math.max(...runs.map((r) => r.distance.length));
  const all = runs.flatMap((r) => r.distance);
  const yMax = Math.max(WALK_BAR_15S, ...all) * 1.05;
  const yMin = Math.min(0, ...all);
  const x = (g: number) => L + (g / Math.max(1, gens - 1)) * (W - L - R);
  const y = (d: number) => T + ((yMax - d) / (yMax - yMin)) * (H - T - B);
  const path = (ds: readonly number[]) =>
    ds.map((d, g) => `${g ? 'L' : 'M'}${x(g).toFixed(1)},${y(d).toFixed(1)}`).join(' ');
  const out: string[] = [
    `<svg xmlns="http://www.w3.org/2000/svg" width="${W}" height="${H}" viewBox="0 0 ${W} ${H}" font-family="sans-serif" font-size="12">`,
    `<rect width="${W}" height="${H}" fill="white"/>`,
  ];
  for (let g = 0; g < gens; g++)
    out.push(`<text x="${x(g).toFixed(1)}" y="${H - B + 16}" text-anchor="middle">${g}</text>`);
  for (let d = Math.ceil(yMin); d <= yMax; d++)
    out.push(
      `<line x1="${L}" x2="${W - R}" y1="${y(d).toFixed(1)}" y2="${y(d).toFixed(1)}" stroke="#eee"/>`,
      `<text x="${L - 6}" y="${(y(d) + 4).toFixed(1)}" text-anchor="end">${d}</text>`,
    );
  out.push(
    `<line x1="${L}" x2="${W - R}" y1="${y(WALK_BAR_15S).toFixed(1)}" y2="${y(WALK_BAR_15S).toFixed(1)}" stroke="#888" stroke-dasharray="5,4"/>`,
    `<text x="${W - R - 4}" y="${(y(WALK_BAR_15S) - 5).toFixed(1)}" text-anchor="end" fill="#666">walk bar: 7 units at 15 s</text>`,
    `<text x="${(L + W - R) / 2}" y="${H - 10}" text-anchor="middle">generation</text>`,
    `<text transform="translate(16,${(T + H - B) / 2}) rotate(-90)" text-anchor="middle">generation best: distance at 15 s (units, +z)</text>`,
    `<rect x="${L}" y="${T}" width="${W - L - R}" height="${H - T - B}" fill="none" stroke="#444"/>`,
  );
  ARMS.forEach((arm, i) => {
    const mine = runs.filter((r) => r.arm === arm.key);
    if (mine.length === 0) return;
    for (const r of mine)
      out.push(`<path d="${path(r.distance)}" fill="none" stroke="${arm.colour}" stroke-width="1.2" opacity="0.6"/>`);
    const n = Math.min(...mine.map((r) => r.distance.length));
    const med = Array.from({ length: n }, (_, g) => median(mine.map((r) => r.distance[g]!)));
    out.push(
      `<path d="${path(med)}" fill="none" stroke="${arm.colour}" stroke-width="2.5"/>`,
      `<line x1="${W - R + 12}" x2="${W - R + 36}" y1="${T + 14 + i * 20}" y2="${T + 14 + i * 20}" stroke="${arm.colour}" stroke-width="2.5"/>`,
      `<text x="${W - R + 42}" y="${T + 18 + i * 20}">${arm.label} (${mine.length})</text>`,
    );
  });
  out.push(
    `<text x="${W - R + 12}" y="${T + 18 + ARMS.length * 20 + 8}" fill="#666">thick: median</text>`,
    `<text x="${W - R + 12}" y="${T + 18 + ARMS.length * 20 + 24}" fill="#666">thin: one seed</text>`,
    '</svg>',
  );
  return `${out.join('\n')}\n`;
}

const f2 = (v: number) => v.toFixed(2);
const runs = readRuns();
writeFileSync(SVG, svg(runs));
console.log(
  '| arm | seed | generation best, 15-s distance per generation | best | minutes | 60-s replay: at 15 s | at 60 s | sideways | vital contact s | upright s | walk bar |',
);
console.log('|---|---|---|---|---|---|---|---|---|---|---|');
/** The bar's verdict in short: what fails (src/evolution/walker-bar.ts judges). */
const verdict = (p: Replay): string => {
  const v = judgeWalker(p);
  if (v.passed) return 'passed';
  const d15 = p.distance_z_at_15s;
  const fails = [
    d15 < WALKER_BAR.distance15 ? `< ${WALKER_BAR.distance15} at 15 s` : '',
    p.vital_contact_s > 0 ? 'vital contact' : '',
    p.distance_z < WALKER_BAR.ratio * d15 ? `60 s < ${WALKER_BAR.ratio}× 15 s` : '',
    p.max_abs_x > WALKER_BAR.sidewaysFraction * p.distance_z ? 'sideways' : '',
  ];
  return `no: ${fails.filter((f) => f !== '').join(', ')}`;
};
for (const arm of ARMS)
  for (const r of runs.filter((q) => q.arm === arm.key)) {
    const p = r.replay;
    const cells = p
      ? [p.distance_z_at_15s, p.distance_z, p.max_abs_x, p.vital_contact_s, p.upright_s].map(f2).concat(verdict(p))
      : ['–', '–', '–', '–', '–', '–'];
    console.log(
      `| ${arm.label} | ${r.seed} | ${r.distance.map(f2).join(' ')} | ${f2(Math.max(...r.distance))} | ${r.minutes.toFixed(1)} | ${cells.join(' | ')} |`,
    );
  }
console.log(
  '\n| arm | runs | median best 15-s distance | median minutes | median 60-s distance | median sideways | median vital contact s | walkers |',
);
console.log('|---|---|---|---|---|---|---|---|');
for (const arm of ARMS) {
  const mine = runs.filter((r) => r.arm === arm.key);
  if (mine.length === 0) continue;
  const reps = mine.flatMap((r) => (r.replay ? [r.replay] : []));
  const med = (f: (p: Replay) => number) => (reps.length ? f2(median(reps.map(f))) : '–');
  const walkers = reps.filter((p) => judgeWalker(p).passed).length;
  console.log(
    `| ${arm.label} | ${mine.length} | ${f2(median(mine.map((r) => Math.max(...r.distance))))} | ${median(mine.map((r) => r.minutes)).toFixed(1)} | ${med((p) => p.distance_z)} | ${med((p) => p.max_abs_x)} | ${med((p) => p.vital_contact_s)} | ${walkers} of ${reps.length} |`,
  );
}
console.log(`\nwrote ${SVG}`);
