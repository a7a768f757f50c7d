#!/usr/bin/env bash
# Builds a libFuzzer target of fuzz/ with clang (-fsanitize=fuzzer,address,undefined) and runs
# it from a seed corpus of scenarios/*.yaml, scenarios/params/*.yaml and fuzz/seeds/*.
#
#   fuzz/run.sh TARGET RUNS [LIBFUZZER_ARGS...]      e.g. fuzz/run.sh scenario_fuzz 1000000
#
# Environment: BUILD_DIR (default <repo>/build-fuzz), CC / CXX (default clang-14 / clang++-14),
# JOBS (build jobs, default 2), MAX_TIME_S (wall-clock bound of the fuzzing, default 3600).
# The growing corpus is kept in BUILD_DIR/corpus-TARGET (reused by later runs); crashes, leaks,
# timeouts and out-of-memory inputs are written to BUILD_DIR/artifacts-TARGET/. Exit status is
# libFuzzer's: 0 when RUNS inputs ran without a finding.
# Reproduce an artifact:  BUILD_DIR/TARGET path/to/crash-...   Minimise it:
#   BUILD_DIR/TARGET -minimize_crash=1 -runs=100000 -exact_artifact_path=min.yaml crash-...
set -u
if [ $# -lt 2 ]; then
  echo "usage: $0 TARGET RUNS [LIBFUZZER_ARGS...]" >&2
  exit 2
fi
TARGET="$1"
RUNS="$2"
shift 2
SRC="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
BUILD="${BUILD_DIR:-$SRC/build-fuzz}"
export CC="${CC:-clang-14}" CXX="${CXX:-clang++-14}"
JOBS="${JOBS:-2}"
MAX_TIME_S="${MAX_TIME_S:-3600}"

GEN=()
if [ ! -f "$BUILD/CMakeCache.txt" ] && command -v ninja >/dev/null; then GEN=(-G Ninja); fi
cmake -S "$SRC/fuzz" -B "$BUILD" "${GEN[@]}" -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null || exit 1
t0=$(date +%s)
cmake --build "$BUILD" -j "$JOBS" --target "$TARGET" || exit 1
echo "== build: $(( $(date +%s) - t0 )) s"

# The dictionary should know every field of the schema.
DICT="$SRC/fuzz/scenario.dict"
for k in $(sed -nE 's/^\s*(optional |repeated )?[A-Za-z0-9_.]+ ([a-z_0-9]+) = [0-9]+;.*/\2/p' \
             "$SRC/proto/scenario.proto" | sort -u); do
  grep -qF "\"$k:\"" "$DICT" || echo "warning: $DICT lacks the key '$k' (proto/scenario.proto)"
done

SEED="$BUILD/seed-$TARGET"
CORPUS="$BUILD/corpus-$TARGET"
ARTIFACTS="$BUILD/artifacts-$TARGET"
rm -rf "$SEED"
mkdir -p "$SEED" "$CORPUS" "$ARTIFACTS"
cp "$SRC"/scenarios/*.yaml "$SEED"/
for f in "$SRC"/scenarios/params/*.yaml; do [ -f "$f" ] && cp "$f" "$SEED/params-$(basename "$f")"; done
for f in "$SRC"/fuzz/seeds/*; do [ -f "$f" ] && cp "$f" "$SEED/seed-$(basename "$f")"; done

export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=0}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"
t0=$(date +%s)
DICT_ARGS=()
[ "$TARGET" = scenario_fuzz ] && DICT_ARGS=(-dict="$DICT")  # YAML keys; message_fuzz reads raw bytes
"$BUILD/$TARGET" -runs="$RUNS" -max_total_time="$MAX_TIME_S" "${DICT_ARGS[@]}" -max_len=4096 \
  -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 -artifact_prefix="$ARTIFACTS/" "$@" \
  "$CORPUS" "$SEED"
rc=$?
echo "== $TARGET: exit $rc, $(( $(date +%s) - t0 )) s, corpus $(ls "$CORPUS" | wc -l) files," \
     "artifacts: $(ls "$ARTIFACTS" | wc -l)"
exit $rc
