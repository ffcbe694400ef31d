#!/usr/bin/env bash
# The RTL lint gate: every top module under an RTL tree must pass
#   verilator --lint-only -Wall            (no warning at all)
#   yosys read_verilog + hierarchy -check  (plus proc, check -assert, no latches)
#
# usage: scripts/lint_rtl.sh [RTL_DIR]      RTL_DIR defaults to <repo>/rtl
#   RBCVR_LINT_TOOLS="verilator yosys"      run only some of the two checks
#
# A top module is one that no other file instantiates. Files follow the
# project's rule of one module a file, named after it; every directory holding
# .v or .vh files is on the include and library path of both tools. Exit
# status 0 only if every top passes both; the offending messages are printed.
# The property wrappers in formal/ are linted as tops too (their properties
# are under FORMAL, which scripts/formal.sh defines).
set -u

here=$(cd "$(dirname "$0")" && pwd)
rtl=${1:-$here/../rtl}
tools=${RBCVR_LINT_TOOLS:-verilator yosys}

if [ ! -d "$rtl" ]; then
  echo "lint_rtl: no directory $rtl" >&2
  exit 2
fi
rtl=$(cd "$rtl" && pwd)
mapfile -t files < <(find "$rtl" -name '*.v' -type f | sort)
if [ "${#files[@]}" -eq 0 ]; then
  echo "lint_rtl: no .v files under $rtl" >&2
  exit 2
fi
mapfile -t dirs < <(find "$rtl" \( -name '*.v' -o -name '*.vh' \) -type f -printf '%h\n' | sort -u)

vl_paths=()
ys_incs=""
ys_libs=""
for d in "${dirs[@]}"; do
  vl_paths+=(-I"$d" -y "$d")
  ys_incs+="verilog_defaults -add -I$d; "
  ys_libs+=" -libdir $d"
done

# Module name of each file, and the files' text without // comments.
strip_comments() { sed -e 's://.*$::' "$1"; }
declare -A module_file=()
for f in "${files[@]}"; do
  while read -r m; do
    [ -n "$m" ] && module_file[$m]=$f
  done < <(strip_comments "$f" | sed -n -E 's/^[[:space:]]*module[[:space:]]+([A-Za-z_][A-Za-z0-9_$]*).*/\1/p')
done
if [ "${#module_file[@]}" -eq 0 ]; then
  echo "lint_rtl: no module declarations under $rtl" >&2
  exit 2
fi
# The text that can instantiate: declarations ("module m #(") do not count.
all_text=$(for f in "${files[@]}"; do strip_comments "$f"; done | grep -vE '^[[:space:]]*(macro)?module[[:space:]]')

# An instance: the module name, then a parameter list or an instance name and '('.
tops=()
for m in $(printf '%s\n' "${!module_file[@]}" | sort); do
  if ! grep -qE "(^|[^A-Za-z0-9_\$])$m[[:space:]]+(#|[A-Za-z_][A-Za-z0-9_\$]*[[:space:]]*\()" <<<"$all_text"; then
    tops+=("$m")
  fi
done
echo "lint_rtl: ${#files[@]} files, ${#module_file[@]} modules, tops: ${tops[*]}"

failed=0
for top in "${tops[@]}"; do
  file=${module_file[$top]}
  if [[ " $tools " == *" verilator "* ]]; then
    log=$(verilator --lint-only -Wall "${vl_paths[@]}" --top-module "$top" "$file" 2>&1)
    rc=$?
    if [ $rc -ne 0 ] || grep -qE '%(Warning|Error)' <<<"$log"; then
      echo "FAIL verilator $top ($file):"
      echo "$log"
      failed=1
    else
      echo "ok   verilator $top"
    fi
  fi
  if [[ " $tools " == *" yosys "* ]]; then
    script="${ys_incs}read_verilog $file; hierarchy -check -top $top$ys_libs; proc; check -assert; "
    script+='select -assert-none t:$dlatch t:$adlatch t:$dlatchsr t:$_DLATCH_*'
    log=$(yosys -q -p "$script" 2>&1)
    rc=$?
    if [ $rc -ne 0 ] || grep -qiE 'warning|error' <<<"$log"; then
      echo "FAIL yosys $top ($file):"
      echo "$log"
      failed=1
    else
      echo "ok   yosys $top"
    fi
  fi
done
exit $failed
