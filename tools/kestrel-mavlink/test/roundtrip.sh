#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# End-to-end check of the kestrel-mavlink binary: every message with every field set survives
# encode | decode | encode byte for byte, signing round-trips, and bad input gets a clear error.
#   tools/kestrel-mavlink/test/roundtrip.sh build/host/kestrel-mavlink
set -euo pipefail
tool=${1:?usage: roundtrip.sh PATH_TO_kestrel-mavlink}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "roundtrip: FAIL: $*" >&2; exit 1; }

"$tool" sample >"$work/a.jsonl"
messages=$(wc -l <"$work/a.jsonl")
[[ $messages -gt 0 ]] || fail "sample printed nothing"
"$tool" encode "$work/a.jsonl" >"$work/a.bin"
"$tool" decode "$work/a.bin" >"$work/b.jsonl"
grep -v '^{"summary"' "$work/b.jsonl" >"$work/b-frames.jsonl"
diff -u "$work/a.jsonl" "$work/b-frames.jsonl" >/dev/null || fail "decode(encode(sample)) differs from sample"
grep -q "\"frames_ok\":$messages," "$work/b.jsonl" || fail "summary does not count $messages frames"
"$tool" encode - <"$work/b.jsonl" >"$work/b.bin"
cmp -s "$work/a.bin" "$work/b.bin" || fail "encode(decode(frames)) is not byte-identical"

head -c 32 /dev/urandom >"$work/key"
chmod 600 "$work/key"
"$tool" sign --key "$work/key" --link-id 2 <"$work/a.bin" >"$work/signed.bin"
signed=$("$tool" decode "$work/signed.bin" | grep -c '"signed":true,"link_id":2' || true)
[[ $signed -eq $messages ]] || fail "expected $messages signed frames, got $signed"

chmod 644 "$work/key"
if "$tool" sign --key "$work/key" <"$work/a.bin" >/dev/null 2>"$work/err"; then fail "a 0644 key was accepted"; fi
grep -q "wider than 0600" "$work/err" || fail "no clear error for a 0644 key"

printf '{"name":"HEARTBEAT"}\n{"name":"HEARTBEAT","fields":{"type":300}}\n' >"$work/bad.jsonl"
if "$tool" encode "$work/bad.jsonl" >/dev/null 2>"$work/err"; then fail "a bad line was accepted"; fi
grep -q '^kestrel-mavlink encode: line 2: field "type": value 300 out of range' "$work/err" || fail "no line number in the error"

head -c 100000 /dev/urandom >"$work/noise.bin"
"$tool" decode --raw "$work/noise.bin" >/dev/null 2>&1 || true
"$tool" decode "$work/noise.bin" --raw | tail -n 1 | grep -q '^{"summary"' || fail "decode of noise has no summary"
echo "roundtrip: OK ($messages messages, encode/decode/sign/errors)"
