#!/usr/bin/env bash
# ilosa field: a trained model gives a PNG (and the same bytes twice); bad input exits 2 with a
# message naming the option.
set -euo pipefail
ilosa="$1"
cd "$(dirname "$0")/../.."
fail() { echo "FAIL: $*" >&2; exit 1; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

"$ilosa" train --demo data/reference-replay/demo.csv --out "$work/model.json" >/dev/null
out=$("$ilosa" field --model "$work/model.json" --out "$work/field.png" --plane z=0.3 \
      --range 0.2:0.7,-0.05:0.25 --arrows 12 --samples 60 --streamlines)
echo "$out"
[[ -s "$work/field.png" ]] || fail "no PNG written"
[[ "$(head -c 8 "$work/field.png" | od -An -tx1 | tr -d ' \n')" == "89504e470d0a1a0a" ]] \
  || fail "not a PNG signature"
grep -q "largest force on the plane" <<<"$out" || fail "no summary line"
"$ilosa" field --model "$work/model.json" --out "$work/again.png" --plane z=0.3 \
  --range 0.2:0.7,-0.05:0.25 --arrows 12 --samples 60 --streamlines >/dev/null
cmp -s "$work/field.png" "$work/again.png" || fail "same model and options gave different bytes"
# Default plane and range.
"$ilosa" field --model "$work/model.json" --out "$work/default.png" --samples 40 >/dev/null
[[ -s "$work/default.png" ]] || fail "no PNG with the default plane"

expect_exit_2() {
  local what="$1" pattern="$2"; shift 2
  set +e
  err=$("$ilosa" field --model "$work/model.json" --out "$work/bad.png" "$@" 2>&1 >/dev/null)
  code=$?
  set -e
  [[ $code == 2 ]] || fail "$what: exit code $code, expected 2"
  grep -q -- "$pattern" <<<"$err" || fail "$what: message '$err' does not name $pattern"
  [[ ! -e "$work/bad.png" ]] || fail "$what: wrote a PNG anyway"
  echo "ok: $what -> $err"
}
expect_exit_2 "bad plane axis" "--plane" --plane w=0.3
expect_exit_2 "bad plane value" "--plane" --plane z=abc
expect_exit_2 "plane without value" "--plane" --plane z
expect_exit_2 "empty range" "--range x" --range 0.5:0.5,0:1
expect_exit_2 "range without comma" "--range" --range 0:1
expect_exit_2 "too few arrows" "--arrows" --arrows 1
echo "field CLI: all checks passed"
