#!/usr/bin/env python3
"""Reference vectors from the real MultiNEAT (0.12, PyPI) for our CPPN, decoder and network.

Run by hand (not in CI), from the project root:

    bash ../shared/anchors/ensure-env.sh
    ~/.cache/spider-anchors/venv/bin/python tests/reference/make_reference.py

It writes tests/reference/multineat-reference.json.gz, which tests/reference/reference.test.ts
checks our TypeScript against. Deterministic: the same MultiNEAT gives the same file.

Cases:
  - the two thesis champions on their own substrates;
  - the walking champion with MultiNEAT's recursion limit set to 8, so that it runs 8 CPPN
    activations per query like the library version the thesis pinned (not fully settled);
  - tests/fixtures/random/Random10Hidden.genome (a benchmark genome) on the walker's substrate;
  - two hand-made CPPNs where MultiNEAT's depth stops short of settling (we settle, so differ);
  - random CPPNs (fixed seed) of varied depth and all 14 activation functions, acyclic and
    cyclic, some with input-less hidden neurons (where MultiNEAT's depth stops short of settling),
    on the thesis substrate with random settings and on small random substrates of 1-4 dims.

For each case: the CPPN genome (our GenomeData JSON), the substrate (our Substrate JSON),
what MultiNEAT ran per query (depth, or 8 when the CPPN has loops), the decoded connections
(source, target as int16 and weight as float64, little-endian, base64, in MultiNEAT's order) and
the substrate network's outputs for fixed inputs (float64 base64, as some random networks
overflow to ±Infinity or NaN): after 1, 2, 4 and 8 activations from a flushed state, and over
3 steps of 4 activations without flushing (inputs changing per step).

MultiNEAT 0.12 traps, both worked around here:
  - Genome(path) leaves m_NeuronRecursionLimit uninitialised (it caps the depth, so a garbage
    value changes or empties the decode). load_genome() round-trips the genome through
    Serialize()/Deserialize() and sets the limit explicitly.
  - The Python Substrate(...) constructor rounds every coordinate to float32, so -0.71 becomes
    -0.7099999785...; weights then differ from a double decode by ~1e-7 (the links happen to be
    the same for the champions). multineat_substrate() sets the coordinates again as doubles.
"""
import base64
import gzip
import json
import math
import os
import random
import struct
import sys
import tempfile

import multineat as NEAT

ROOT = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))
FIXTURES = os.path.join(ROOT, "tests", "fixtures", "thesis")
OUT = os.path.join(ROOT, "tests", "reference", "multineat-reference.json.gz")
SEED = 20261213
FLAGS = [  # (MultiNEAT attribute, our link-class name)
    ("m_allow_input_hidden_links", "inputHidden"),
    ("m_allow_input_output_links", "inputOutput"),
    ("m_allow_hidden_hidden_links", "hiddenHidden"),
    ("m_allow_hidden_output_links", "hiddenOutput"),
    ("m_allow_output_hidden_links", "outputHidden"),
    ("m_allow_output_output_links", "outputOutput"),
    ("m_allow_looped_hidden_links", "loopedHidden"),
    ("m_allow_looped_output_links", "loopedOutput"),
]


def load_genome(path, recursion_limit=16384):
    """NEAT.Genome(path) with the recursion limit (and initial counts) set, see the module doc."""
    g = NEAT.Genome(path)
    d = json.loads(g.Serialize())
    v = d["value0"]
    assert len(v["value1"]) == g.NumNeurons() and len(v["value2"]) == g.NumLinks()
    v["value10"] = recursion_limit
    v["value12"], v["value13"] = g.NumNeurons(), g.NumLinks()
    fixed = NEAT.Genome()
    fixed.Deserialize(json.dumps(d))
    return fixed


def genome_text(g):
    """MultiNEAT genome text with full precision (repr) so both sides see the same doubles."""
    lines = [f"GenomeStart {g['id']}"]
    for n in g["neurons"]:
        lines.append(f"Neuron {n['id']} {n['type']} {n['splitY']!r} {n['activation']} {n['a']!r} {n['b']!r} "
                     f"{n['timeConstant']!r} {n['bias']!r}")
    for l in g["links"]:
        lines.append(f"Link {l['from']} {l['to']} {l['innovation']} {int(l['recurrent'])} {l['weight']!r}")
    lines.append("GenomeEnd")
    return "\n".join(lines) + "\n"


def parse_genome_text(text):
    """Our GenomeData from MultiNEAT genome text (the thesis champions)."""
    g = {"id": 0, "neurons": [], "links": []}
    for line in text.splitlines():
        t = line.split()
        if not t:
            continue
        if t[0] == "GenomeStart":
            g["id"] = int(t[1])
        elif t[0] == "Neuron":
            g["neurons"].append({"id": int(t[1]), "type": int(t[2]), "splitY": float(t[3]), "activation": int(t[4]),
                                 "a": float(t[5]), "b": float(t[6]), "timeConstant": float(t[7]), "bias": float(t[8])})
        elif t[0] == "Link":
            g["links"].append({"innovation": int(t[3]), "from": int(t[1]), "to": int(t[2]),
                               "weight": float(t[5]), "recurrent": t[4] == "1"})
    return g


def parse_substrate_text(text):
    """Our Substrate JSON from a thesis substrate dump."""
    d = {}
    for line in text.splitlines():
        if line.strip():
            k, _, v = line.strip().partition(" ")
            d[k] = v.strip()

    def pts(s):
        return [[float(x) for x in p.split(",")] for p in s[1:-1].strip("[]").split("][")]

    return {
        "inputs": pts(d["m_input_coords"]), "hidden": pts(d["m_hidden_coords"]), "outputs": pts(d["m_output_coords"]),
        "links": {ours: d[attr] == "1" for attr, ours in FLAGS},
        "hiddenActivation": int(d["m_hidden_nodes_activation"]),
        "outputActivation": int(d["m_output_nodes_activation"]),
        "maxWeight": float(d["m_max_weight_and_bias"]),
    }


def doubles_2d(points):
    out = NEAT.DoublesList2D()
    for p in points:
        row = NEAT.DoublesList()
        for v in p:
            row.append(float(v))
        out.append(row)
    return out


def multineat_substrate(s):
    m = NEAT.Substrate([iter(p) for p in s["inputs"]], [iter(p) for p in s["hidden"]], [iter(p) for p in s["outputs"]])
    # the constructor rounds every coordinate to float32 (value.cast<float>()); set them again as doubles
    m.m_input_coords = doubles_2d(s["inputs"])
    m.m_hidden_coords = doubles_2d(s["hidden"])
    m.m_output_coords = doubles_2d(s["outputs"])
    assert list(m.m_input_coords[0]) == [float(v) for v in s["inputs"][0]]
    for attr, ours in FLAGS:
        setattr(m, attr, bool(s["links"][ours]))
    m.m_leaky = False
    m.m_with_distance = False
    m.m_query_weights_only = False
    m.m_max_weight_and_bias = s["maxWeight"]
    m.m_hidden_nodes_activation = NEAT.ActivationFunction(s["hiddenActivation"])
    m.m_output_nodes_activation = NEAT.ActivationFunction(s["outputActivation"])
    return m


def dims_of(s):
    return max(len(p) for layer in ("inputs", "hidden", "outputs") for p in s[layer])


def random_cppn(rng, n_inputs, hidden, density, cycles=0, dead_ends=0):
    """Inputs (bias last), 2 outputs, hidden neurons; forward links in a random total order of the
    non-input neurons (no input-less neuron unless dead_ends), plus `cycles` back links."""
    neurons, nid = [], 1

    def neuron(t, split, act):
        nonlocal nid
        n = {"id": nid, "type": t, "splitY": split, "activation": act,
             "a": 0.0 if t in (1, 2) else round(rng.uniform(0.3, 3.0), 6),
             "b": round(rng.uniform(-0.4, 0.4), 6) if t not in (1, 2) and rng.random() < 0.25 else 0.0,
             "timeConstant": 0.0, "bias": round(rng.uniform(-1, 1), 6)}
        nid += 1
        neurons.append(n)
        return n

    for _ in range(n_inputs - 1):
        neuron(1, 0.0, 11)
    neuron(2, 0.0, 11)
    for _ in range(2):
        neuron(4, 1.0, rng.randrange(14))
    for _ in range(hidden):
        neuron(3, round(rng.random(), 6), rng.randrange(14))
    n_in = n_inputs
    rest = list(range(n_in, len(neurons)))
    rng.shuffle(rest)
    dead = set(rng.sample([i for i in rest if neurons[i]["type"] == 3], min(dead_ends, hidden)))
    links, seen = [], set()

    def link(s, t):
        if (s, t) in seen:
            return False
        seen.add((s, t))
        links.append({"innovation": 0, "from": neurons[s]["id"], "to": neurons[t]["id"],
                      "weight": rng.uniform(-3, 3), "recurrent": False})
        return True

    for pos, t in enumerate(rest):
        if t in dead:
            continue
        earlier = list(range(n_in)) + rest[:pos]
        for s in earlier:
            if rng.random() < density:
                link(s, t)
        if not any(l["to"] == neurons[t]["id"] for l in links):
            link(rng.choice(earlier), t)
    for _ in range(cycles):
        pos = rng.randrange(len(rest))
        back = rng.randrange(pos + 1)
        if back != pos:
            link(rest[back], rest[pos])
        if link(rest[pos], rest[back]):
            links[-1]["recurrent"] = True
    rng.shuffle(links)
    for i, l in enumerate(links):
        l["innovation"] = i + 1
    return {"id": rng.randrange(1, 100000), "neurons": neurons, "links": links}


def corner_cppns():
    """Two hand-made CPPNs where MultiNEAT's depth does not settle the CPPN (so we differ):
    an input-less hidden neuron (depth counts it as 0) and, without hidden neurons, an output
    feeding the other (depth is then 1)."""
    def n(i, t, act, a=1.0):
        return {"id": i, "type": t, "splitY": {1: 0.0, 2: 0.0, 3: 0.5, 4: 1.0}[t], "activation": act, "a": a, "b": 0.0,
                "timeConstant": 0.0, "bias": 0.0}

    def l(innov, f, t, w):
        return {"innovation": innov, "from": f, "to": t, "weight": w, "recurrent": False}

    ins = [n(i, 1, 11) for i in range(1, 7)] + [n(7, 2, 11)]
    # out 8 (link) = sin(1.3 x1 - 0.9 z2 + 0.8 h11), out 9 (weight) = x2 + 0.7 h11; h10 has no inputs
    inputless = {"id": 1, "neurons": ins + [n(8, 4, 9), n(9, 4, 11), n(10, 3, 6), n(11, 3, 11)],
                 "links": [l(1, 1, 8, 1.3), l(2, 6, 8, -0.9), l(3, 11, 8, 0.8), l(4, 2, 9, 1.0), l(5, 10, 11, 1.5),
                           l(6, 11, 9, 0.7), l(7, 4, 11, 0.4)]}
    # out 8 = sin(x1 + y2 - 0.2), out 9 = tanh(x2 + 1.1 out8)
    out_out = {"id": 2, "neurons": ins + [n(8, 4, 9), n(9, 4, 2)],
               "links": [l(1, 1, 8, 1.0), l(2, 5, 8, 1.0), l(3, 7, 8, -0.2), l(4, 4, 9, 1.0), l(5, 8, 9, 1.1)]}
    return [("corner-inputless-hidden", inputless), ("corner-output-feeds-output", out_out)]


def random_substrate(rng):
    def layer(n, d):
        return [[round(rng.uniform(-1, 1), 2) for _ in range(rng.choice([d, d, max(1, d - 1)]))] for _ in range(n)]

    d = rng.randint(1, 4)
    s = {"inputs": layer(rng.randint(3, 14), d), "hidden": layer(rng.randint(0, 12), d),
         "outputs": layer(rng.randint(2, 10), d),
         "links": {ours: rng.random() < 0.8 for _, ours in FLAGS},
         "hiddenActivation": rng.randrange(14), "outputActivation": rng.randrange(14),
         "maxWeight": round(rng.uniform(0.5, 5), 3)}
    s["inputs"][0] = [round(rng.uniform(-1, 1), 2) for _ in range(d)]  # someone has all d dims
    return s


def thesis_variant(rng, base):
    s = json.loads(json.dumps(base))
    s["links"] = {k: rng.random() < 0.85 for k in s["links"]}
    s["hiddenActivation"], s["outputActivation"] = rng.randrange(14), rng.randrange(14)
    s["maxWeight"] = round(rng.uniform(0.5, 5), 3)
    return s


def b64(fmt, values):
    return base64.b64encode(struct.pack("<%d%s" % (len(values), fmt), *values)).decode("ascii")


def fixed_inputs(n, step):
    return [math.sin(0.37 * i + 0.1 + 0.5 * step) for i in range(n)]


def run_case(name, genome, substrate, recursion_limit=16384, note=""):
    with tempfile.NamedTemporaryFile("w", suffix=".genome", delete=False) as f:
        f.write(genome_text(genome))
        path = f.name
    try:
        g = load_genome(path, recursion_limit)
    finally:
        os.unlink(path)
    loops = g.HasLoops()
    if not loops:
        g.CalculateDepth()
    per_query = 8 if loops else g.GetDepth()
    net = NEAT.NeuralNetwork()
    rng = NEAT.RNG()
    rng.Seed(0)
    g.BuildHyperNEATPhenotype(net, multineat_substrate(substrate), rng)
    conns = [(c.source_neuron_idx, c.target_neuron_idx, c.weight) for c in net.connections]
    n_in = len(substrate["inputs"])
    x = fixed_inputs(n_in, 0)
    net.Flush()
    net.Input(x)
    flushed, done = {}, 0
    for k in (1, 2, 4, 8):
        while done < k:
            net.Activate()
            done += 1
        flushed[str(k)] = b64("d", list(net.Output()))
    net.Flush()
    kept = []
    for step in range(3):
        net.Input(fixed_inputs(n_in, step))
        for _ in range(4):
            net.Activate()
        kept.append(b64("d", list(net.Output())))
    return {
        "name": name, "note": note, "genome": genome, "substrate": substrate,
        "multineat": {"has_loops": bool(loops), "activations_per_query": int(per_query),
                      "recursion_limit": recursion_limit},
        "connections": {"count": len(conns), "source": b64("h", [c[0] for c in conns]),
                        "target": b64("h", [c[1] for c in conns]), "weight": b64("d", [c[2] for c in conns])},
        "outputs": {"inputs_seed": "sin(0.37 i + 0.1 + 0.5 step)", "flushed": flushed, "kept_4_per_step": kept},
    }


def main():
    cases = []
    thesis = {}
    for champ in ("Walking", "Standing"):
        genome = parse_genome_text(open(os.path.join(FIXTURES, f"{champ}Champion.genome")).read())
        subst = parse_substrate_text(open(os.path.join(FIXTURES, f"{champ}Champion.substrate")).read())
        thesis[champ] = subst
        cases.append(run_case(f"thesis-{champ.lower()}", genome, subst, note="thesis champion"))
        if champ == "Walking":
            cases.append(run_case("thesis-walking-8-activations", genome, subst, recursion_limit=8,
                                  note="recursion limit 8: 8 CPPN activations per query, as the thesis-era library"))
    bench = parse_genome_text(open(os.path.join(ROOT, "tests", "fixtures", "random", "Random10Hidden.genome")).read())
    cases.append(run_case("random-10-hidden-bench", bench, thesis["Walking"], note="tests/fixtures/random, used by bench:neat"))
    for name, genome in corner_cppns():
        cases.append(run_case(name, genome, thesis["Walking"], note="MultiNEAT's depth does not settle this CPPN"))
    rng = random.Random(SEED)
    for i in range(12):
        hidden = rng.randint(0, 12)
        genome = random_cppn(rng, 7, hidden, rng.uniform(0.08, 0.5),
                             cycles=2 if i % 4 == 3 else 0, dead_ends=1 if i % 6 == 5 else 0)
        cases.append(run_case(f"random-thesis-{i}", genome, thesis_variant(rng, thesis["Walking"])))
    for i in range(30):
        subst = random_substrate(rng)
        hidden = rng.randint(0, 14)
        genome = random_cppn(rng, 2 * dims_of(subst) + 1, hidden, rng.uniform(0.08, 0.6),
                             cycles=rng.randint(1, 3) if i % 3 == 2 else 0, dead_ends=1 if i % 5 == 4 else 0)
        cases.append(run_case(f"random-small-{i}", genome, subst))
    doc = {"generator": "tests/reference/make_reference.py", "multineat": "0.12", "seed": SEED, "cases": cases}
    raw = json.dumps(doc, separators=(",", ":"), allow_nan=False).encode()
    with open(OUT, "wb") as f:
        f.write(gzip.compress(raw, compresslevel=9, mtime=0))
    summary = [(c["name"], c["connections"]["count"], c["multineat"]["activations_per_query"]) for c in cases]
    print(json.dumps({"cases": len(cases), "bytes_gz": os.path.getsize(OUT), "bytes_json": len(raw),
                      "summary": summary[:5]}))
    return 0


if __name__ == "__main__":
    sys.exit(main())
