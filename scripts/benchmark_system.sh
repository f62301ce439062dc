#!/usr/bin/env bash
# System speed benchmark (not a test): launch-to-exit wall time of the 150-task, 3-failure
# mission through roslaunch (master start-up included), for both approaches, one run at a time.
#   scripts/benchmark_system.sh [RUNS]    (default 5)
set -euo pipefail
if [[ "${1:-}" == "-h" || "${1:-}" == "--help" ]]; then  # usage: the comment above
  sed -n '2,/^set -euo pipefail/{/^#/{s/^# \{0,1\}//;p}}' "$0"
  exit 0
fi
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
RUNS="${1:-5}"
OUT="$(mktemp -d /tmp/glocal_speed.XXXXXX)"
/usr/bin/python3 "$ROOT/scripts/benchmark.py" --instances 3 --failures 3 --approaches glocal,planner \
  --runs "$RUNS" --jobs 1 --out "$OUT" --no-analysis >/dev/null
/usr/bin/python3 - "$OUT/runs.csv" <<'PY'
import csv, statistics, sys
rows = list(csv.DictReader(open(sys.argv[1])))
print("| approach | runs | ok | median wall [s] | max wall [s] | median makespan [ticks] |")
print("|---|---|---|---|---|---|")
for ap in ("glocal", "planner"):
    r = [x for x in rows if x["approach"] == ap]
    ok = [x for x in r if x["status"] == "ok"]
    walls = [float(x["wall_time_s"]) for x in r]
    spans = [int(x["makespan_ticks"]) for x in ok]
    print("| %s | %d | %d | %.2f | %.2f | %s |" % (ap, len(r), len(ok), statistics.median(walls), max(walls),
                                                   statistics.median(spans) if spans else "-"))
PY
echo "(runs in $OUT/runs.csv)"
