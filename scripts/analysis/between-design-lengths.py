#!/usr/bin/env python3
"""Is the demo subject's free-walk error about free walking, or about the
surface between the design lengths?

    scripts/analysis/between-design-lengths.py [build/bin/stepfis] [--model M]

1. Tunes the demo subject with `--recommended --no-cv` on its 11 design walks
   (or takes --model M).
2. Simulates marker walks of the same subject and module (the recipe of
   scripts/make-demo-subject, seeds 501-503 and 701-718, into a temporary
   folder): at the free walks' own steady length and cadence (67.35 cm,
   1.78 Hz), and a sweep of lengths at 1.5 / 1.78 / 2.0 Hz.
3. Prints, per walk, the steady steps' mean frequency and strength, the mean
   true length they cover, the model's mean estimate and its error; the same
   for the two shipped free walks.
4. Fits simple laws of (f, g) by least squares on the design walks' steady
   steps and prints each law's distance error on the free walks: how far
   apart interpolations that all fit the same design walks land there.

python3 standard library only. Takes about a minute.
"""
import glob
import json
import math
import os
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
DEMO = os.path.join(ROOT, "recordings", "demo-subject")
PROFILE = os.path.join(ROOT, "subject_profiles", "demo-subject.json")
SUBJECT = ["--subject", "demo-subject", "--height-cm", "170", "--mass-kg", "65",
           "--module-errors", "paper", "--mounting", "-z,+y,+x"]


def run(args):
    return subprocess.run(args, check=True, capture_output=True, text=True).stdout


def covered_length(true_steps, t0, t1):
    """The true distance a detected step covers (as the tuner's targets)."""
    total = 0.0
    for t in true_steps:
        overlap = max(0.0, min(t1, t["t_end"]) - max(t0, t["t_start"]))
        total += t["length_cm"] * overlap / (t["t_end"] - t["t_start"])
    return total


def steady_steps(binary, model, stem):
    """(f, g, covered true length, estimate) of the steps but the first 2 and the last."""
    out = json.loads(run([binary, "steps", stem + ".csv", "--profile", PROFILE, "--model", model, "--json"]))
    with open(stem + ".json") as f:
        side = json.load(f)
    steps = out["steps"]
    rows = [(s["frequency_hz"], s["strength_g"], covered_length(side["true_steps"], s["t_start"], s["t_end"]),
             s["length_cm"]) for s in steps]
    return rows[2:-1], rows, side


def mean(xs):
    xs = list(xs)
    return sum(xs) / len(xs)


def walk_line(name, rows):
    f, g, true, est = (mean(r[k] for r in rows) for k in range(4))
    return f"{name:26s} {f:6.3f} {g:7.2f} {true:7.2f} {est:7.2f} {100 * (est / true - 1):+6.2f} %"


def simulate(binary, folder):
    walks = []
    for seed in (501, 502, 503):
        walks.append((f"67.35 cm 1.78 Hz s{seed}", "67.35", "1.78", seed, 50))
    seed = 700
    for f in ("1.5", "1.78", "2.0"):
        for length in ("30", "45", "60", "67.35", "75", "90"):
            seed += 1
            walks.append((f"{length} cm {f} Hz", length, f, seed, 40))
    stems = []
    for name, length, f, seed, n in walks:
        stem = os.path.join(folder, f"m-{length}-{f}-{seed}")
        run([binary, "simulate", "--kind", "marker", *SUBJECT, "--step-length-cm", length, "--cadence-hz", f,
             "--steps", str(n), "--seed", str(seed), "--out", stem])
        stems.append((name, stem))
    return stems


def least_squares(rows, y):
    """Normal equations, Gauss-Jordan with partial pivoting."""
    k = len(rows[0])
    a = [[sum(r[i] * r[j] for r in rows) for j in range(k)] + [sum(r[i] * t for r, t in zip(rows, y))]
         for i in range(k)]
    for i in range(k):
        p = max(range(i, k), key=lambda r: abs(a[r][i]))
        a[i], a[p] = a[p], a[i]
        for r in range(k):
            if r != i:
                m = a[r][i] / a[i][i]
                a[r] = [x - m * z for x, z in zip(a[r], a[i])]
    return [a[i][k] / a[i][i] for i in range(k)]


LAWS = {
    "b0 + b1 u (u = g^0.25)": lambda f, g: [1, g ** 0.25],
    "anchor family b0 + b1 u + b2 f + b3 f u": lambda f, g: [1, g ** 0.25, f, f * g ** 0.25],
    "bilinear in f and sqrt g": lambda f, g: [1, g ** 0.5, f, f * g ** 0.5],
    "bilinear in f and ln g": lambda f, g: [1, math.log(g), f, f * math.log(g)],
    "b0 + b1 sqrt(g / f) (pendulum)": lambda f, g: [1, math.sqrt(g / f)],
}


def law_table(binary, model):
    design = []
    for csv in sorted(glob.glob(os.path.join(DEMO, "design-*.csv"))):
        design += steady_steps(binary, model, csv[:-4])[0]
    free = [steady_steps(binary, model, os.path.join(DEMO, f"free-course-{k}")) for k in (1, 2)]
    print("\nLaws fitted on the design walks' steady steps, their free-walk distance error:")
    print(f"{'law':42s} {'design RMS':>10s} {'free-course-1':>14s} {'free-course-2':>14s}")
    x = [(r[0], r[1]) for r in design]
    y = [r[2] for r in design]
    fits = {name: (law, least_squares([law(f, g) for f, g in x], y)) for name, law in LAWS.items()}
    log_fit = least_squares([[1, math.log(g), math.log(f)] for f, g in x], [math.log(t) for t in y])
    fits["ln L = a + b ln g + c ln f"] = (None, log_fit)

    def predict(name, f, g):
        law, c = fits[name]
        if law is None:
            return math.exp(c[0] + c[1] * math.log(g) + c[2] * math.log(f))
        return sum(a * b for a, b in zip(law(f, g), c))

    for name in fits:
        rms = math.sqrt(mean((predict(name, f, g) - t) ** 2 for (f, g), t in zip(x, y)))
        errors = []
        for _, every, side in free:
            reference = side["reference_distance_m"] * 100
            errors.append(100 * (sum(predict(name, r[0], r[1]) for r in every) / reference - 1))
        print(f"{name:42s} {rms:8.2f} cm {errors[0]:+13.2f} % {errors[1]:+13.2f} %")
    for k, (_, every, side) in enumerate(free, 1):
        reference = side["reference_distance_m"] * 100
        print(f"{'the tuned fuzzy model':42s} {'':>10s} free-course-{k}: {100 * (sum(r[3] for r in every) / reference - 1):+.2f} %")


def main():
    args = [a for a in sys.argv[1:]]
    model = None
    if "--model" in args:
        i = args.index("--model")
        model = args[i + 1]
        del args[i:i + 2]
    binary = args[0] if args else os.path.join(ROOT, "build", "bin", "stepfis")
    with tempfile.TemporaryDirectory() as folder:
        if model is None:
            model = os.path.join(folder, "recommended.json")
            run([binary, "tune", "--profile", PROFILE, "--trials", *sorted(glob.glob(os.path.join(DEMO, "design-*.csv"))),
                 "--recommended", "--no-cv", "--quiet", "--out", model])
        print(f"{'walk (steady steps)':26s} {'f Hz':>6s} {'g':>7s} {'true':>7s} {'est.':>7s} {'error':>8s}")
        for k in (1, 2):
            print(walk_line(f"free-course-{k}", steady_steps(binary, model, os.path.join(DEMO, f"free-course-{k}"))[0]))
        for name, stem in simulate(binary, folder):
            print(walk_line(name, steady_steps(binary, model, stem)[0]))
        law_table(binary, model)


if __name__ == "__main__":
    main()
