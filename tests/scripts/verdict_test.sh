#!/usr/bin/env bash
# scripts/test (make test's stages and verdict) on stand-in stages: a ctest folder with a
# passing test, a skip that says how to run it and one that does not, and a `make` whose
# sanitizer stage repeats those results and whose fuzz stage has one target pass and one fail.
# Checks the printed skip reasons, the last two lines and the exit status.
# usage: verdict_test.sh SOURCE_DIR
set -euo pipefail
src=$1
work=$(mktemp -d "${TMPDIR:-/tmp}/lockstep-verdict.XXXXXX")
trap 'rm -rf "$work"' EXIT
mkdir -p "$work/unit" "$work/bin"
cat >"$work/unit/CTestTestfile.cmake" <<'CTEST'
add_test(passes "/bin/true")
add_test(skips_with_a_way "/bin/sh" "-c" "echo 'x.cpp:1: Skipped'; echo 'no foo; to run it, install foo'; echo '[  SKIPPED ] b'")
add_test(skips_without "/bin/sh" "-c" "echo 'x.cpp:2: Skipped'; echo 'no bar'; echo '[  SKIPPED ] c'")
set_tests_properties(skips_with_a_way skips_without PROPERTIES SKIP_REGULAR_EXPRESSION "\\[  SKIPPED \\]")
CTEST
cat >"$work/bin/make" <<MAKE
#!/usr/bin/env bash
for a in "\$@"; do case \$a in ASAN_JUNIT=*) junit=\${a#ASAN_JUNIT=} ;; esac; done
case " \$* " in
  *" test-asan "*) cp "$work/unit/junit.xml" "\$junit" ;;
  *" fuzz "*) echo "fuzzer chatter"; echo "fuzz: a passed"; echo "fuzz: b FAILED (exit 77)"; exit 1 ;;
esac
MAKE
chmod +x "$work/bin/make"

status=0
out=$(PATH="$work/bin:$PATH" bash "$src/scripts/test" "$work/unit" "$work/asan" "$work/fuzz" 2 5) ||
  status=$?
fail() { printf '%s\n--- output:\n%s\n' "$1" "$out"; exit 1; }
[ "$status" -eq 1 ] || fail "exit status $status, expected 1"
[ "$(tail -n 1 <<<"$out")" = "tests: 3 passed, 3 failed, 2 skipped" ] || fail "wrong totals line"
[ "$(tail -n 2 <<<"$out" | head -n 1)" = \
  "fuzz: 1 passed, 1 failed; the fuzzers' output is in $work/fuzz/fuzz.log" ] ||
  fail "wrong fuzz line"
grep -qx "skipped: unit: skips_with_a_way: no foo; to run it, install foo" <<<"$out" ||
  fail "the skip reason is not printed"
grep -qx "skipped without a reason saying how to run it (counted as failed): sanitizers: skips_without: no bar" \
  <<<"$out" || fail "a skip without a way to run it is not reported"
grep -qx "fuzzer chatter" "$work/fuzz/fuzz.log" || fail "the fuzzers' output is not in the log"
! grep -q "fuzzer chatter" <<<"$out" || fail "the fuzzers' output is on the console"
echo "verdict: $(tail -n 1 <<<"$out")"
