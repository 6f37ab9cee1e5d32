#!/usr/bin/env bash
# Usage: expect_exit2.sh KEY_PATH COMMAND [ARGS...]
# Passes if COMMAND exits with code 2 and its stderr contains KEY_PATH.
set -u
if [ "$#" -lt 2 ]; then
  echo "usage: $0 KEY_PATH COMMAND [ARGS...]" >&2
  exit 64
fi
key=$1
shift
err=$("$@" 2>&1 >/dev/null)
rc=$?
printf '%s\n' "$err"
if [ "$rc" -ne 2 ]; then
  echo "expect_exit2: expected exit code 2, got $rc" >&2
  exit 1
fi
if ! printf '%s' "$err" | grep -qF -- "$key"; then
  echo "expect_exit2: expected '$key' in stderr" >&2
  exit 1
fi
exit 0
