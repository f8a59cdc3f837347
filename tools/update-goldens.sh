#!/usr/bin/env bash
# Regenerates the golden plans of tests/golden/ with the fxgraph CLI. This is the only way
# goldens change; tests only read them. Review `git diff tests/golden` before committing.
#
#   tools/update-goldens.sh [path/to/fxgraph]        (default: $FXGRAPH, else build*/tools/fxgraph)
#
# For every NAME.graph.json it runs `fxgraph plan NAME.graph.json --json` from the repository root:
#   - exit 0: stdout becomes NAME.plan.json (and NAME.err is removed);
#   - exit 1: stderr becomes NAME.err, the exact expected error lines (and NAME.plan.json is removed).
# Scenarios named error_* must fail and all others must compile; anything else (a usage error, a
# crash, an error scenario that compiles) stops the script without touching that scenario's goldens.
# Where NAME.descriptor.plan.json exists, it is regenerated with `--alias descriptor` (create an
# empty one to add a scenario's descriptor-aliasing plan beside its default one).
# Goldens whose graph file is gone are deleted. Chains under tests/golden/chains/ give their plans
# the same way (NAME.chain.json -> NAME.plan.json).
set -euo pipefail
cd "$(dirname "$0")/.."

fxgraph=${1:-${FXGRAPH:-}}
if [[ -z "$fxgraph" ]]; then
  for candidate in build/tools/fxgraph build*/tools/fxgraph; do
    if [[ -x "$candidate" ]]; then fxgraph=$candidate; break; fi
  done
fi
if [[ -z "$fxgraph" || ! -x "$fxgraph" ]]; then
  echo "update-goldens: no fxgraph binary; build the 'fxgraph' target or pass its path" >&2
  exit 2
fi

dir=tests/golden
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
changed=0 count=0
for graph in "$dir"/*.graph.json; do
  name=$(basename "$graph" .graph.json)
  count=$((count + 1))
  set +e
  "$fxgraph" plan "$graph" --json >"$tmp/out" 2>"$tmp/err"
  rc=$?
  set -e
  case "$rc:$name" in
    0:error_*) echo "update-goldens: $name is an error scenario but compiled" >&2; exit 1 ;;
    0:*) new=$dir/$name.plan.json old=$dir/$name.err; cp "$tmp/out" "$tmp/new" ;;
    1:error_*) new=$dir/$name.err old=$dir/$name.plan.json; cp "$tmp/err" "$tmp/new" ;;
    1:*) echo "update-goldens: $name failed to compile:" >&2; cat "$tmp/err" >&2; exit 1 ;;
    *) echo "update-goldens: fxgraph exited $rc on $name:" >&2; cat "$tmp/err" >&2; exit 1 ;;
  esac
  if ! cmp -s "$tmp/new" "$new" 2>/dev/null; then
    cp "$tmp/new" "$new"
    echo "updated $new"
    changed=$((changed + 1))
  fi
  if [[ -e "$old" ]]; then rm "$old"; echo "removed $old"; changed=$((changed + 1)); fi
  descriptor=$dir/$name.descriptor.plan.json
  if [[ -e "$descriptor" ]]; then
    case "$name" in error_*) echo "update-goldens: $name is an error scenario with $descriptor" >&2; exit 1 ;; esac
    "$fxgraph" plan "$graph" --json --alias descriptor >"$tmp/new"
    if ! cmp -s "$tmp/new" "$descriptor"; then
      cp "$tmp/new" "$descriptor"
      echo "updated $descriptor"
      changed=$((changed + 1))
    fi
  fi
done

# Chains: tests/golden/chains/NAME.chain.json gives NAME.plan.json, the plan of the chain as
# expanded with the effects of effects/ (tests/effect/test_chain_levels.cpp reads it).
for chain in "$dir"/chains/*.chain.json; do
  [[ -e "$chain" ]] || continue
  count=$((count + 1))
  new=${chain%.chain.json}.plan.json
  "$fxgraph" plan "$chain" --json >"$tmp/new"
  if ! cmp -s "$tmp/new" "$new" 2>/dev/null; then
    cp "$tmp/new" "$new"
    echo "updated $new"
    changed=$((changed + 1))
  fi
done

for golden in "$dir"/*.plan.json "$dir"/*.err; do
  [[ -e "$golden" ]] || continue
  base=${golden%.plan.json}
  base=${base%.descriptor}
  base=${base%.err}
  if [[ ! -e "$base.graph.json" ]]; then rm "$golden"; echo "removed $golden (no graph)"; changed=$((changed + 1)); fi
done
echo "update-goldens: $count scenarios, $changed files changed"
