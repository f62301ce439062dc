#!/usr/bin/env bash
# Run every test of the workspace: installs/builds via setup.sh, builds the test binaries, then
# runs gtest, CLI and rostest suites through ctest (one summary line at the end).
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$ROOT/scripts/setup.sh"
export PATH="/usr/bin:$PATH"
cmake --build "$ROOT/build" --target tests -- -j"${JOBS:-$(nproc)}"
# rostest needs the workspace environment (package paths, message modules).
set +u
source "$ROOT/devel/setup.bash"
set -u
cd "$ROOT/build"
ctest --output-on-failure "$@"
