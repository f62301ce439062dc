#!/usr/bin/env bash
# Run every test of the workspace: installs/builds via setup.sh, builds the test binaries, then
# runs gtest, CLI and rostest suites through ctest (one summary line at the end).
#   scripts/test.sh [CTEST ARGS...]   e.g. -R glocal_viz; entries run JOBS (default: the cores) at a time
set -euo pipefail
if [[ "${1:-}" == "-h" || "${1:-}" == "--help" ]]; then  # usage: the comment above
  sed -n '2,/^set -euo pipefail/{/^#/{s/^# \{0,1\}//;p}}' "$0"
  exit 0
fi
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$ROOT/scripts/setup.sh"
export PATH="/usr/bin:$PATH"
cmake --build "$ROOT/build" --target tests -- -j"${JOBS:-$(nproc)}"
# rostest needs the workspace environment (package paths, message modules).
set +u
source "$ROOT/devel/setup.bash"
set -u
cd "$ROOT/build"
# Two entries at a time on a 2-core machine (JOBS): every test runs its own ROS master on a free
# port and writes only its own temporary files, so entries do not meet.
ctest --output-on-failure -j"${JOBS:-$(nproc)}" "$@"
