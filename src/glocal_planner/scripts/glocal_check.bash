# Run as `bash glocal_check.bash ARGS...` (a plain file, not executable: catkin_lint would want it in bin/).
# `rosrun glocal_planner glocal_check ARGS...` without rosrun's cost: rosrun asks catkin_find and
# rospack (three Python start-ups, 0.3 s) where the binary is; a launch file calls this at every
# launch (launch/benchmark.launch). The same look-up: the first lib/glocal_planner/glocal_check
# of the workspaces on CMAKE_PREFIX_PATH (devel or install space), else rosrun's own answer.
set -euo pipefail
IFS=: read -r -a prefixes <<< "${CMAKE_PREFIX_PATH:-}"
for prefix in "${prefixes[@]}"; do
  if [[ -n "$prefix" && -x "$prefix/lib/glocal_planner/glocal_check" ]]; then
    exec "$prefix/lib/glocal_planner/glocal_check" "$@"
  fi
done
exec rosrun glocal_planner glocal_check "$@"
