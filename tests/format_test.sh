#!/usr/bin/env bash
# The tree keeps the style .clang-format declares (Google, 100 columns): every tracked C++ file
# is as clang-format (Debian 12's, 14) would write it. Fix with:
#   git ls-files '*.cpp' '*.hpp' | xargs clang-format -i
set -uo pipefail
cd "${1:?usage: format_test.sh SOURCE_DIR}" || exit 2
command -v clang-format > /dev/null || { echo "SKIP: clang-format is not installed (./setup)"; exit 77; }
command -v git > /dev/null && git rev-parse --git-dir > /dev/null 2>&1 ||
  { echo "SKIP: not a git checkout"; exit 77; }
bad=$(git ls-files '*.cpp' '*.hpp' '*.h' | while read -r f; do
  clang-format --dry-run --Werror "$f" > /dev/null 2>&1 || echo "$f"; done)
if [ -n "$bad" ]; then
  echo "FAIL: not formatted (clang-format -i FILE):"; echo "$bad"; exit 1
fi
echo "ok: $(git ls-files '*.cpp' '*.hpp' '*.h' | wc -l) files formatted, $(clang-format --version)"
