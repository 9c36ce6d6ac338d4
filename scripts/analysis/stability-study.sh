#!/bin/bash
# The demo subject's stability study (docs/tuning.md, "Ensemble" and "Stability"):
# 27 nearby runs, pull 4.8 ... 5.2 (step 0.05) x --min-width 0.0195 / 0.02 / 0.0205,
# each tuned on the design walks with --recommended and the given options (--no-cv),
# reported on the validation walks (Table 4, K = 67.554) and run through the PDR on
# both free walks.
#
#   scripts/analysis/stability-study.sh STEPFIS OUTDIR [extra tune options...]
#   e.g. scripts/analysis/stability-study.sh build/bin/stepfis /tmp/stab --ensemble 24
#
# Run from the repository's root. Writes OUTDIR/runs.tsv (pull, width, validation
# total %, worst per-trial mean error cm, free-course-1 %, free-course-2 %, tune s)
# and the models; prints the table, each free walk's range and spread (points),
# Table 4 met (total within 1.4 %, worst mean error <= 1.73 cm) and the mean time
# per tune. Runs one tuning at a time (nice 10).
set -euo pipefail
if [ $# -lt 2 ]; then
  echo "usage: $0 STEPFIS OUTDIR [extra tune options...]" >&2
  exit 2
fi
bin=$1
out=$2
shift 2
profile=subject_profiles/demo-subject.json
demo=recordings/demo-subject
[ -f "$profile" ] || { echo "$0: run from the repository's root ($profile not found)" >&2; exit 2; }
mkdir -p "$out"
runs=$out/runs.tsv
: > "$runs"

pdrError() {  # model recording -> distance error %
  "$bin" pdr "$2" --profile "$profile" --model "$1" 2>/dev/null | sed -n 's/^distance:.*, \(.*\) %)$/\1/p'
}

for p in 4.8 4.85 4.9 4.95 5.0 5.05 5.1 5.15 5.2; do
  for w in 0.0195 0.02 0.0205; do
    m=$out/model-$p-$w.json
    t0=$(date +%s.%N)
    if ! nice -n 10 "$bin" tune --profile "$profile" --trials "$demo"/design-* --recommended --pull "$p" \
        --min-width "$w" --no-cv --quiet "$@" --out "$m" > /dev/null 2> "$out/tune-$p-$w.err"; then
      echo "$0: tune failed at pull $p, width $w (see $out/tune-$p-$w.err)" >&2
      exit 1
    fi
    t1=$(date +%s.%N)
    rep=$("$bin" report --profile "$profile" --model "$m" --weinberg-k 67.554 "$demo"/validation-*.json 2> /dev/null)
    tot=$(echo "$rep" | grep "total distance error" | awk -F'|' '{print $3}' | tr -d ' %')
    worst=$(echo "$rep" | grep "max per-trial mean step error" | awk -F'|' '{print $3}' | awk '{print $1}')
    f1=$(pdrError "$m" "$demo/free-course-1.csv")
    f2=$(pdrError "$m" "$demo/free-course-2.csv")
    printf '%s\t%s\t%s\t%s\t%s\t%s\t%.2f\n' "$p" "$w" "$tot" "$worst" "$f1" "$f2" "$(echo "$t1 - $t0" | bc)" >> "$runs"
  done
done

printf 'pull\twidth\tvalid. total %%\tworst cm\tfree-1 %%\tfree-2 %%\ttune s\n'
cat "$runs"
awk -F'\t' '
  { n++; tot = $3 < 0 ? -$3 : $3
    if (n == 1 || $5 < a) a = $5; if (n == 1 || $5 > b) b = $5
    if (n == 1 || $6 < c) c = $6; if (n == 1 || $6 > d) d = $6
    if (tot <= 1.4 && $4 <= 1.73) met++; s += $7 }
  END { printf "free-course-1 %+.2f ... %+.2f %% (spread %.2f points); free-course-2 %+.2f ... %+.2f %% (spread %.2f points)\n", a, b, b - a, c, d, d - c
        printf "Table 4 met in %d / %d; mean tune time %.2f s\n", met, n, s / n }' "$runs"
