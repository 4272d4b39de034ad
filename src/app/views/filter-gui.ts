/**
 * The substrate view's filters as a lil-gui folder (the app's panel library): one checkbox per
 * link class and a weight-threshold slider. Returns the folder; destroy it with folder.destroy().
 */
import type GUI from 'lil-gui';
import { LINK_CLASS_NAMES } from '../../core/hyperneat/substrate';
import { LINK_CLASS_LABELS } from './substrate-links';
import type { SubstrateView } from './substrate-view';

export function addSubstrateFilterFolder(gui: GUI, view: SubstrateView, title = 'Substrate links'): GUI {
  const folder = gui.addFolder(title);
  const state: Record<string, boolean | number> = { ...view.filters.classes, threshold: view.filters.threshold };
  for (const name of LINK_CLASS_NAMES) {
    folder
      .add(state, name)
      .name(LINK_CLASS_LABELS[name])
      .onChange((on: boolean) => view.setFilters({ classes: { [name]: on } }));
  }
  const max = Math.max(0.01, view.connectionSummary().maxAbsWeight || 4);
  folder
    .add(state, 'threshold', 0, Math.ceil(max * 100) / 100, 0.01)
    .name('|weight| ≥')
    .onChange((t: number) => view.setFilters({ threshold: t }));
  return folder;
}
