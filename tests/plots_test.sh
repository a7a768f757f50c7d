#!/usr/bin/env bash
# plots/plot_experiment.py draws every figure type, as PNG and PDF, from a committed runs.csv (ch. 6
# Set III, a scaling set: box plots, per-minute curves, the log-log fit against the predicted
# slope). usage: plots_test.sh SRC OUT. Exit 77 without matplotlib.
set -u
SRC="$1"; OUT="$2"
PY=/usr/bin/python3; [ -x "$PY" ] || PY=python3
"$PY" -c 'import matplotlib' 2> /dev/null || { echo "SKIP: no matplotlib for $PY (apt-get install python3-matplotlib)"; exit 77; }
rm -rf "$OUT"; mkdir -p "$OUT"
"$PY" "$SRC/plots/plot_experiment.py" "$OUT" --runs "$SRC/docs/results/ch6-set3-explosion-code-rules-runs.csv" || exit 1
fail=0
for f in boxplot per_minute loglog; do
  for ext in png pdf; do
    [ -s "$OUT/$f.$ext" ] || { echo "FAIL: no $f.$ext"; fail=1; }
  done
done
head -c 8 "$OUT/loglog.png" | od -An -c | grep -q "P   N   G" || { echo "FAIL: loglog.png is not a PNG"; fail=1; }
head -c 5 "$OUT/loglog.pdf" | grep -q "%PDF-" || { echo "FAIL: loglog.pdf is not a PDF"; fail=1; }
# An empty runs.csv is refused by name, not drawn.
printf 'experiment,cell,group,series,x,metric,collected_per_minute\n' > "$OUT/empty.csv"
msg=$("$PY" "$SRC/plots/plot_experiment.py" "$OUT" --runs "$OUT/empty.csv" 2>&1) && { echo "FAIL: an empty runs.csv was drawn"; fail=1; }
echo "$msg" | grep -q "has no runs" || { echo "FAIL: empty runs.csv: '$msg'"; fail=1; }
[ $fail -eq 0 ] && echo "ok   boxplot, per_minute, loglog as PNG and PDF"
exit $fail
