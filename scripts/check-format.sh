#!/usr/bin/env bash
# Fails, naming the files, when a C++ source is not as clang-format (.clang-format) writes it.
# The test build runs it as the test `clang_format`; `clang-format -i FILE` fixes a file.
set -euo pipefail
cd "$(dirname "$0")/.."
if git rev-parse --is-inside-work-tree >/dev/null 2>&1; then
  mapfile -t files < <(git ls-files '*.cpp' '*.h')
else
  mapfile -t files < <(find apps bench firmware fuzz hardware src tests -name '*.cpp' -o -name '*.h')
fi
# One clang-format for all of them; its messages start with the file's name.
if ! out=$(printf '%s\0' "${files[@]}" | xargs -0 -n 100 clang-format --dry-run -Werror 2>&1); then
  printf 'not clang-formatted (fix with clang-format -i):\n' >&2
  grep -o '^[^: ]*\.\(cpp\|h\):[0-9]*' <<<"$out" | cut -d: -f1 | sort -u | sed 's/^/  /' >&2
  exit 1
fi
echo "${#files[@]} C++ files formatted"
