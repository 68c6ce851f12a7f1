#!/usr/bin/env bash
# tools/gradescope/run_autograder in a simulated /autograder tree (submission,
# results), grading the fixture lab (tests/fixture_lab).
#   gradescope_test.sh CHECK GFX_GRADE SOURCE_DIR WORK_DIR
set -u
check=$1 grader=$2 src=$3 work=$4
tmp=$(mktemp -d)
chmod 755 "$tmp"  # the sandbox runs as an unprivileged uid
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
mkdir -p "$tmp/autograder/submission"
sub=$tmp/autograder/submission
# A run of run_autograder on $sub; results.json is checked by the caller.
autograde() {
    env GFX_AUTOGRADER="$tmp/autograder" GFX_REPO="$src" GFX_GRADE="$grader" \
        GFX_LABS_ROOT="$src/tests/fixture_lab/labs" GFX_SOLUTIONS="$src/tests/fixture_lab/solutions" \
        GFX_WORK="$work" "$@" "${script:-$src/tools/gradescope/run_autograder}" >"$tmp/log" 2>&1
    rc=$?; [[ $rc == 0 ]] || { cat "$tmp/log"; fail "run_autograder exited $rc"; }
    [[ -s $tmp/autograder/results/results.json ]] || { cat "$tmp/log"; fail "no results.json"; }
}
results() { python3 -c "import json,sys; r=json.load(open(sys.argv[1])); $1" "$tmp/autograder/results/results.json"; }

case $check in
solution)
    # The autograder zip (gfx-grade gradescope), unpacked where Gradescope
    # puts it: its scripts at the top, the repository (solutions included,
    # no build folder) in gfxlabs/.
    "$grader" gradescope "$tmp/autograder.zip" --repo "$src" --quiet || fail "gfx-grade gradescope failed"
    unzip -q "$tmp/autograder.zip" -d "$tmp/autograder/source" || fail "the autograder zip does not unpack"
    s=$tmp/autograder/source
    [[ -x $s/run_autograder && -x $s/setup.sh ]] || fail "the zip's scripts are missing or not executable"
    cmp -s "$s/run_autograder" "$src/tools/gradescope/run_autograder" || fail "the zip's run_autograder is not tools/gradescope's"
    [[ -f $s/gfxlabs/tests/fixture_lab/solutions/fixture/shade.cpp && -f $s/gfxlabs/labs/scanline/lab.toml ]] ||
        fail "the zip lacks the labs or the solutions"
    [[ ! -e $s/gfxlabs/build ]] || fail "the zip holds a build folder"
    # Its run_autograder (with this build's grader) grades a whole student
    # repository, as a GitHub upload gives it.
    mkdir -p "$sub/labs"
    cp -r "$src/tests/fixture_lab/solutions/fixture" "$sub/labs/fixture"
    script=$s/run_autograder autograde
    results 'assert r["score"]==8 and len(r["tests"])==5 and all(t["status"]=="passed" for t in r["tests"]), r' ||
        fail "the solution did not get 8 points over 5 passed tests"
    results 'v={t["name"]:t["visibility"] for t in r["tests"]}; assert v["fixture.tint.hidden"]=="after_due_date" and v["fixture.shade.gradient"]=="visible", v' ||
        fail "a hidden case is visible before the due date"
    ;;
compile_error)
    # Loose files of one lab, as a drag-and-drop upload gives them.
    printf '#include "shade.h"\nthis is not C++;\n' >"$sub/shade.cpp"
    autograde GFX_LAB=fixture
    results 'assert r["score"]==0 and len(r["tests"])==5 and all(t["score"]==0 and t["status"]=="failed" for t in r["tests"]), r' ||
        fail "a submission that does not build got points"
    results 'import re; assert "the build failed" in r["output"] and all(re.search(r"^(fixture/)?shade\.cpp:2:\d+: error", t["output"], re.M) for t in r["tests"]), r' ||
        fail "results.json lacks the compiler's message"
    ;;
no_lab)
    echo "notes" >"$sub/README.txt"
    autograde
    results 'assert r["score"]==0 and r["tests"]==[] and "no lab found" in r["output"], r' ||
        fail "an upload with no lab did not give 0 points and the reason"
    ;;
link_to_solutions)
    # A student repository whose labs/ is a link to the solutions (in
    # Gradescope's image: /autograder/source/gfxlabs/solutions).
    ln -s "$src/tests/fixture_lab/solutions" "$sub/labs"
    autograde
    results 'assert r["score"]==0 and r["tests"]==[] and "labs is a symbolic link" in r["output"], r' ||
        fail "an upload whose labs/ is a link was graded: $(results 'print(r["output"][:300])')"
    # The control: through the link the upload holds the solution's file, so
    # a copy that followed it (as run_autograder's did) grades the solution.
    cmp -s "$sub/labs/fixture/shade.cpp" "$src/tests/fixture_lab/solutions/fixture/shade.cpp" ||
        fail "the link does not reach the solution"
    ;;
no_grader)
    cp -r "$src/tests/fixture_lab/solutions/fixture" "$sub/fixture"
    autograde GFX_GRADE="$tmp/missing/gfx-grade"
    results 'assert r["score"]==0 and "is missing" in r["output"], r' || fail "a missing gfx-grade did not give 0 points"
    ;;
*) fail "unknown check $check" ;;
esac
echo "ok: $check"
