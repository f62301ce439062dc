#!/usr/bin/env bash
# The main job: run the default 10-agent GLocal mission (problem_3, 150 tasks, 3 failures,
# seed 1) through roslaunch on a private ROS master and print the result file.
# Extra name:=value arguments go to launch/benchmark.launch.
#   scripts/run.sh [name:=value ...]   e.g. approach:=planner failures:=2, or rviz:=true rate:=20
set -euo pipefail
if [[ "${1:-}" == "-h" || "${1:-}" == "--help" ]]; then  # usage: the comment above
  sed -n '2,/^set -euo pipefail/{/^#/{s/^# \{0,1\}//;p}}' "$0"
  exit 0
fi
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
# A misspelled argument is refused before anything is built or started.
/usr/bin/python3 "$ROOT/src/glocal_bringup/scripts/check_launch_args.py" "$ROOT/launch/benchmark.launch" "$@" || exit 2
"$ROOT/scripts/setup.sh" >/dev/null
export PATH="/usr/bin:$PATH"
set +u
source "$ROOT/devel/setup.bash"
set -u
RESULT="${RESULT:-/tmp/glocal_result_$$.yaml}"
LOGFILE="${LOG:-/tmp/glocal_run_$$.log}"
PORT="$(/usr/bin/python3 -c 'import socket; s=socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')"
export ROS_MASTER_URI="http://127.0.0.1:$PORT"
# Every process of the run inherits this id; whatever outlives roslaunch (its master and nodes,
# if roslaunch itself dies) is killed on exit (scripts/launch_util.py).
export GLOCAL_RUN_ID="run_sh_$$_$RANDOM$RANDOM"
cleanup() {
  /usr/bin/python3 -c 'import sys; sys.path.insert(0, sys.argv[1]); import launch_util; launch_util.kill_run(sys.argv[2])' \
    "$ROOT/scripts" "$GLOCAL_RUN_ID" || true
}
trap cleanup EXIT
roslaunch -p "$PORT" glocal_bringup benchmark.launch mission:=problem_3 approach:=glocal failures:=3 seed:=1 \
  result:="$RESULT" "$@" > "$LOGFILE" 2>&1 || {
  echo "run.sh: roslaunch failed; log: $LOGFILE" >&2
  # The pre-launch check's own line names the file, field and value; roslaunch's RLException
  # that follows it only repeats the command, so it is shown only when there is no such line.
  grep -h "glocal_check:" "$LOGFILE" >&2 || grep -hE "FATAL|RLException" "$LOGFILE" | cut -c1-300 >&2 || true
  exit 1
}
if [[ ! -s "$RESULT" ]]; then
  echo "run.sh: the mission did not finish (no result file); log: $LOGFILE" >&2
  grep -E "FATAL|ERROR" "$LOGFILE" | head -5 >&2 || true
  exit 1
fi
grep -h "mission .* \(complete\|ended early\)" "$LOGFILE" | sed 's/.*environment: //; s/\x1b\[[0-9;]*m//g'
echo "--- $RESULT"
sed -n '/^completions:/q;p' "$RESULT"
# A result file that says the mission ended early (stalled, aborted, shut down) is a failed run,
# whatever roslaunch's own exit code (0 when a required node died).
if grep -q "^aborted:" "$RESULT"; then
  echo "run.sh: the mission did not complete: $(sed -n 's/^aborted: //p' "$RESULT")" >&2
  exit 1
fi
