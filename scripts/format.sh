#!/usr/bin/env bash
# Formats the C++ sources with clang-format and the repository's .clang-format.
#   scripts/format.sh [--check] [PATH...]
#   --check       change nothing; list the files that are not formatted and exit 1 if any
#   PATH...       only the *.hpp/*.cpp files under these files or directories (default:
#                 include/ tools/ tests/ examples/ bench/)
#   CLANG_FORMAT  the clang-format to run (default: clang-format, else clang-format-14);
#                 .clang-format is written for version 14, others may format differently
# Files under tests/data/ and build trees are never touched, nor generated files: those
# are written into the build trees.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$root"

check=0
paths=()
for arg in "$@"; do
    case $arg in
        --check) check=1 ;;
        -h | --help) sed -n '2,10p' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//'; exit 0 ;;
        -*) echo "format.sh: unknown option $arg" >&2; exit 2 ;;
        *) paths+=("$arg") ;;
    esac
done
[ ${#paths[@]} -gt 0 ] || paths=(include tools tests examples bench)

clang_format=${CLANG_FORMAT:-}
if [ -z "$clang_format" ]; then
    for candidate in clang-format clang-format-14; do
        if command -v "$candidate" > /dev/null; then clang_format=$candidate; break; fi
    done
fi
if [ -z "$clang_format" ]; then
    echo "format.sh: clang-format not found (install clang-format-14, or set CLANG_FORMAT)" >&2
    exit 2
fi
version=$("$clang_format" --version | grep -o 'version [0-9]*' | grep -o '[0-9]*$' || true)
[ "$version" = 14 ] || echo "format.sh: note: $clang_format is version ${version:-unknown}, .clang-format is written for 14" >&2

# The sources: tracked and untracked-but-not-ignored files in a git checkout (so that build
# trees and anything else .gitignore names are left out), every file otherwise.
list_sources() {
    if git rev-parse --is-inside-work-tree > /dev/null 2>&1; then
        git ls-files -z --cached --others --exclude-standard -- "${paths[@]}"
    else
        find "${paths[@]}" -type d \( -name 'build*' -o -name 'cmake-build-*' \) -prune -o -type f -print0
    fi | tr '\0' '\n' | grep -E '\.(hpp|cpp)$' | grep -vE '(^|/)tests/data/' | sort -u || true
}
files=()
while IFS= read -r f; do
    [ -f "$f" ] && files+=("$f")  # a file deleted but still in the index is skipped
done < <(list_sources)
if [ ${#files[@]} -eq 0 ]; then
    echo "format.sh: no *.hpp or *.cpp files under ${paths[*]}" >&2
    exit 2
fi

if [ $check = 0 ]; then
    printf '%s\0' "${files[@]}" | xargs -0 -n 50 "$clang_format" -i --style=file
    exit 0
fi

unformatted=()
for f in "${files[@]}"; do
    "$clang_format" --style=file --dry-run -Werror "$f" > /dev/null 2>&1 || unformatted+=("$f")
done
if [ ${#unformatted[@]} -gt 0 ]; then
    echo "format.sh: ${#unformatted[@]} of ${#files[@]} files are not formatted (run scripts/format.sh):" >&2
    printf '  %s\n' "${unformatted[@]}" >&2
    exit 1
fi
echo "format.sh: all ${#files[@]} files are formatted"
