#!/usr/bin/env bash
# Build the manual (docs/, Markdown through Sphinx + MyST) into build/docs/html, warnings as errors:
# a broken link between pages, a missing heading or image fails the build.
#   scripts/build_docs.sh [OUT_DIR]
set -euo pipefail
if [[ "${1:-}" == "-h" || "${1:-}" == "--help" ]]; then  # usage: the comment above
  sed -n '2,/^set -euo pipefail/{/^#/{s/^# \{0,1\}//;p}}' "$0"
  exit 0
fi
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
OUT="${1:-$ROOT/build/docs/html}"
/usr/bin/python3 -m sphinx -W --keep-going -n -q -b html -d "$OUT/../doctrees" "$ROOT/docs" "$OUT"
echo "docs: $OUT/index.html"
