#!/usr/bin/env bash
# env-loader of a machine in a multi-machine run (docs/scale.md, "Several machines": roslaunch runs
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
# The workspace this file belongs to: installed, it is <prefix>/share/glocal_bringup/scripts/
# (<prefix>/setup.bash); in the source tree, src/glocal_bringup/scripts/ (the devel space devel/).
HERE="$(dirname "$(readlink -f "${BASH_SOURCE[0]}")")"
export PATH="/usr/bin:$PATH"
if [[ -n "${GLOCAL_DEVEL:-}" ]]; then
  SETUP="$GLOCAL_DEVEL/setup.bash"
elif [[ -f "$HERE/../../../setup.bash" && -d "$HERE/../../../share/glocal_bringup" ]]; then
  SETUP="$(cd "$HERE/../../.." && pwd)/setup.bash"
else
  SETUP="$(cd "$HERE/../../.." && pwd)/devel/setup.bash"
fi
if [[ ! -f "$SETUP" ]]; then
  echo "remote_env: $SETUP not found on $(hostname): build the workspace at the same path on every machine" >&2
  exit 2
fi
source "$SETUP"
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
