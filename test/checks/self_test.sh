#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# The checkers' own tests: each must fail on a violating input and pass on a clean one.
#   self_test.sh CXX NM WORKDIR
set -u
cxx=$1; nm_tool=$2; work=$3
here=$(dirname "$0"); fx=$here/fixtures
mkdir -p "$work"
pass=0; fail=0
expect() {  # expect <0|1> <description> <command...>
  local want=$1 what=$2; shift 2
  "$@" >/dev/null 2>&1; local rc=$?
  if { [[ $want -eq 0 ]] && [[ $rc -eq 0 ]]; } || { [[ $want -ne 0 ]] && [[ $rc -ne 0 ]]; }; then
    pass=$((pass + 1)); echo "  ok    $what"
  else
    fail=$((fail + 1)); echo "  FAIL  $what (exit $rc)"
  fi
}
for bad in "$fx"/bad_*.cpp; do
  expect 1 "banned-constructs flags $(basename "$bad")" /usr/bin/python3 "$here/banned_constructs.py" "$bad"
done
expect 0 "banned-constructs passes a clean file with placement new and prose" \
  /usr/bin/python3 "$here/banned_constructs.py" "$fx/good.cpp"

"$cxx" -std=c++17 -c "$fx/link_bad.cpp" -o "$work/link_bad.o" && ar rcs "$work/libbad.a" "$work/link_bad.o"
"$cxx" -std=c++17 -c "$fx/link_good.cpp" -o "$work/link_good.o" && ar rcs "$work/libgood.a" "$work/link_good.o"
expect 1 "link-check flags an archive that calls operator new" bash "$here/link_check.sh" "$nm_tool" "$work/libbad.a"
expect 0 "link-check passes a clean archive" bash "$here/link_check.sh" "$nm_tool" "$work/libgood.a"
echo "checker self-test: $pass ok, $fail wrong"
[[ $fail -eq 0 ]]
