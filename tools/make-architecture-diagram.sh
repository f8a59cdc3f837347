#!/usr/bin/env bash
# Renders docs/architecture.dot to docs/architecture.svg and docs/architecture.png with Graphviz.
# Run by hand after editing the .dot file (not by CI); commit the three files together.
# Needs `dot` (Debian: apt-get install -y graphviz).
set -euo pipefail
cd "$(dirname "$0")/.."
if ! command -v dot > /dev/null; then
  echo "make-architecture-diagram.sh: 'dot' not found; install graphviz (apt-get install -y graphviz)" >&2
  exit 2
fi
src=docs/architecture.dot
dot -Tsvg "$src" -o docs/architecture.svg
dot -Tpng -Gdpi=110 "$src" -o docs/architecture.png
echo "wrote docs/architecture.svg and docs/architecture.png from $src"
