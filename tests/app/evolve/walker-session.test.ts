// The evolve view's run until a walker (EvolutionSession with untilWalker), its bar judged by the
// production 'walker-bar' worker handler (a WorkerPool whose "worker" runs the registry in this
// thread). Tiny runs cannot walk, so the passing case lowers the bar (a test-only bar on the job;
// vital contact still fails) on spiders that barely move.
import { describe, expect, it } from 'vitest';
import { EvolutionSession } from '../../../src/app/evolve/evolution-session';
import * as genomeHandler from '../../../src/evolution/evaluate-genome';
import type { GenomeEvaluation, GenomeJob } from '../../../src/evolution/evaluate-genome';
import type { GenomeEvaluator } from '../../../src/evolution/evolution-run';
import { defaultRunSettings, type RunSettings } from '../../../src/evolution/run-settings';
import { SerialEvaluator } from '../../../src/evolution/serial-evaluator';
import { WALKER_BAR, type WalkerBar, type WalkerBarResult } from '../../../src/evolution/walker-bar';
import type { WalkerBarJob } from '../../../src/evolution/walker-bar-job';
import { poolBarChecker, type WalkerCheck } from '../../../src/evolution/walker-goal';
import { inProcessPool } from '../../fixtures/in-process-pool';

const SETTINGS = defaultRunSettings('walk', {
  seed: 5,
  populationSize: 4,
  task: { seconds: 0.2, preparationSeconds: 0.2 },
  substrate: { maxWeight: 0.01 },
  controller: { outputOrigin: 'rest-pose' },
});
const LOW: WalkerBar = { distance15: -1000, ratio: -1000, sidewaysFraction: 1000, seconds: 15 };
const SLOW = 600_000; // a limit for a loaded machine, not a timed assertion

let evaluations = 0;
const serial = (s: RunSettings): GenomeEvaluator =>
  new SerialEvaluator<GenomeJob, GenomeEvaluation>(
    (job) => {
      evaluations++;
      return genomeHandler.handle(s, job);
    },
    () => genomeHandler.setup(s),
  );
const barPool = (bar?: WalkerBar) => () =>
  poolBarChecker(inProcessPool<WalkerBarJob, WalkerBarResult, null>('walker-bar', null, 1), bar);

function session(bar?: WalkerBar): { s: EvolutionSession; checks: { check: WalkerCheck; passed: boolean }[] } {
  const s = new EvolutionSession({ createEvaluator: serial, createBarChecker: barPool(bar), workers: 1 });
  const checks: { check: WalkerCheck; passed: boolean }[] = [];
  s.on('walker-check', (e) => checks.push(e));
  return { s, checks };
}

describe('EvolutionSession until a walker', () => {
  let checkpoint = '';

  it(
    'stops at the first champion that passes (a lowered bar); the run is the same as without the bar',
    async () => {
      const { s, checks } = session(LOW);
      await s.start(SETTINGS, 5, { untilWalker: true });
      await s.settled();
      expect(s.state).toBe('done');
      expect(s.generation).toBe(1);
      expect(checks.map((c) => [c.check.generation, c.passed])).toEqual([[0, true]]);
      expect(s.walker?.generation).toBe(0);
      expect(s.walker?.result.replayed_s).toBeCloseTo(15, 9);
      expect(JSON.parse(s.walker!.fileText).genome.id).toBe(s.history[0]!.bestGenomeId);
      s.extend(6); // a walker's run stays done
      expect(s.state).toBe('done');
      checkpoint = JSON.stringify(s.checkpoint());
      const plain = session();
      await plain.s.start(SETTINGS, 1);
      await plain.s.settled();
      expect(JSON.stringify(plain.s.checkpoint())).toBe(checkpoint);
      expect(plain.checks).toEqual([]);
      await Promise.all([s.reset(), plain.s.reset()]);
    },
    SLOW,
  );

  it(
    'a restored run whose champion passes is done before it evaluates anything',
    async () => {
      const { s, checks } = session(LOW);
      const before = evaluations;
      await s.restore(checkpoint, 5, { untilWalker: true });
      await s.settled();
      expect(s.state).toBe('done');
      expect(checks).toHaveLength(1);
      expect(checks[0]!.passed).toBe(true);
      expect(s.generation).toBe(1);
      expect(evaluations).toBe(before);
      await s.reset();
    },
    SLOW,
  );

  it(
    'under the real bar a still spider fails each generation and the run goes on to its target',
    async () => {
      const { s, checks } = session();
      await s.start(SETTINGS, 2, { untilWalker: true });
      await s.settled();
      expect(s.state).toBe('done');
      expect(s.generation).toBe(2);
      expect(s.walker).toBeNull();
      expect(checks.map((c) => c.passed)).toEqual([false, false]);
      const r = checks[0]!.check.result;
      expect(r.replayed_s).toBeCloseTo(15, 9);
      expect(r.failures[0]).toMatch(/units at 15 s \(bar 7\)/);
      expect(WALKER_BAR.distance15).toBe(7);
      await s.reset();
    },
    SLOW,
  );
});
