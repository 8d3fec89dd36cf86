#!/usr/bin/env bash
# ilosa gp-train: the JSON contract (keys other tools parse) and the exit codes of bad input.
set -euo pipefail
ilosa="$1"
cd "$(dirname "$0")/../.."
fail() { echo "FAIL: $*" >&2; exit 1; }

out=$("$ilosa" gp-train --data data/reference-replay/demo.csv --inputs x,y,z --outputs x,y,z \
      --kernel ilosa --optimizer nlopt-lbfgs --restarts 3 --seed 5 --threads 1)
python3 - "$out" <<'PY' || fail "JSON contract"
import json, sys
d = json.loads(sys.argv[1])
for key in ["lml", "theta", "kernel", "seconds", "evaluations", "status", "regressor", "peak_memory_bytes"]:
    assert key in d, key
assert isinstance(d["lml"], float) and d["evaluations"] > 0 and d["status"].startswith("converged") or d["status"] in ("converged",), d
assert set(d["theta"]) == {"const.value", "rbf.length_scale[0]", "rbf.length_scale[1]", "rbf.length_scale[2]", "white.noise"}, d["theta"]
PY
again=$("$ilosa" gp-train --data data/reference-replay/demo.csv --inputs x,y,z --outputs x,y,z \
        --kernel ilosa --optimizer nlopt-lbfgs --restarts 3 --seed 5 --threads 2)
[[ "$(python3 -c 'import json,sys; print(json.loads(sys.argv[1])["kernel"])' "$out")" == \
   "$(python3 -c 'import json,sys; print(json.loads(sys.argv[1])["kernel"])' "$again")" ]] || fail "threads changed the result"

expect_exit_2() {
  local what="$1"; shift
  set +e
  err=$("$ilosa" gp-train "$@" 2>&1 >/dev/null)
  code=$?
  set -e
  [[ $code == 2 ]] || fail "$what: exit code $code, expected 2"
  [[ -n "$err" ]] || fail "$what: no message on stderr"
  echo "ok: $what -> $err"
}
expect_exit_2 "missing file" --data nope.csv --inputs x --outputs y
expect_exit_2 "unknown column" --data data/reference-replay/demo.csv --inputs x,w --outputs y
expect_exit_2 "unknown optimizer" --data data/reference-replay/demo.csv --inputs x --outputs y --optimizer sgd
expect_exit_2 "bad kernel" --data data/reference-replay/demo.csv --inputs x --outputs y --kernel 'rbf+'
expect_exit_2 "bad bounds" --data data/reference-replay/demo.csv --inputs x --outputs y --bounds rbf.length_scale=1
echo "gp-train CLI: all checks passed"
