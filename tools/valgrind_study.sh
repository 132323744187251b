#!/usr/bin/env bash
# Runs the whole crash study (`crashsim study`) under valgrind memcheck and fails on any invalid
# read/write, use of uninitialised memory, invalid free or *definite* leak.
#
#   tools/valgrind_study.sh            # the full study (validation run and cases 1-5)
#   tools/valgrind_study.sh --only validation,case2   # extra arguments go to `crashsim study`
#
# Exit status: 0 clean; 99 valgrind found an error (the log is printed); anything else: the study
# itself failed. Installs valgrind with apt-get if it is missing; builds target/release/crashsim
# (and the FMUs, via ./build.sh) if they are missing.
set -euo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$ROOT"

if ! command -v valgrind >/dev/null 2>&1; then
    echo "valgrind_study: valgrind not found, installing it with apt-get" >&2
    (apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq valgrind) >&2
fi
VALGRIND="$(command -v valgrind)"

if [[ ! -f dist/crash.ssp ]]; then
    echo "valgrind_study: dist/crash.ssp missing, running ./build.sh" >&2
    ./build.sh >&2
fi
CRASHSIM="$ROOT/target/release/crashsim"
if [[ ! -x "$CRASHSIM" ]]; then
    echo "valgrind_study: $CRASHSIM missing, building it" >&2
    cargo build --release -p crashsim >&2
fi

OUT="$(mktemp -d "${TMPDIR:-/tmp}/valgrind-study.XXXXXX")"
# The study runs each scenario in a child process (the FMUs are loaded there): valgrind follows
# the children (--trace-children) and writes one log per process; LOG is all of them.
LOG="$OUT/valgrind.log"
trap 'rm -rf "$OUT"' EXIT

start=$(date +%s)
set +e
"$VALGRIND" --tool=memcheck --error-exitcode=99 --leak-check=full \
    --errors-for-leak-kinds=definite --show-leak-kinds=definite \
    --track-origins=no --num-callers=30 --trace-children=yes --log-file="$OUT/valgrind.%p.log" \
    "$CRASHSIM" study --out "$OUT/results" "$@" >"$OUT/study.out" 2>&1
rc=$?
set -e
elapsed=$(( $(date +%s) - start ))
cat "$OUT"/valgrind.*.log > "$LOG"
processes=$(ls "$OUT"/valgrind.*.log | wc -l)

summary="$(grep -E 'ERROR SUMMARY|definitely lost|indirectly lost|possibly lost|no leaks are possible|Invalid (read|write)' "$LOG" | sed 's/^==[0-9]*== //' | sort | uniq -c || true)"
echo "valgrind_study: crashsim study $* under valgrind ($processes processes): exit $rc after ${elapsed} s"
echo "$summary"
if [[ $rc -ne 0 ]]; then
    echo "---- study output ----"
    tail -n 40 "$OUT/study.out"
    echo "---- valgrind log ----"
    grep -v '^--' "$LOG" | tail -n 200
    exit "$rc"
fi
# Belt and braces: a zero exit with an error in a log still fails (every process's log must
# end with 0 errors).
if [[ $(grep -c 'ERROR SUMMARY: 0 errors' "$LOG") -ne $processes ]]; then
    echo "valgrind_study: the log reports errors although valgrind exited 0" >&2
    tail -n 100 "$LOG"
    exit 98
fi
echo "valgrind_study: OK (no invalid access, no definite leak)"
