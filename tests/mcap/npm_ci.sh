#!/bin/sh
# npm ci in DIR (offline from npm's cache first, then from the registry) and touch STAMP. Never
# fails the build: without npm or the network it warns, and the MCAP test skips with a message.
dir=$1
stamp=$2
if ! command -v npm >/dev/null 2>&1; then
  echo "rhap: WARNING: npm not found: the MCAP read-back test (@mcap/core) will skip"
  exit 0
fi
cd "$dir" || exit 0
if npm ci --offline --no-audit --no-fund --loglevel=error >/dev/null 2>&1 ||
  npm ci --no-audit --no-fund --loglevel=error --fetch-retries=1 --fetch-timeout=30000; then
  touch "$stamp"
else
  echo "rhap: WARNING: npm ci failed in $dir: the MCAP read-back test (@mcap/core) will skip"
fi
exit 0
