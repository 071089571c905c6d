#!/usr/bin/env bash
# clang-format 14 with the repository's .clang-format, on the C++ sources of lib/, apps/ and
# tests/. Generated tables (files that say "Do not edit by hand") are left as generated.
#   scripts/format.sh check     list the files clang-format would change and count the lines; exit 1 if any
#   scripts/format.sh changed   format, in place, only the lines changed against HEAD (git diff)
#   scripts/format.sh FILE...   format the given files in place
set -euo pipefail
cd "$(dirname "$0")/.."
CLANG_FORMAT=${CLANG_FORMAT:-clang-format-14}
command -v "$CLANG_FORMAT" > /dev/null || { echo "format.sh: $CLANG_FORMAT not found (scripts/install-deps.sh format)" >&2; exit 2; }

sources() {
  git ls-files 'lib/*.cpp' 'lib/*.h' 'apps/*.cpp' 'apps/*.h' 'tests/*.cpp' 'tests/*.h' |
    while read -r f; do grep -q 'Do not edit by hand' "$f" || echo "$f"; done
}

case "${1:-}" in
  check)
    files=0 lines=0
    while read -r f; do
      n=$("$CLANG_FORMAT" "$f" | diff "$f" - | grep -c '^<' || true)
      if [ "$n" -gt 0 ]; then echo "$f: $n lines"; files=$((files + 1)); lines=$((lines + n)); fi
    done < <(sources)
    echo "clang-format would change $lines lines in $files files"
    [ "$files" -eq 0 ]
    ;;
  changed)
    git diff -U0 --no-color HEAD -- 'lib/*.cpp' 'lib/*.h' 'apps/*.cpp' 'apps/*.h' 'tests/*.cpp' 'tests/*.h' |
      clang-format-diff-14 -p1 -i -binary "$(command -v "$CLANG_FORMAT")"
    ;;
  "" | -h | --help)
    sed -n '2,6p' "$0" | sed 's/^# \{0,1\}//'
    ;;
  *)
    "$CLANG_FORMAT" -i "$@"
    ;;
esac
