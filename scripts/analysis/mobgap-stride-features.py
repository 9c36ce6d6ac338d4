#!/usr/bin/env python3
"""Do per-step features or stride features follow the true steps of mobgap-lab?

    scripts/analysis/mobgap-stride-features.py [build/bin/stepfis] [../shared/datasets/mobgap-lab]

Runs `stepfis steps --json` on every recording (the default chain), takes the
detected steps a true length covers (at least half inside true steps, as the
tuner's targets), and per person compares, for the per-step features and
those over the step pair / the centred stride (as signal::StepSpanFilter):
  - sd of ln(f / f_mid), f_mid = 1 / the interval between the mid-points of
    the true steps holding the step's two valleys (the cadence the step
    would have if its valleys sat at mid-step), and corr(f, f_mid);
  - corr(g^0.25, covered true length);
  - leave-one-walk-out RMSE (cm) of the 2-term law L = b0 + b1 g^0.25
    (least squares on the other walks).
python3 standard library only.
"""
import collections
import glob
import json
import math
import os
import subprocess
import sys


def spanned(steps, span):
    adjacent = lambda a, b: abs(b["t_start"] - a["t_end"]) < 1e-6
    out = []
    for i, s in enumerate(steps):
        self = 2.0 if span == "centred" else 1.0
        w, t, g = self, self / s["frequency_hz"], self * s["strength_g"]
        for j in ([i - 1] if span != "step" else []) + ([i + 1] if span == "centred" else []):
            if 0 <= j < len(steps) and adjacent(*((steps[j], s) if j < i else (s, steps[j]))):
                w, t, g = w + 1, t + 1 / steps[j]["frequency_hz"], g + steps[j]["strength_g"]
        out.append((w / t, g / w))
    return out


def covered(step, truth):
    d = step["t_end"] - step["t_start"]
    length = inside = 0.0
    for t in truth:
        o = max(0.0, min(step["t_end"], t["t_end"]) - max(step["t_start"], t["t_start"]))
        length += t["length_cm"] * o / (t["t_end"] - t["t_start"])
        inside += o
    return length if inside >= 0.5 * d else float("nan")


def holding(t, truth):
    return next((x for x in truth if x["t_start"] <= t < x["t_end"]), None)


def sd(v):
    m = sum(v) / len(v)
    return (sum((x - m) ** 2 for x in v) / len(v)) ** 0.5


def corr(x, y):
    mx, my = sum(x) / len(x), sum(y) / len(y)
    return sum((a - mx) * (b - my) for a, b in zip(x, y)) / len(x) / sd(x) / sd(y)


def lowo_rmse(steps, span):
    se = n = 0
    for walk in sorted({s["walk"] for s in steps}):
        fit = [s for s in steps if s["walk"] != walk]
        u = [s[span][1] ** 0.25 for s in fit]
        y = [s["L"] for s in fit]
        mu, my = sum(u) / len(u), sum(y) / len(y)
        b1 = sum((a - mu) * (b - my) for a, b in zip(u, y)) / sum((a - mu) ** 2 for a in u)
        b0 = my - b1 * mu
        for s in steps:
            if s["walk"] == walk:
                se += (b0 + b1 * s[span][1] ** 0.25 - s["L"]) ** 2
                n += 1
    return (se / n) ** 0.5


def main(stepfis, dataset):
    people = collections.defaultdict(list)
    for side_path in sorted(glob.glob(os.path.join(dataset, "*.json"))):
        stem = side_path[:-5]
        truth = json.load(open(side_path))["true_steps"]
        steps = json.loads(subprocess.run([stepfis, "steps", stem, "--json"], capture_output=True, check=True, text=True).stdout)["steps"]
        feats = {span: spanned(steps, span) for span in ("step", "pair", "centred")}
        for i, s in enumerate(steps):
            length = covered(s, truth)
            if math.isnan(length):
                continue
            a, c = holding(s["t_start"], truth), holding(s["t_end"], truth)
            f_mid = 1 / ((c["t_start"] + c["t_end"]) / 2 - (a["t_start"] + a["t_end"]) / 2) if a and c and a is not c else float("nan")
            people[os.path.basename(stem).split("-")[0]].append(dict(walk=stem, L=length, f_mid=f_mid, **{k: v[i] for k, v in feats.items()}))
    print("person span     steps | sd ln(f/f_mid)  corr(f, f_mid) | corr(g^.25, L) | 2-term law LOWO RMSE cm")
    for person, steps in people.items():
        timed = [s for s in steps if not math.isnan(s["f_mid"])]
        for span in ("step", "pair", "centred"):
            print("%-6s %-8s %5d | %14.3f  %14.2f | %14.2f | %6.2f" % (
                person, span, len(steps), sd([math.log(s[span][0] / s["f_mid"]) for s in timed]),
                corr([s[span][0] for s in timed], [s["f_mid"] for s in timed]),
                corr([s[span][1] ** 0.25 for s in steps], [s["L"] for s in steps]), lowo_rmse(steps, span)))


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "build/bin/stepfis",
         sys.argv[2] if len(sys.argv) > 2 else "../shared/datasets/mobgap-lab")
