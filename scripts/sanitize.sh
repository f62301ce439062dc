#!/usr/bin/env bash
# Build the workspace with sanitizers into a tree of its own and run the sanitizer suite
# (docs/testing.md, "Sanitizers"): every gtest, and rostests and fault cases that drive every node.
#
#   scripts/sanitize.sh                     ASan + UBSan (build-asan/, devel-asan/)
#   scripts/sanitize.sh thread              TSan         (build-tsan/, devel-tsan/)
#   scripts/sanitize.sh thread -R locks     ... only the ctest entries matching "locks"
#
# A finding anywhere — a test binary, or a node that a rostest or a fault case started (an agent
# node may die of it without failing its mission: agents are not required) — is written to
# the run's report folder, and any report fails the suite: exit 1, the reports printed.
set -euo pipefail
if [[ "${1:-}" == "-h" || "${1:-}" == "--help" ]]; then  # usage: the comment above
  sed -n '2,/^set -euo pipefail/{/^#/{s/^# \{0,1\}//;p}}' "$0"
  exit 0
fi
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
KIND="${1:-address,undefined}"
shift || true
case "$KIND" in
  address,undefined|undefined,address|address|undefined) TAG=asan ;;
  thread) TAG=tsan ;;
  *) echo "sanitize.sh: '$KIND': must be address,undefined or thread" >&2; exit 2 ;;
esac
BUILD="$ROOT/build-$TAG"
DEVEL="$ROOT/devel-$TAG"
REPORTS="$BUILD/sanitizer-reports"
export PATH="/usr/bin:$PATH"
JOBS="${JOBS:-$(nproc)}"

"$ROOT/scripts/setup.sh" > /dev/null  # the Debian packages (and the main build, used by tools)
# -O1 (and -g1, CMakeLists.txt): the sanitizer trees compile from an empty cache on every clone, and
# at -O2 -g one agent node file alone took 63 s under ASan (27 s at -O1 -g1); reports keep file:line.
# Unity builds (8 files of a target per compilation) parse the ROS and gtest headers once per batch:
# the ASan+UBSan targets below built in 288 s instead of 357 s here (both without ccache). Names
# local to a file should therefore differ from those of the other files of its target
# (docs/testing.md, "Sanitizers").
cmake -S "$ROOT" -B "$BUILD" -DPYTHON_EXECUTABLE=/usr/bin/python3 -DCATKIN_DEVEL_PREFIX="$DEVEL" \
  -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -DNDEBUG" -DCATKIN_ENABLE_TESTING=ON \
  -DCMAKE_UNITY_BUILD=ON -DCMAKE_UNITY_BUILD_BATCH_SIZE=8 -DGLOCAL_SANITIZE="$KIND" > "$BUILD.cmake.log" 2>&1 ||
  { cat "$BUILD.cmake.log"; exit 1; }
# The default selection runs the test binaries and the nodes and the pre-launch check that its
# rostests and fault cases start (glocal_sim: the fault cases' loss-free reference); the other
# command-line tools and the viz node are built only when extra arguments choose the tests.
NODES=(agent_node clock_node environment_node mission_end_node relay_node planner_node glocal_check glocal_sim)
TARGETS=(tests "${NODES[@]}")
# TSan looks for races between threads: the planner's gtest starts none (its GA and enhanced
# search run in the calling thread), so the TSan tree neither builds nor runs it.
NO_THREADS=glocal_planner_test
if [[ $TAG == tsan ]]; then
  help=$(cmake --build "$BUILD" --target help)  # outside the process substitution: set -e sees it fail
  mapfile -t TARGETS < <(sed -n 's/^\.\.\. \(glocal_[a-z_]*_test\)$/\1/p' <<<"$help" | grep -vx "$NO_THREADS")
  (( ${#TARGETS[@]} )) || { echo "sanitize.sh: no glocal_*_test target in $BUILD's target list" >&2; exit 1; }
  TARGETS+=("${NODES[@]}")
fi
(( $# )) && TARGETS=(all tests)
cmake --build "$BUILD" --target "${TARGETS[@]}" -- -j"$JOBS"

rm -rf "$REPORTS"
mkdir -p "$REPORTS"
COMMON="log_path=$REPORTS/report:print_stacktrace=1:halt_on_error=1"
# Leak checking stays off: roscpp keeps process-lifetime singletons that LSan would list.
export ASAN_OPTIONS="$COMMON:detect_leaks=0:abort_on_error=1"
export UBSAN_OPTIONS="$COMMON"
export TSAN_OPTIONS="$COMMON:second_deadlock_stack=1:suppressions=$ROOT/test/sanitizers/tsan.supp"
export GLOCAL_DEVEL="$DEVEL"  # the fault cases' launcher starts this build's nodes
set +u
source "$DEVEL/setup.bash"
set -u

# The default selection: every gtest (and the rostest gtests of the threaded shared timers and
# the world follower); rostests whose nodes run the protocol end to end (both
# approaches, a local repair, a mission with precedence and depots, approach agents with partial
# failures, adaptive with mixed ones,
# locks, the barrier); real faults (crash, hang, negotiator and
# planner killed). Extra arguments replace it (ctest's -R/-E/-I).
SELECTION=(-R "gtest|rostest_test_shared_timers|rostest_test_world_follower|rostest_test_params|mission_failures__approach_glocal__failures_2|mission_failures__approach_planner__failures_1|local_repair|precedence__approach_glocal__failures_2|research__approach_(agents__failure_kind_partial|adaptive)|rostest_locks|clock_barrier|glocal_fault_(agent_crash_mid_route_glocal|agent_hang_planner|negotiator_crash_mid_negotiation|planner_crash_during_replan)")
[[ $TAG == tsan ]] && SELECTION+=(-E "gtest_${NO_THREADS}\$")
(( $# )) && SELECTION=("$@")
status=0
# One entry at a time: under a sanitizer's slowdown two at a time starved nodes (an agent never
# got its latched plan within the fault case's 20 s; a negotiation failed in a research run).
(cd "$BUILD" && ctest --output-on-failure "${SELECTION[@]}") || status=$?
if compgen -G "$REPORTS/report*" > /dev/null; then
  echo "sanitize.sh ($KIND): findings:"
  for f in "$REPORTS"/report*; do echo "== $f"; head -60 "$f"; done
  exit 1
fi
echo "sanitize.sh ($KIND): no findings"
exit "$status"
