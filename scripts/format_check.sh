#!/usr/bin/env bash
# clang-format on the C++ lines changed since BASE (default: the commit of the last full mutation
# check, test/mutants/full_check.yaml), by .clang-format: prints the changes it would make and exits
# 1 when there are any. Lines nobody touched are left alone (no reformatting of the whole tree).
#   scripts/format_check.sh [BASE]     e.g. HEAD~3
#   scripts/format_check.sh --fix [BASE]   format those lines in place instead
set -euo pipefail
if [[ "${1:-}" == "-h" || "${1:-}" == "--help" ]]; then  # usage: the comment above
  sed -n '2,/^set -euo pipefail/{/^#/{s/^# \{0,1\}//;p}}' "$0"
  exit 0
fi
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$ROOT"
FIX=0
if [[ "${1:-}" == "--fix" ]]; then FIX=1; shift; fi
BASE="${1:-$(sed -n 's/^commit: *//p' test/mutants/full_check.yaml)}"
if ! git rev-parse --verify -q "$BASE^{commit}" >/dev/null; then
  echo "format_check: base '$BASE' is not a commit of this clone" >&2
  exit 2
fi
command -v git-clang-format >/dev/null || { echo "format_check: git-clang-format not found (scripts/setup.sh installs clang-format)" >&2; exit 2; }
if ((FIX)); then
  git clang-format --force --extensions cpp,h "$BASE" -- src || true
  exit 0
fi
out="$(git clang-format --diff --extensions cpp,h "$BASE" -- src || true)"
if [[ -z "$out" || "$out" == "no modified files to format" || "$out" == *"did not modify any files"* ]]; then
  echo "format_check: the C++ lines changed since ${BASE:0:12} follow .clang-format"
  exit 0
fi
echo "$out"
echo "format_check: the lines above changed since ${BASE:0:12} do not follow .clang-format (scripts/format_check.sh --fix)" >&2
exit 1
