#!/usr/bin/env bash
# The main job: plan the default mission (problem_3, 150 tasks, 10 agents) at the paper's
# settings and print the planner's summary. Extra arguments go to glocal_plan.
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$ROOT/scripts/setup.sh" >/dev/null
exec "$ROOT/devel/lib/glocal_planner/glocal_plan" "$ROOT/config/missions/problem_3.yaml" \
  -o "${PLAN_OUT:-/tmp/glocal_plan_problem_3.yaml}" "$@"
