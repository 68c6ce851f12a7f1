#!/usr/bin/env bash
# gfx-grade tolerance end to end, on a copy of the fixture lab:
#   1. the untouched lab: every bound holds every variant (exit 0, none flagged);
#   2. a spread planted in the solution (it divides at -O0 and multiplies by
#      the reciprocal when optimised, two correct orders one float rounding
#      apart): the float case, graded at tolerance 0, is too tight (exit 1),
#      found by the -O0 variant, and its patch applies; the same spread under
#      a hidden case that allows it (1e-6) is not flagged, nor the 8-bit
#      cases, which the one rounding does not move.
#   3. bad input: an unknown lab, a compiler that is not installed (exit 2).
# g++ at -O0 and -O2, and clang++ too where it is installed.
#   tolerance_command_test.sh GFX_GRADE SOURCE_DIR WORK_DIR
set -u
grader=$1 src=$2 work=$3
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
compilers=g++
command -v clang++ >/dev/null && compilers=g++,clang++
# The copy lives in the work folder, at one path, so that a second run reuses
# its build folders (they are keyed by the labs root); mtimes kept (lab.toml's
# would reconfigure), the solution touched (the last run planted in it).
rm -rf "$work/tolerance-fixture"
mkdir -p "$work" && cp -rp "$src/tests/fixture_lab" "$work/tolerance-fixture" || fail "could not copy the fixture lab"
touch "$work/tolerance-fixture/solutions/fixture/shade.cpp"
fx=$work/tolerance-fixture
run() { "$grader" tolerance fixture --labs-root "$fx/labs" --solutions "$fx/solutions" --work "$work" \
            --compilers "$compilers" -j 2 "$@" >"$tmp/log" 2>&1; }

run
rc=$?; [[ $rc == 0 ]] || { cat "$tmp/log"; fail "the untouched fixture lab exited $rc, expected 0"; }
grep -q "0 too tight, 0 loose, 0 with problems, of 5 case(s)" "$tmp/log" || { cat "$tmp/log"; fail "the untouched lab has flags"; }
grep -q "g++ -O0" "$tmp/log" || fail "no g++ -O0 variant"
[[ $compilers == g++ ]] || grep -q "clang++ -O2" "$tmp/log" || fail "no clang++ variant"

shade=$fx/solutions/fixture/shade.cpp
python3 - "$shade" <<'PY' || fail "could not plant the spread"
import sys
p = sys.argv[1]
s = open(p).read()
old = "float r = w > 1 ? static_cast<float>(x) / static_cast<float>(w - 1) : 0.0f;"
assert old in s
s = s.replace(old, """#ifdef __OPTIMIZE__
    float r = w > 1 ? static_cast<float>(x) * (1.0f / static_cast<float>(w - 1)) : 0.0f;
#else
    float r = w > 1 ? static_cast<float>(x) / static_cast<float>(w - 1) : 0.0f;
#endif""")
open(p, "w").write(s)
PY
cat >>"$fx/labs/fixture/hidden.toml" <<'EOF'

[[case]]
name = "fixture.shade.float_allowed"
scene = "gradient_float"
size = [8, 8]
points = 1
format = "pfm"
tolerance = 1e-6
todo = ["fixture.shade"]
EOF
run --write
rc=$?; [[ $rc == 1 ]] || { cat "$tmp/log"; fail "the planted spread exited $rc, expected 1"; }
cat "$tmp/log"
grep -E "^fixture\.shade\.float +pfm +0 .*-O0.*TIGHT" "$tmp/log" || fail "the too tight float case is not flagged, or not by -O0"
[[ $(grep -c TIGHT "$tmp/log") == 1 ]] || fail "more than the planted case flagged"
grep -E "^fixture\.shade\.float_allowed +pfm +1e-06 +[0-9.e-]+ " "$tmp/log" | grep -qv "TIGHT\|loose" \
    || fail "the hidden case that allows the spread is not listed unflagged"
grep -q "1 too tight, 0 loose, 0 with problems, of 6 case(s)" "$tmp/log" || fail "wrong summary"
sed -n '/^--- a\//,$p' "$tmp/log" >"$tmp/patch"
grep -q "^+tolerance = [0-9e.-]*  # gfx-grade tolerance: worst" "$tmp/patch" || fail "no tolerance line in the patch"
(cd "$fx" && patch -p1 --dry-run --batch <"$tmp/patch") || fail "the patch does not apply"

"$grader" tolerance nosuchlab --labs-root "$fx/labs" --solutions "$fx/solutions" --work "$work" >"$tmp/log" 2>&1
rc=$?; [[ $rc == 2 ]] || { cat "$tmp/log"; fail "an unknown lab exited $rc, expected 2"; }
[[ $(wc -l <"$tmp/log") == 1 ]] || { cat "$tmp/log"; fail "more than one line for an unknown lab"; }
"$grader" tolerance fixture --labs-root "$fx/labs" --solutions "$fx/solutions" --work "$work" \
    --compilers g++,no-such-clang++ >"$tmp/log" 2>&1
rc=$?; [[ $rc == 2 ]] || { cat "$tmp/log"; fail "a missing compiler exited $rc, expected 2"; }
grep -q "no-such-clang++ is not installed" "$tmp/log" || { cat "$tmp/log"; fail "the message does not name the compiler"; }
echo "ok"
