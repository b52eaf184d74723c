#!/usr/bin/env bash
# Function length check: no function in the given trees runs over a limit
# (default 80 lines, the rule for core/). Lines are counted from the line of
# the function's name to its closing brace, both included (template heads and
# a return type on the line above are not counted); a lambda counts toward
# the function it is written in.
#
# Usage: tools/check_function_length.sh [--max N] [--allow FILE] [DIR|FILE ...]
#   (default: core, relative to the working directory)
#   --allow FILE  functions allowed over the limit for now, one per line as
#                 "path Name", both as this script prints them (Class::name
#                 for members; '#' starts a comment). A listed function that
#                 is no longer over the limit (or gone) is an error as well,
#                 so the list can only shrink.
# Prints each offender as "lines name path:line" and exits 1 if there is any
# (or a stale allow entry); 0 when clean; 2 for bad usage or no Universal Ctags.
#
# Line ranges come from Universal Ctags (Debian package universal-ctags;
# CTAGS overrides the program). It does not expand macros: a macro call at
# namespace scope without a semicolon merges with the function after it,
# which is then not seen; core/ has no such call. When this check was
# written its ranges on core/ matched clang's AST (name line and closing
# brace) for all 539 functions, including those defined in headers and in
# class bodies, templates, operators and constructors with initialiser
# lists, and brace matching for the 21 lambdas; "= default" and "= delete"
# are declarations, not counted.
set -euo pipefail
max=80
allow=""
paths=()
while [ $# -gt 0 ]; do
  case $1 in
    --max) max=${2:?--max needs a number}; shift 2 ;;
    --allow) allow=${2:?--allow needs a file}; shift 2 ;;
    -h|--help) sed -n '2,16p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    -*) echo "check_function_length: unknown option $1" >&2; exit 2 ;;
    *) paths+=("$1"); shift ;;
  esac
done
[ ${#paths[@]} -gt 0 ] || paths=(core)
[[ $max =~ ^[1-9][0-9]*$ ]] || { echo "check_function_length: --max $max: not a positive integer" >&2; exit 2; }
if [ -n "$allow" ] && [ ! -f "$allow" ]; then
  echo "check_function_length: --allow $allow: no such file" >&2
  exit 2
fi
for p in "${paths[@]}"; do
  [ -e "$p" ] || { echo "check_function_length: $p: no such file or directory" >&2; exit 2; }
done

ctags=${CTAGS:-}
if [ -z "$ctags" ]; then
  for c in ctags-universal universal-ctags ctags; do
    if command -v "$c" >/dev/null; then ctags=$c; break; fi
  done
fi
if [ -z "$ctags" ] || ! "$ctags" --version 2>/dev/null | grep -q '^Universal Ctags'; then
  echo "check_function_length: needs Universal Ctags (apt-get install universal-ctags, or tools/setup.sh host)" >&2
  exit 2
fi

# end, start, scope kind, scope, name, file: one line per function definition.
if ! tags=$("$ctags" -R --languages=C++ --kinds-C++=f --fields=+ne -x \
             --_xformat=$'%e\t%n\t%{scopeKind}\t%{scope}\t%N\t%F' "${paths[@]}"); then
  echo "check_function_length: $ctags failed on ${paths[*]}" >&2
  exit 2
fi

# One stream for awk: the allow list, a separator line, then the tags.
{
  [ -z "$allow" ] || { cat "$allow"; echo; }
  echo "@@tags@@"
  printf '%s\n' "$tags" | LC_ALL=C sort -t $'\t' -k6,6 -k2,2n
} | awk -F'\t' -v max="$max" -v allowFile="${allow:-(none)}" '
  !inTags && $0 == "@@tags@@" { inTags = 1; next }
  !inTags {
    sub(/#.*/, ""); sub(/^[ \t]+/, ""); sub(/[ \t]+$/, "")
    if ($0 == "") next
    if (!match($0, /[ \t]+/)) { printf "check_function_length: %s: \"%s\" is not \"path Name\"\n", allowFile, $0; bad++; next }
    key = substr($0, 1, RSTART - 1) " " substr($0, RSTART + RLENGTH)
    allowed[key] = 1; order[++nAllowed] = key
    next
  }
  NF >= 6 {
    name = $5
    if (name ~ /^__anon/) {
      if ($3 == "function") next  # a lambda: counted in the function around it
      name = "(lambda)"
    }
    if ($3 == "class" || $3 == "struct" || $3 == "union") {
      n = split($4, scope, "::"); name = scope[n] "::" name
    }
    lines = $1 - $2 + 1
    if (lines <= max) next
    key = $6 " " name
    if (key in allowed) { if (!(key in over)) nAllowedOver++; over[key] = 1; next }
    printf "%d %s %s:%d\n", lines, name, $6, $2
    bad++
  }
  END {
    for (i = 1; i <= nAllowed; i++) {
      if (!(order[i] in over)) {
        printf "stale allow entry, not over %d lines or gone (remove it from %s): %s\n", max, allowFile, order[i]
        bad++
      }
    }
    if (bad > 0) {
      printf "check_function_length: FAIL, %d problem(s) (limit %d lines)\n", bad, max
      exit 1
    }
    printf "check_function_length: ok, no function over %d lines", max
    if (nAllowed > 0) printf " but the %d allowed in %s", nAllowed, allowFile
    printf "\n"
  }
'
