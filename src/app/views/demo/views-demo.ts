/**
 * A page that mounts the substrate and CPPN views on a genome and drives the network with
 * sensor-like inputs, without the rest of the app. Entry point (it installs `window.__viewsDemo`):
 * open src/app/views/demo/index.html under `npm run dev`, or inject it as the e2e spec does.
 */
import { decoderFor } from '../../../core/hyperneat/network-decoder';
import type { NetworkController } from '../../../controllers/network-controller';
import { decodedController } from '../../../controllers/genome-controller';
import { THESIS_SUBSTRATE } from '../../../core/hyperneat/substrate';
import { MISC_SLOTS, SLOT_COUNT, contactSlot, jointSlot } from '../../../core/layout/body-grid';
import {
  attachGenomeDrop,
  copyText,
  createGenomeFilePicker,
  downloadText,
  genomeFromLocation,
  shareLinkHere,
} from '../../genome-io/browser-io';
import { genomeFileName, loadGenomeText } from '../../genome-io/genome-load';
import type { GenomeLoadResult } from '../../genome-io/load-result';
import { encodeShareHash, genomeFromShareHash } from '../../genome-io/share-link';
import { RunStore, deleteRunDatabase } from '../../storage/run-store';
import { CppnView } from '../cppn-view';
import { SubstrateView } from '../substrate-view';
import type { LinkFilterChanges } from '../substrate-links';

const CSS = `
#views-demo { position: fixed; inset: 0; z-index: 100000; display: grid; grid-template-rows: 3fr 2fr auto; gap: 8px; padding: 8px; background: #0b0f13; box-sizing: border-box; }
#views-demo canvas { width: 100%; height: 100%; border-radius: 6px; }
#views-demo .row { min-height: 0; }
#views-demo p { margin: 0; color: #d3dce4; font: 12px system-ui, sans-serif; white-space: pre-wrap; }
#views-demo.genome-drop-active { outline: 3px dashed #ff9632; outline-offset: -6px; }
`;

export interface ViewsDemo {
  substrate: SubstrateView;
  cppn: CppnView;
  /** Loads genome text (JSON or MultiNEAT); a bad one leaves the shown genome and reports why. */
  load(text: string, source: string, substrateText?: string): GenomeLoadResult;
  setFilters(changes: LinkFilterChanges): void;
  summary(): ReturnType<SubstrateView['connectionSummary']>;
  message(): string;
  shareHash(): string | null;
  /** Saves the shown genome as a file (a download). */
  download(): string | null;
  /** Copies the share link of the shown genome; resolves to whether it worked. */
  copyShareLink(): Promise<boolean>;
  loadShareHash(hash: string): GenomeLoadResult | null;
  /** Frames drawn with live activations so far. */
  frames(): number;
  RunStore: typeof RunStore;
  deleteRunDatabase: typeof deleteRunDatabase;
  destroy(): void;
}

declare global {
  interface Window {
    __viewsDemo?: ViewsDemo;
  }
}

export function mountViewsDemo(parent: HTMLElement = document.body): ViewsDemo {
  const style = document.createElement('style');
  style.textContent = CSS;
  document.head.appendChild(style);
  const root = document.createElement('div');
  root.id = 'views-demo';
  root.innerHTML =
    '<div class="row"><canvas id="substrate-canvas"></canvas></div><div class="row"><canvas id="cppn-canvas"></canvas></div><p id="views-message" role="status"></p>';
  parent.appendChild(root);
  const messageEl = root.querySelector<HTMLParagraphElement>('#views-message')!;
  const substrateView = new SubstrateView(root.querySelector<HTMLCanvasElement>('#substrate-canvas')!, {
    substrate: THESIS_SUBSTRATE,
  });
  const cppnView = new CppnView(root.querySelector<HTMLCanvasElement>('#cppn-canvas')!);
  let controller: NetworkController | null = null;
  let current: Extract<GenomeLoadResult, { ok: true }> | null = null;
  let frames = 0;
  let raf = 0;
  const inputs = new Float64Array(SLOT_COUNT);
  const outputs = new Float64Array(SLOT_COUNT);

  const apply = (r: GenomeLoadResult): GenomeLoadResult => {
    if (!r.ok) {
      messageEl.textContent = r.message; // the shown genome stays
      return r;
    }
    const decoded = decodedController(decoderFor(r.file.substrate, r.file), r.file.genome, r.file, r.file.controller);
    const network = decoded.network;
    controller = decoded.create();
    current = r;
    substrateView.setNetwork(network, r.file.substrate);
    cppnView.setGenome(r.file.genome);
    messageEl.textContent = `${r.source}: genome ${r.file.genome.id}, ${r.file.genome.neurons.length} neurons, ${r.file.genome.links.length} links → ${network.rowStart[network.nodeCount]} connections`;
    return r;
  };

  // sensor-like inputs: body angles, a sine clock, legs swinging and feet touching down in turn
  const tick = (now: number): void => {
    raf = requestAnimationFrame(tick);
    if (!controller) return;
    const t = now / 1000;
    inputs.fill(0);
    inputs[MISC_SLOTS.pitch] = 0.05 * Math.sin(t * 1.3);
    inputs[MISC_SLOTS.roll] = 0.04 * Math.cos(t * 0.9);
    inputs[MISC_SLOTS.sin2t] = Math.sin(2 * t);
    inputs[MISC_SLOTS.cos2t] = Math.cos(2 * t);
    for (let leg = 0; leg < 8; leg++) {
      const phase = 2 * t + (leg % 4) * (Math.PI / 2) + (leg >= 4 ? Math.PI : 0);
      for (let seg = 0; seg < 5; seg++) inputs[jointSlot(leg, seg)] = 0.6 * Math.sin(phase + seg * 0.4);
      inputs[contactSlot(leg)] = Math.sin(phase) > 0 ? 1 : 0;
    }
    controller.act(inputs, t, outputs);
    substrateView.setActivations(controller.network.values);
    frames++;
  };
  raf = requestAnimationFrame(tick);
  const detachDrop = attachGenomeDrop(root, apply);
  const picker = createGenomeFilePicker(apply);
  const fromHash = genomeFromLocation();
  if (fromHash) apply(fromHash);

  return {
    substrate: substrateView,
    cppn: cppnView,
    load: (text, source, substrateText) =>
      apply(
        loadGenomeText(text, source, substrateText === undefined ? {} : { substrateText, substrateName: 'substrate' }),
      ),
    setFilters: (changes) => substrateView.setFilters(changes),
    summary: () => substrateView.connectionSummary(),
    message: () => messageEl.textContent ?? '',
    shareHash: () => (current ? encodeShareHash(current.text) : null),
    download: () => {
      if (!current) return null;
      const name = genomeFileName(current.file);
      downloadText(current.text, name);
      return name;
    },
    copyShareLink: () => (current ? copyText(shareLinkHere(current.text)) : Promise.resolve(false)),
    loadShareHash: (hash) => {
      const r = genomeFromShareHash(hash);
      return r ? apply(r) : null;
    },
    frames: () => frames,
    RunStore,
    deleteRunDatabase,
    destroy: () => {
      cancelAnimationFrame(raf);
      detachDrop();
      picker.destroy();
      substrateView.destroy();
      cppnView.destroy();
      root.remove();
      style.remove();
    },
  };
}

window.__viewsDemo = mountViewsDemo();
