#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Runs CppUTest executables one by one, shows each suite's result and closes with the line CI
# reads: "tests: N passed, M failed" (N and M count tests). A suite that crashes or prints no
# CppUTest summary counts as one failed test, so a crash can never pass silently.
#   test/run_tests.sh "EMULATOR PREFIX" suite...
set -u
emulator=$1; shift
passed=0; failed=0; bad_suites=()
for bin in "$@"; do
  name=$(basename "$bin")
  log=$(mktemp)
  # shellcheck disable=SC2086
  $emulator "$bin" >"$log" 2>&1
  rc=$?
  summary=$(grep -E '^(OK|Errors) \(' "$log" | tail -n 1)
  if [[ $summary =~ ^OK\ \(([0-9]+)\ tests,\ ([0-9]+)\ ran ]]; then
    ran=${BASH_REMATCH[2]}; fails=0
  elif [[ $summary =~ ^Errors\ \(([0-9]+)\ failures,\ ([0-9]+)\ tests,\ ([0-9]+)\ ran ]]; then
    fails=${BASH_REMATCH[1]}; ran=${BASH_REMATCH[3]}
  else
    ran=1; fails=1
  fi
  if [[ $rc -ne 0 && $fails -eq 0 ]]; then fails=1; ran=$((ran > 0 ? ran : 1)); fi
  passed=$((passed + ran - fails)); failed=$((failed + fails))
  if [[ $fails -eq 0 ]]; then
    printf '  PASS  %-28s %s\n' "$name" "$summary"
  else
    printf '  FAIL  %-28s %s (exit %d)\n' "$name" "${summary:-no summary}" "$rc"
    sed 's/^/        | /' "$log" | tail -n 60
    bad_suites+=("$name")
  fi
  rm -f "$log"
done
echo "tests: $passed passed, $failed failed"
[[ $failed -eq 0 ]]
