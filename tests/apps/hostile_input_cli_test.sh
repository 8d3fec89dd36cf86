#!/usr/bin/env bash
# Hostile but fair input on the command line: every case exits 2 with a message that names what
# was wrong, and nothing the user had is overwritten or left half-made.
set -euo pipefail
ilosa="$1"
cd "$(dirname "$0")/../.."
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
cli_program="$ilosa"
source tests/apps/cli_expect.sh  # the folder is the checkout now

cp data/reference-replay/demo.csv "$work/d.csv"
cp data/reference-replay/events.csv "$work/e.csv"
"$ilosa" train --demo "$work/d.csv" --out "$work/m.json" >/dev/null
demo_sum=$(sha256sum <"$work/d.csv")
model_sum=$(sha256sum <"$work/m.json")

expect_error "unknown subcommand 'trian'" trian --demo "$work/d.csv"
expect_error "is the same file as the input --demo" train --demo "$work/d.csv" --out "$work/d.csv"
expect_error "is the same file as the input --demo" train --demo "$work/d.csv" --out "$work/./d.csv"
[[ "$(sha256sum <"$work/d.csv")" == "$demo_sum" ]] || fail "train overwrote its demonstration"
expect_error "is the same file as the input --model" replay --model "$work/m.json" \
  --events "$work/e.csv" --out "$work/m.json"
expect_error "is the same file as the input --model" replay --model "$work/m.json" \
  --events "$work/e.csv" --out "$work/o.csv" --save "$work/m.json"
[[ "$(sha256sum <"$work/m.json")" == "$model_sum" ]] || fail "replay overwrote its model"
expect_error "the folder '$work/missing' does not exist" replay --model "$work/m.json" \
  --events "$work/e.csv" --out "$work/o.csv" --save "$work/missing/m2.json"
[[ ! -e "$work/o.csv" ]] || fail "replay left its output CSV behind when --save could not be written"
expect_error "the folder '$work/missing' does not exist" train --demo "$work/d.csv" \
  --out "$work/missing/m.json"
expect_error "outside the workspace" field --model "$work/m.json" --out "$work/f.png" --plane z=1e308
expect_error "cannot use '/proc/ilosa-no/out'" run experiments/A-unplug.yaml --quick --out /proc/ilosa-no/out
expect_error "--seed" run experiments/A-unplug.yaml --quick --seed -1 --out "$work/s"
[[ ! -e "$work/s" ]] || fail "a refused --seed left an output folder"

# A kernel spec nested 10 000 deep (the recursive parser's stack overflowed on it), on the
# command line and inside a model file.
deep="$(printf '(%.0s' $(seq 10000))rbf$(printf ')%.0s' $(seq 10000))"
expect_error "longer than the limit of 4096" gp-train --data "$work/d.csv" --inputs x,y,z \
  --outputs x,y,z --kernel "$deep"
python3 - "$work/m.json" "$work/deep.json" "$deep" <<'PY'
import json, sys
model = json.load(open(sys.argv[1]))
def replace_kernels(node):
    if isinstance(node, dict):
        for key, value in node.items():
            if isinstance(value, str) and "rbf(" in value:
                node[key] = sys.argv[3]
            else:
                replace_kernels(value)
    elif isinstance(node, list):
        for value in node:
            replace_kernels(value)
replace_kernels(model)
json.dump(model, open(sys.argv[2], "w"))
PY
expect_error "kernel spec" replay --model "$work/deep.json" --events "$work/e.csv" --out "$work/o.csv"
expect_error "kernel spec" field --model "$work/deep.json" --out "$work/f.png"

# A demonstration saved by a spreadsheet program, with a UTF-8 byte-order mark.
printf '\xEF\xBB\xBF' | cat - "$work/d.csv" >"$work/bom.csv"
"$ilosa" train --demo "$work/bom.csv" --out "$work/bom.json" >/dev/null || fail "BOM demonstration"
echo "hostile input CLI: all cases exit 2 and keep the user's files"
