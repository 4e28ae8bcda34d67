#!/usr/bin/env bash
# House rules anyone can check (a ctest runs it):
#   1. core/geometry does not include core/partition (partition builds on geometry);
#   2. no core file includes Qt or VTK (core is the domain, shared by the window and the CLI);
#   3. no core function is longer than 120 lines, except the known long ones listed in
#      packaging/long-functions.txt, which may not grow (the list only shrinks).
# A function is counted from the line after its signature to its closing brace; core's style
# puts both braces of a function body alone in column 0.
set -euo pipefail
cd "$(dirname "$0")/.."
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }

while IFS= read -r hit; do fail "geometry includes partition: $hit"; done < <(
  grep -Hn '#include *"core/partition/' core/geometry/*.h core/geometry/*.cpp || true)
while IFS= read -r hit; do fail "core includes Qt or VTK: $hit"; done < <(
  grep -HnE '#include *<(Q[A-Za-z]+|vtk[A-Za-z0-9]*\.h)>|#include *"vtk' -r core --include='*.h' --include='*.cpp' || true)

limit=120
allowed=packaging/long-functions.txt
lengths=$(for f in $(find core -name '*.cpp' | sort); do
  awk -v file="$f" '
    /^[ \t]*$/ { next }
    /^\{[ \t]*$/ { if (sig !~ /^(namespace|struct|class|enum|union|extern)/ && sig !~ /=[ \t]*$/) { start = NR; name = sig } ; next }
    /^\}/ { if (start) { printf "%s %d %s\n", file, NR - start - 1, name; start = 0 } ; next }
    /^[^ \t]/ { if (!start) sig = $0 }
  ' "$f"
done)
while read -r file n name; do
  [ "$n" -gt "$limit" ] || continue
  key="$file $(echo "$name" | sed -E 's/\(.*//; s/^.*[ :*&]//')"
  budget=$(awk -v k="$key" '!/^#/ { if ($1 " " $2 == k) print $3 }' "$allowed")
  if [ -z "$budget" ]; then
    fail "$key is $n lines (limit $limit)"
  elif [ "$n" -gt "$budget" ]; then
    fail "$key grew to $n lines (listed at $budget)"
  fi
done <<<"$lengths"
if [ "$failures" -gt 0 ]; then
  echo "$failures house rule(s) broken"
  exit 1
fi
echo "house rules hold: $(echo "$lengths" | wc -l) core functions, longest $(echo "$lengths" | sort -k2 -n | tail -1 | awk '{print $2}') lines"
