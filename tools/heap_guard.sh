#!/usr/bin/env bash
# Heap guard: fails when any object file of the given static libraries
# references the C heap, operator new/delete or exception machinery.
# Usage: tools/heap_guard.sh NM LIB.a [LIB.a ...]
# Prints each offending member and symbol, then exits 1; exits 0 when clean.
set -euo pipefail
nm_tool=${1:?usage: heap_guard.sh NM LIB.a...}
shift
forbidden='^(malloc|calloc|realloc|free|aligned_alloc|posix_memalign|memalign|strdup|_Zn[wa].*|_Zd[la]Pv.*|__cxa_allocate_exception|__cxa_throw|__cxa_begin_catch|__cxa_guard_acquire|__gxx_personality_v0|_ZTI.*|__dynamic_cast)$'
status=0
for lib in "$@"; do
  [ -f "$lib" ] || { echo "heap_guard: $lib: no such library" >&2; exit 2; }
  # -A prefixes each line with archive:member, so the message names the file.
  hits=$("$nm_tool" -A -u --format=posix "$lib" 2>/dev/null | awk '{print $1, $2}' |
         while read -r where sym; do
           if [[ $sym =~ $forbidden ]]; then w=${where%:}; echo "  ${w##*/} references $sym"; fi
         done)
  if [ -n "$hits" ]; then
    echo "heap_guard: FAIL $(basename "$lib")"
    echo "$hits"
    status=1
  else
    echo "heap_guard: ok   $(basename "$lib")"
  fi
done
exit $status
