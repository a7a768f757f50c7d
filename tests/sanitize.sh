#!/usr/bin/env bash
# AddressSanitizer + UndefinedBehaviorSanitizer run of the unit tests (SWARM_SANITIZE=ON).
#
#   tests/sanitize.sh BUILD_DIR [TARGETS...]
#
# Configures BUILD_DIR (RelWithDebInfo, -fsanitize=address,undefined), builds swarm_tests (or
# the given targets; swarm_tests is always run), runs build/bin/swarm_tests and exits non-zero
# when the build or a test fails, when any time limit is hit, or when any sanitizer wrote a
# report (every report goes to BUILD_DIR/sanitize-logs/, so reports from child processes and
# from tests that do not fail are caught as well).
#
# Environment: JOBS (build jobs, default 2), BUILD_TIMEOUT_S (default 3600),
# TEST_TIMEOUT_S (default 1800), GTEST_FILTER (passed to gtest), CC / CXX (compiler).
set -u
if [ $# -lt 1 ]; then
  echo "usage: $0 BUILD_DIR [TARGETS...]" >&2
  exit 2
fi
SRC="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
BUILD="$1"
shift
# Absolute, because the tests run inside BUILD and the log paths must not depend on the cwd.
mkdir -p "$BUILD"
BUILD="$(cd "$BUILD" && pwd)"
TARGETS=("$@")
[ ${#TARGETS[@]} -eq 0 ] && TARGETS=(swarm_tests)
JOBS="${JOBS:-2}"
BUILD_TIMEOUT_S="${BUILD_TIMEOUT_S:-3600}"
TEST_TIMEOUT_S="${TEST_TIMEOUT_S:-1800}"

GEN=()
if [ ! -f "$BUILD/CMakeCache.txt" ] && command -v ninja >/dev/null; then GEN=(-G Ninja); fi

t0=$(date +%s)
echo "== configure $BUILD"
cmake -S "$SRC" -B "$BUILD" "${GEN[@]}" -DSWARM_SANITIZE=ON -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  >"$BUILD.configure.log" 2>&1 || { cat "$BUILD.configure.log"; echo "FAIL: configure"; exit 1; }
rm -f "$BUILD.configure.log"
echo "== build ${TARGETS[*]} (-j$JOBS, limit ${BUILD_TIMEOUT_S}s)"
# gtest_discover_tests runs the binary at build time: no leak check there, reports to stderr.
ASAN_OPTIONS=detect_leaks=0 timeout --kill-after=30 "$BUILD_TIMEOUT_S" \
  cmake --build "$BUILD" -j "$JOBS" --target "${TARGETS[@]}"
rc=$?
t1=$(date +%s)
echo "== build: exit $rc, $((t1 - t0)) s"
if [ $rc -ne 0 ]; then
  [ $rc -eq 124 ] && echo "FAIL: build exceeded ${BUILD_TIMEOUT_S}s"
  echo "FAIL: build"
  exit 1
fi

LOGS="$BUILD/sanitize-logs"
rm -rf "$LOGS"
mkdir -p "$LOGS"
export ASAN_OPTIONS="detect_leaks=1:halt_on_error=1:detect_stack_use_after_return=1:strict_init_order=1:check_initialization_order=1:log_path=$LOGS/asan"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1:log_path=$LOGS/ubsan"
export LSAN_OPTIONS="log_path=$LOGS/lsan"
echo "== run $BUILD/bin/swarm_tests (limit ${TEST_TIMEOUT_S}s)"
(cd "$BUILD" && timeout --kill-after=30 "$TEST_TIMEOUT_S" ./bin/swarm_tests \
  ${GTEST_FILTER:+--gtest_filter="$GTEST_FILTER"} >"$LOGS/swarm_tests.out" 2>&1)
rc=$?
t2=$(date +%s)
tail -n 5 "$LOGS/swarm_tests.out"
echo "== swarm_tests: exit $rc, $((t2 - t1)) s"

status=0
if [ $rc -ne 0 ]; then
  [ $rc -eq 124 ] && echo "FAIL: swarm_tests exceeded ${TEST_TIMEOUT_S}s"
  grep -E '^\[  FAILED  \]' "$LOGS/swarm_tests.out" | sort -u
  status=1
fi
reports=$(find "$LOGS" -type f \( -name 'asan*' -o -name 'ubsan*' -o -name 'lsan*' \) -size +0)
# The UBSan runtime also reports to stderr in some builds: catch "runtime error:" there too.
if [ -n "$reports" ] || grep -q -E 'runtime error:|ERROR: (Address|Leak)Sanitizer' \
    "$LOGS/swarm_tests.out"; then
  echo "FAIL: sanitizer reports:"
  for f in $reports; do echo "--- $f"; cat "$f"; done
  grep -E -A 20 'runtime error:|ERROR: (Address|Leak)Sanitizer' "$LOGS/swarm_tests.out" | head -200
  status=1
fi
[ $status -eq 0 ] && echo "OK: no sanitizer report, all tests passed ($((t2 - t0)) s in all)"
exit $status
