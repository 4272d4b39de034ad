/**
 * The thesis's rig (github.com/Reewr/master, MIT licence), validated once on first use.
 * Masses as in the file (the thesis program's); createSpider applies the thesis text's masses by
 * default (see withMassVariant).
 */
import thesisJson from './thesis-spider.json';
import { parseMorphology, type Morphology } from './morphology';

export const THESIS_MORPHOLOGY: Morphology = parseMorphology(thesisJson);
