#!/usr/bin/env python3
"""Where a population's free-walk distance error comes from, per kind of step.

Reads the --steps-csv of bench/study_population (python3 standard library only):

    build/bin/study_population --population development --first 8 --people 16 \
        --gait-model fitted --steps-csv /tmp/steps.csv
    scripts/analysis/free-walk-bias.py /tmp/steps.csv

Per free walk, the estimate minus the covered true length (the per-step
targets add up to the walk's distance) in % of the distance, split into
  merged: detected steps covering more than 1.5 x the walk's median (a lost
          valley: the step stands for two, its estimate for one),
  ends:   the first two and last two steps (not merged),
  steady: the rest;
the per-step spread of ln f and ln g on steady steps, per step and over the
step pair / centred stride (as SignalConfig::featureSpan computes them); and
the anchor surface (recovered from its column: it is linear in 1, g^0.25, f,
f g^0.25) evaluated at the centred-stride features of the same steps: how
much of its error the features' noise through the surface makes.
Means over walks.
"""
import collections
import csv
import math
import sys


def num(row, key):
    v = row[key]
    return float(v) if v not in ("nan", "") else float("nan")


def spanned(rows, span):
    """(f, g) per step over `span` (step, pair, centred), as signal::StepSpanFilter."""
    dur = [1.0 / num(r, "frequency_hz") for r in rows]
    g = [num(r, "strength_g") for r in rows]
    out = []
    for i in range(len(rows)):
        self = 2.0 if span == "centred" else 1.0
        w, t, s = self, self * dur[i], self * g[i]
        if span != "step" and i > 0:
            w, t, s = w + 1, t + dur[i - 1], s + g[i - 1]
        if span == "centred" and i + 1 < len(rows):
            w, t, s = w + 1, t + dur[i + 1], s + g[i + 1]
        out.append((w / t, s / w))
    return out


def solve(a, b):
    n = len(b)
    m = [row[:] + [b[i]] for i, row in enumerate(a)]
    for c in range(n):
        p = max(range(c, n), key=lambda r: abs(m[r][c]))
        m[c], m[p] = m[p], m[c]
        if abs(m[c][c]) < 1e-12:
            continue
        for r in range(n):
            if r != c:
                f = m[r][c] / m[c][c]
                for k in range(c, n + 1):
                    m[r][k] -= f * m[c][k]
    return [m[i][n] / m[i][i] if abs(m[i][i]) > 1e-12 else 0.0 for i in range(n)]


def basis(f, g):
    u = g ** 0.25
    return [1.0, u, f, f * u]


def anchor_coefficients(walks, person):
    a = [[0.0] * 4 for _ in range(4)]
    b = [0.0] * 4
    for (p, _), rows in walks.items():
        if p != person:
            continue
        for r in rows:
            x = basis(num(r, "frequency_hz"), num(r, "strength_g"))
            for i in range(4):
                b[i] += x[i] * num(r, "anchor_cm")
                for j in range(4):
                    a[i][j] += x[i] * x[j]
    return solve(a, b)


def sd(v):
    m = sum(v) / len(v)
    return (sum((x - m) ** 2 for x in v) / len(v)) ** 0.5


def main(path):
    walks = collections.OrderedDict()
    for r in csv.DictReader(open(path)):
        walks.setdefault((r["person"], r["walk"]), []).append(r)
    split = collections.defaultdict(float)
    noise = collections.defaultdict(list)
    jensen = collections.defaultdict(list)
    coef = {p: anchor_coefficients(walks, p) for p in {k[0] for k in walks}}
    free = 0
    for (person, _), rows in walks.items():
        kind = "marker" if rows[0]["marker"] == "1" else "free"
        ok = [i for i, r in enumerate(rows) if not math.isnan(num(r, "target_cm"))]
        targets = sorted(num(rows[i], "target_cm") for i in ok)
        total, median = sum(targets), targets[len(targets) // 2]
        for span in ("step", "pair", "centred"):
            steady = spanned(rows, span)[2:-2]
            noise[(kind, span)].append((sd([math.log(f) for f, _ in steady]), sd([math.log(g) for _, g in steady])))
        c = coef[person]
        at = lambda fg: sum(a * x for a, x in zip(c, basis(*fg)))
        own = sum(num(rows[i], "anchor_cm") for i in ok)
        centred = spanned(rows, "centred")
        jensen[kind].append((100 * (own / total - 1), 100 * (sum(at(centred[i]) for i in ok) / total - 1)))
        if kind != "free":
            continue
        free += 1
        for i in ok:
            r = rows[i]
            part = "merged" if num(r, "target_cm") > 1.5 * median else ("ends" if i < 2 or i >= len(rows) - 2 else "steady")
            for model in ("fuzzy", "anchor"):
                split[(model, part)] += 100 * (num(r, model + "_cm") - num(r, "target_cm")) / total
            if part == "merged":
                split[("count", "merged")] += 1
    print("free walks: estimate - covered true length, %% of the distance (mean over %d walks)" % free)
    for model in ("fuzzy", "anchor"):
        parts = [split[(model, p)] / free for p in ("merged", "ends", "steady")]
        print("  %-6s merged %+.2f  ends %+.2f  steady %+.2f  total %+.2f" % (model, *parts, sum(parts)))
    print("  merged steps per free walk: %.2f" % (split[("count", "merged")] / free))
    print("steady steps: sd of ln f / ln g")
    for (kind, span), v in sorted(noise.items()):
        print("  %-6s %-7s %.3f / %.3f" % (kind, span, sum(x[0] for x in v) / len(v), sum(x[1] for x in v) / len(v)))
    print("anchor surface: its own estimate vs the same surface at the centred-stride features (%, mean over walks)")
    for kind, v in jensen.items():
        print("  %-6s %+.2f -> %+.2f" % (kind, sum(x[0] for x in v) / len(v), sum(x[1] for x in v) / len(v)))


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit("usage: free-walk-bias.py STEPS.csv (study_population --steps-csv)")
    main(sys.argv[1])
