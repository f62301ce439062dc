#!/usr/bin/env bash
# env-loader of a machine in a multi-machine run (README "Several machines"): roslaunch runs
#   ROS_MASTER_URI=... scripts/remote_env.sh roslaunch --child ...
# on that machine over ssh. This sets up the workspace there (the same path as on the machine
# roslaunch runs on) and, unless ROS_IP or ROS_HOSTNAME is set, sets ROS_IP to this machine's
# address on the route to the master, so every node here advertises an address the others reach.
#   scripts/remote_env.sh COMMAND [ARGS...]
set -eo pipefail
if [[ "${1:-}" == "-h" || "${1:-}" == "--help" ]]; then  # usage: the comment above
  sed -n '2,/^set -eo pipefail/{/^#/{s/^# \{0,1\}//;p}}' "$0"
  exit 0
fi
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
export PATH="/usr/bin:$PATH"
DEVEL="${GLOCAL_DEVEL:-$ROOT/devel}"
if [[ ! -f "$DEVEL/setup.bash" ]]; then
  echo "remote_env: $DEVEL/setup.bash not found on $(hostname): build the workspace at the same path on every machine" >&2
  exit 2
fi
source "$DEVEL/setup.bash"
if [[ -z "${ROS_IP:-}" && -z "${ROS_HOSTNAME:-}" && -n "${ROS_MASTER_URI:-}" ]]; then
  master_host="${ROS_MASTER_URI#*://}"
  master_host="${master_host%%[:/]*}"
  master_ip="$(getent ahostsv4 "$master_host" | awk 'NR == 1 {print $1}' || true)"
  if [[ -n "$master_ip" ]]; then
    ROS_IP="$(ip -o -4 route get "$master_ip" 2>/dev/null | sed -n 's/.* src \([0-9.]*\).*/\1/p' || true)"
    if [[ -n "$ROS_IP" ]]; then
      export ROS_IP
    else
      unset ROS_IP
    fi
  fi
  if [[ -z "${ROS_IP:-}" ]]; then
    echo "remote_env: no route from $(hostname) to the master host '$master_host': set ROS_IP or ROS_HOSTNAME in the env_loader" >&2
  fi
fi
exec "$@"
