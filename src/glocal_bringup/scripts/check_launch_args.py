"""Refuse a launch argument the launch file does not declare (roslaunch itself ignores it, so a
misspelled `approch:=planner` would silently run the default). Names the argument and the
nearest declared one; exit 2. Only arguments a caller can set count: <arg> with a default or
with neither default nor value (required); an <arg value=...> is fixed by the file.

  check_launch_args.py LAUNCH_FILE NAME:=VALUE ...     check these (scripts/run.sh)
  check_launch_args.py LAUNCH_FILE --roslaunch-parent   check the arguments of the roslaunch that
      runs this (a <param command=...> of LAUNCH_FILE): only when LAUNCH_FILE is the file that
      roslaunch was asked for, not when another file (a rostest) includes it. Prints "ok".
"""
import difflib
import os
import sys
import xml.etree.ElementTree as ET

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import launch_stop  # noqa: E402


def settable(launch_file):
    names = []
    for arg in ET.parse(launch_file).getroot().iter("arg"):
        if "value" not in arg.attrib:
            names.append(arg.attrib["name"])
    return names


def unknown_args(declared, argv):
    """(name, nearest declared name or None) for every NAME:=VALUE of argv that is not declared;
    remappings and private parameters (names starting with _ or containing /) are roslaunch's."""
    out = []
    for token in argv:
        if ":=" not in token:
            continue
        name = token.split(":=", 1)[0]
        if name.startswith("_") or "/" in name or name in declared:
            continue
        near = difflib.get_close_matches(name, declared, n=1, cutoff=0.5)
        out.append((name, near[0] if near else None))
    return out


def roslaunch_args(launch_file, cmdline):
    """The NAME:=VALUE arguments of a roslaunch command line that names launch_file (by path, or
    as PACKAGE FILE), else None: launch_file was included by another file."""
    base = os.path.basename(launch_file)
    real = os.path.realpath(launch_file)
    for i, token in enumerate(cmdline):
        if token.endswith(".launch") or token.endswith(".test") or token.endswith(".xml"):
            named = os.path.realpath(token) == real or (
                not os.path.isfile(token) and token == base and i > 0 and not cmdline[i - 1].startswith("-"))
            if not named:
                return None
            return [t for t in cmdline[i + 1:] if ":=" in t]
    return None


def report(launch_file, declared, argv):
    bad = unknown_args(declared, argv)
    for name, near in bad:
        sys.stderr.write("%s: unknown argument '%s'%s; its arguments: %s\n" % (
            os.path.basename(launch_file), name, " (did you mean '%s'?)" % near if near else "",
            ", ".join(declared)))
    return 2 if bad else 0


def main(argv):
    if len(argv) < 2 or argv[1] in ("-h", "--help"):
        sys.stdout.write(__doc__)
        return 0 if len(argv) >= 2 else 2
    launch_file = argv[1]
    declared = settable(launch_file)
    if argv[2:] == ["--roslaunch-parent"]:
        with open("/proc/%d/cmdline" % os.getppid(), "rb") as f:
            cmdline = [t.decode(errors="replace") for t in f.read().split(b"\0") if t]
        args = roslaunch_args(launch_file, cmdline)
        code = report(launch_file, declared, args or [])
        if code == 0:
            print("ok")
        else:
            launch_stop.stop_roslaunch(os.path.basename(launch_file))
        return code
    return report(launch_file, declared, argv[2:])


if __name__ == "__main__":
    sys.exit(main(sys.argv))
