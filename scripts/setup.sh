#!/usr/bin/env bash
# Install the Debian packages GLocal needs (only those missing) and build the catkin workspace
# into build/ and devel/. Idempotent: a second run with nothing changed installs nothing and
# only lets cmake/make confirm the build is up to date.
#
#   scripts/setup.sh            install + build
#   SKIP_INSTALL=1 scripts/setup.sh   build only
set -euo pipefail
if [[ "${1:-}" == "-h" || "${1:-}" == "--help" ]]; then  # usage: the comment above
  sed -n '2,/^set -euo pipefail/{/^#/{s/^# \{0,1\}//;p}}' "$0"
  exit 0
fi

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"

PACKAGES=(
  build-essential cmake pkg-config ccache clang-format
  ros-core-dev python3-rospy python3-rostest python3-roslaunch python3-rosbag
  python3-rostopic python3-rosnode python3-rosservice python3-rosparam python3-rosmsg
  rosbash catkin-lint ros-std-msgs libstd-msgs-dev ros-rosgraph-msgs libros-rosgraph-msgs-dev python3-rosgraph-msgs python3-std-msgs
  libeigen3-dev libboost-dev libboost-thread-dev libboost-system-dev libboost-filesystem-dev
  libboost-program-options-dev libgtest-dev libyaml-cpp-dev libbenchmark-dev
  python3-yaml python3-scipy python3-matplotlib python3-numpy python3-tqdm python3-sphinx python3-myst-parser
  libvisualization-msgs-dev ros-visualization-msgs python3-visualization-msgs libgeometry-msgs-dev python3-geometry-msgs
  rviz xvfb libgl1-mesa-dri python3-pil
  libnav-msgs-dev ros-nav-msgs python3-nav-msgs libtf2-ros-dev python3-tf2-ros libtf2-geometry-msgs-dev
  libactionlib-dev python3-actionlib libmove-base-msgs-dev python3-move-base-msgs
  libnodeletlib-dev libnodeletlib-tools
  openssh-server openssh-client python3-paramiko iproute2
)

# Debian's ROS Python modules live under /usr/bin/python3; a pyenv python3 on PATH cannot see them.
export PATH="/usr/bin:$PATH"
JOBS="${JOBS:-$(nproc)}"
CONFIGURE=(-DPYTHON_EXECUTABLE=/usr/bin/python3 -DCATKIN_DEVEL_PREFIX="$ROOT/devel"
           -DCMAKE_BUILD_TYPE="${CMAKE_BUILD_TYPE:-Release}" -DCATKIN_ENABLE_TESTING=ON)

# Nothing to do (the usual case for scripts/run.sh): the stamp of the last successful set-up names
# the package list and the configure options, and no file of the sources, the package database
# or the build's cache changed since. `find -newer` sees an edited, added or removed file (a
# removal changes its folder). Delete build/.setup_stamp to force a full pass.
STAMP="$ROOT/build/.setup_stamp"
KEY="$(printf '%s\n' "${PACKAGES[@]}" "${CONFIGURE[@]}" "SKIP_INSTALL=${SKIP_INSTALL:-0}" | sha1sum | cut -d' ' -f1)"
if [[ -f "$STAMP" && "$(cat "$STAMP")" == "$KEY" && -f "$ROOT/devel/setup.bash" && ! /var/lib/dpkg/status -nt "$STAMP" \
      && ! "$ROOT/build/CMakeCache.txt" -nt "$STAMP" ]] \
   && [[ -z "$(find "$ROOT/CMakeLists.txt" "$ROOT/src" "$ROOT/test" "$ROOT/launch" "$ROOT/config" -newer "$STAMP" \
                 -not -path "$ROOT/test/mutants/*" -print -quit)" ]]; then
  echo "setup: up to date. Run: source $ROOT/devel/setup.bash"
  exit 0
fi

if [[ "${SKIP_INSTALL:-0}" != "1" ]]; then
  # One query for the whole list: a package not installed has no "install ok installed" line.
  installed="$(dpkg-query -W -f='${Package} ${Status}\n' "${PACKAGES[@]}" 2>/dev/null || true)"
  missing=()
  for p in "${PACKAGES[@]}"; do
    grep -qx "$p install ok installed" <<< "$installed" || missing+=("$p")
  done
  if ((${#missing[@]})); then
    echo "setup: installing ${#missing[@]} missing Debian packages: ${missing[*]}"
    SUDO=""
    [[ "$(id -u)" == "0" ]] || SUDO="sudo"
    export DEBIAN_FRONTEND=noninteractive
    $SUDO apt-get update -q
    $SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"
  else
    echo "setup: all Debian packages present"
  fi
fi

rm -f "$STAMP"
STARTED="$(date +%s)"  # the stamp's time: a file edited while this builds is seen by the next run
cmake -S "$ROOT" -B "$ROOT/build" "${CONFIGURE[@]}" > "$ROOT/build.cmake.log" 2>&1 || { cat "$ROOT/build.cmake.log"; exit 1; }
cmake --build "$ROOT/build" -- -j"$JOBS"
echo "$KEY" > "$STAMP"
touch -d "@$STARTED" "$STAMP"
echo "setup: built. Run: source $ROOT/devel/setup.bash"
