# Shared by the CLI integration scripts (sourced; not a test itself: ctest runs *.sh only).
# Each script sets `fail=0` first and exits with $fail.

# expect CODE PATTERN -- command...: the command exits CODE and its stderr matches PATTERN.
expect() {
  local code=$1 pattern=$2; shift 3
  local err rc
  err=$("$@" 2>&1 >/dev/null); rc=$?
  if [ "$rc" != "$code" ] || ! grep -q -- "$pattern" <<<"$err"; then
    echo "FAIL: '$*' exited $rc (want $code), stderr: $err"; fail=1
  else
    echo "ok: $* -> $rc: $(head -c 160 <<<"$err" | tr '\n' ' ')"
  fi
}

# check 'SHELL CONDITION' 'what it shows': evaluates the condition, reports ok / FAIL.
check() { if eval "$1"; then echo "ok: $2"; else echo "FAIL: $2"; fail=1; fi; }
