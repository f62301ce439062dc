"""The scratch workspace the mutation check builds and tests in: a copy of the files git knows,
configured once, rebuilt incrementally per mutant (ccache, when installed, serves the first build
from the main tree's objects: docs/testing.md)."""
import fcntl
import json
import os
import re
import shlex
import shutil
import subprocess


def run(cmd, cwd, env=None, timeout=None):
    return subprocess.run(cmd, cwd=cwd, env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                          timeout=timeout, stdin=subprocess.DEVNULL)


def ros_env():
    env = dict(os.environ)
    env["PATH"] = "/usr/bin:" + env.get("PATH", "")  # Debian's python3 sees the ROS modules
    return env


def copy(root, scratch):
    """Copies the files git knows (tracked, and untracked but not ignored) into `scratch`, symbolic
    links as links; a file whose content is unchanged keeps its time stamp, so make rebuilds only
    what differs."""
    out = run(["git", "ls-files", "-co", "--exclude-standard", "-z"], root).stdout
    for rel in filter(None, out.split("\0")):
        src = os.path.join(root, rel)
        if rel.startswith("results/"):
            continue
        dst = os.path.join(scratch, rel)
        if os.path.islink(src):  # glocal_bringup's launch/ and config/: a link, relative, as in git
            os.makedirs(os.path.dirname(dst), exist_ok=True)
            if not os.path.islink(dst) or os.readlink(dst) != os.readlink(src):
                if os.path.islink(dst) or os.path.isfile(dst):
                    os.remove(dst)
                elif os.path.isdir(dst):
                    shutil.rmtree(dst)
                os.symlink(os.readlink(src), dst)
            continue
        if not os.path.isfile(src):
            continue
        os.makedirs(os.path.dirname(dst), exist_ok=True)
        if os.path.exists(dst):
            with open(src, "rb") as a, open(dst, "rb") as b:
                if a.read() == b.read():
                    continue
        shutil.copyfile(src, dst)
        shutil.copymode(src, dst)


def configure(root, scratch, log):
    """Configures the scratch tree like scripts/setup.sh, sharing the main tree's compiler cache."""
    env = ros_env()
    cmd = ["cmake", "-S", scratch, "-B", os.path.join(scratch, "build"), "-DPYTHON_EXECUTABLE=/usr/bin/python3",
           "-DCATKIN_DEVEL_PREFIX=" + os.path.join(scratch, "devel"), "-DCMAKE_BUILD_TYPE=Release",
           "-DCATKIN_ENABLE_TESTING=ON", "-DGLOCAL_CCACHE_DIR=" + os.path.join(root, ".ccache"),
           "-DGLOCAL_CCACHE_BASEDIR=" + root]
    r = run(cmd, scratch, env)
    log.write(r.stdout)
    return r.returncode == 0, r.stdout


def build(scratch, jobs, log):
    """Builds every target and the test binaries; returns (ok, output)."""
    r = run(["cmake", "--build", os.path.join(scratch, "build"), "--target", "all", "tests", "--", "-j%d" % jobs],
            scratch, ros_env())
    log.write(r.stdout)
    return r.returncode == 0, r.stdout


def compile_errors(output):
    return [x.strip() for x in output.splitlines() if "error" in x] or ["build failed"]


def ctest(scratch, tests, timeout):
    """Runs the ctest entries matching any of `tests`, up to the first that fails (one failure kills a
    mutant); returns (names run, names failed, output)."""
    regex = "|".join(tests)  # CMake regexes allow few groups: plain alternatives
    cmd = "source devel/setup.bash >/dev/null && cd build && ctest --output-on-failure --stop-on-failure --timeout %d -R '%s'" % (
        timeout, regex.replace("'", ""))
    r = run(["bash", "-c", cmd], scratch, ros_env())
    ran = re.findall(r"Test\s+#\d+: (\S+) \.", r.stdout)
    failed = re.findall(r"^\s*\d+ - (\S+) \(", r.stdout, re.M)
    return ran, failed, r.stdout


def failed_cases(output):
    """The gtest cases that failed, where a killer is a gtest suite."""
    return list(dict.fromkeys(re.findall(r"^\[  FAILED  \] (\w+\.\w+) \(", output, re.M)))


def test_commands(build_dir):
    """{ctest name: [command words]} of a configured build tree (ctest --show-only=json-v1)."""
    r = run(["ctest", "--show-only=json-v1"], build_dir, ros_env())
    if r.returncode != 0:
        raise RuntimeError("ctest --show-only in %s failed: %s" % (build_dir, r.stdout[-500:]))
    doc = json.loads(r.stdout[r.stdout.index("{"):])
    return {t["name"]: t.get("command", []) for t in doc.get("tests", [])}


def files_of_test(root, command):
    """The repository files a ctest entry runs: the files its command names inside the repository
    (a .test file, a script, a launch file; catkin quotes a test's own command as one word), for a
    gtest binary devel/lib/PKG/*_test the folder src/PKG/test/ (its sources), and for a .test file
    the scripts it starts from this repository's test package and the files it includes. Paths
    are relative to `root`, folders end in '/'."""
    files = set()
    for word in command:
        for token in shlex.split(word):
            for part in token.split("="):
                m = re.search(r"/lib/(glocal_\w+)/[^/]*_test$", part)
                if m and os.path.isdir(os.path.join(root, "src", m.group(1), "test")):
                    files.add("src/%s/test/" % m.group(1))
                path = os.path.realpath(part) if os.path.isabs(part) else None
                rel = os.path.relpath(path, root) if path and path.startswith(root + os.sep) else None
                if rel and os.path.isfile(path) and not rel.startswith(("build", "devel")):  # not the build's own
                    files.add(rel)
                    if path.endswith(".test"):
                        files |= files_of_rostest(root, path)
    return files


def files_of_rostest(root, path):
    """What a .test file starts or includes: <test>/<node> types of the test package found in
    test/scripts/, and `$(dirname)/...` and `$(find PKG)/...` files (PKG a package under src/, or
    the test package itself), followed through symbolic links to the file they name."""
    with open(path) as f:
        text = f.read()
    real_root = os.path.realpath(root)
    files = set()
    for script in re.findall(r'type="([^"]+)"', text):
        candidate = os.path.join(root, "test", "scripts", script)
        if os.path.isfile(candidate):
            files.add(os.path.relpath(candidate, root))
    named = [os.path.join(os.path.dirname(path), f) for f in re.findall(r'"\$\(dirname\)/([^"]+)"', text)]
    for package, f in re.findall(r'"\$\(find ([\w-]+)\)/([^"]+)"', text):
        folder = os.path.join(root, "test") if package == "glocal_system_tests" else os.path.join(root, "src", package)
        named.append(os.path.join(folder, f))
    for included in named:
        candidate = os.path.realpath(included)
        if candidate.startswith(real_root + os.sep) and os.path.isfile(candidate):
            files.add(os.path.relpath(candidate, real_root))
    return files

def lock(scratch):
    """Holds the scratch tree for this process (a second check in the same tree would build over
    the first one's mutant); returns the open lock file, released when the process ends."""
    os.makedirs(scratch, exist_ok=True)
    handle = open(os.path.join(scratch, ".mutation.lock"), "w")
    try:
        fcntl.flock(handle, fcntl.LOCK_EX | fcntl.LOCK_NB)
    except OSError:
        raise SystemExit("mutation_check: another mutation check is using %s (name another --scratch)" % scratch)
    return handle
