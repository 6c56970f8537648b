#!/usr/bin/env bash
# The Chromium that the tests, benchmarks and the PDF drive: CHROMIUM_PATH, or Debian's.
# Chromium keeps only the last --disable-features it is given; Playwright passes its own list and
# playwright.config.ts adds ours, so the lists are joined into one switch here.
browser="${CHROMIUM_PATH:-/usr/bin/chromium}"
args=()
disabled=""
for arg in "$@"; do
  case "$arg" in
    --disable-features=*) disabled="$disabled,${arg#--disable-features=}" ;;
    *) args+=("$arg") ;;
  esac
done
[ -n "$disabled" ] && args+=("--disable-features=${disabled#,}")
exec "$browser" "${args[@]}"
