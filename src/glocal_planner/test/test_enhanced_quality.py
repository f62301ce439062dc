#!/usr/bin/env python3
"""Regression check of enhanced mode's quality (docs/planner.md, "Planner benchmark"): six
min-max mTSP instances of benchmarks/mtsp/ planned with a fixed budget of iterations and no time
limit, so each run is deterministic and its makespan can be compared with the one recorded in
enhanced_quality.yaml. A makespan above its record (beyond float noise) fails: the search got
worse. One below it passes and says so: after an intended improvement, rewrite the record with
--record. Takes about 4 s; not a timed test (the budget is iterations, not seconds).

usage: test_enhanced_quality.py PATH/TO/glocal_plan MTSP_DIR CONFIG_DIR [--record]
"""
import os
import subprocess
import sys
import tempfile

import yaml

HERE = os.path.dirname(os.path.abspath(__file__))
RECORD = os.path.join(HERE, "enhanced_quality.yaml")


def makespan(plan, mtsp_dir, config_dir, case, out):
    cmd = [plan, os.path.join(mtsp_dir, case["instance"] + ".tsp"), "--agents", str(case["m"]), "--mode", "enhanced",
           "--time-limit", "0", "--generations", str(case["generations"]), "--seed", str(case["seed"]),
           "--config", os.path.join(config_dir, "planner.yaml"), "-o", out]
    r = subprocess.run(cmd, capture_output=True, text=True)
    if r.returncode != 0:
        sys.exit("glocal_plan failed: %s\n%s" % (" ".join(cmd), r.stderr))
    with open(out) as f:
        return float(yaml.safe_load(f)["makespan"])


def main():
    args = [a for a in sys.argv[1:] if a != "--record"]
    if len(args) != 3:
        sys.exit(__doc__)
    plan, mtsp_dir, config_dir = args
    with open(RECORD) as f:
        record = yaml.safe_load(f)
    worse = []
    with tempfile.TemporaryDirectory() as tmp:
        for case in record["cases"]:
            got = makespan(plan, mtsp_dir, config_dir, case, os.path.join(tmp, "plan.yaml"))
            want = float(case["makespan"])
            gap = 100.0 * (got - case["best_known"]) / case["best_known"]
            verdict = "worse" if got > want * (1 + 1e-12) else ("better" if got < want * (1 - 1e-12) else "same")
            print("%s m=%d: %.6f (recorded %.6f, %s), %.2f %% above the best-known" % (
                case["instance"], case["m"], got, want, verdict, gap), flush=True)
            if verdict == "worse":
                worse.append(case["instance"])
            case["makespan"] = got
    if "--record" in sys.argv:
        header = record_header()
        with open(RECORD, "w") as f:
            f.write(header + "cases:\n")
            for case in record["cases"]:
                f.write("- {instance: %s, m: %d, generations: %d, seed: %d, best_known: %s, makespan: %r}\n" % (
                    case["instance"], case["m"], case["generations"], case["seed"], case["best_known"], case["makespan"]))
        print("recorded", RECORD)
        return
    if worse:
        sys.exit("enhanced mode got worse on %s (see above)" % ", ".join(worse))


def record_header():
    with open(RECORD) as f:
        return "".join(line for line in f if line.startswith("#"))


if __name__ == "__main__":
    main()
