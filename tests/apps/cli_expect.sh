# Sourced by the command-line contract tests, after they set `cli_program` to the program:
#   fail MESSAGE…             fails the test with MESSAGE
#   expect_error PATTERN ARGS… runs the program with ARGS and requires exit code 2 with PATTERN
#                             on stderr; the message stays in $err for the caller.
fail() { echo "FAIL: $*" >&2; exit 1; }

expect_error() {
  local pattern="$1"; shift
  set +e
  err=$("$cli_program" "$@" 2>&1 >/dev/null)
  local code=$?
  set -e
  [[ $code == 2 ]] || fail "$(basename "$cli_program") $*: exit code $code, expected 2 ($err)"
  [[ "$err" == *"$pattern"* ]] || fail "$(basename "$cli_program") $*: message '$err' lacks '$pattern'"
}
