#!/usr/bin/env bash
# Writes the study's mission set (benchmarks/missions/README.md): 10 missions per size, the
# paper's kind (10 agents, 4 capabilities, every capability on enough agents to survive 3
# failures, a 1000 m square). problem_<n>.yaml, generated with seed n. The paper's three missions
# are three of them: problem_1, problem_2, problem_3 (links to config/missions/, which hold the
# same generator's output for seeds 1, 2, 3).
#   benchmarks/missions/generate.sh [OUT_DIR]   (default: this folder)
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
out="${1:-$here}"
generate="${GLOCAL_GENERATE:-$here/../../devel/lib/glocal_core/glocal_generate}"
mkdir -p "$out"
# size: first instance number of the generated ones, how many
while read -r tasks first count; do
  for ((n = first; n < first + count; ++n)); do
    "$generate" --name "problem_$n" --tasks "$tasks" --agents 10 --capabilities 4 --failure-margin 3 \
      --seed "$n" -o "$out/problem_$n.yaml" >/dev/null
  done
done <<'SIZES'
50 101 9
100 201 9
150 301 9
300 401 10
1000 501 10
SIZES
