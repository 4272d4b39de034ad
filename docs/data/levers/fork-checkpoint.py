"""Forks a staged run's checkpoint taken as its last stage begins: the same population and state,
the last stage's evaluation (and, with --no-clones, NEAT's allowClones) changed. One lever at a
time from one shared start, so the later stages can be compared generation for generation.

  python3 docs/data/levers/fork-checkpoint.py IN OUT [--bare-trials N] [--no-clones]
"""
import argparse
import json

ap = argparse.ArgumentParser()
ap.add_argument('src')
ap.add_argument('dst')
ap.add_argument('--bare-trials', type=int, default=0)
ap.add_argument('--no-clones', action='store_true')
a = ap.parse_args()
c = json.load(open(a.src))
st = c['stages']
assert st['index'] == len(st['plan']) - 1 and st['enteredAt'] == c['population']['generation'], \
    'expected a checkpoint taken as its last stage begins'
if a.bare_trials:
    for ev in (c['settings']['evaluation'], st['plan'][-1]['evaluation']):
        ev['trialsWithoutLeadIn'] = a.bare_trials
if a.no_clones:
    c['settings']['neat']['allowClones'] = False
    c['population']['settings']['allowClones'] = False
json.dump(c, open(a.dst, 'w'))
