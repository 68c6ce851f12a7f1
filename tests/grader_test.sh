#!/usr/bin/env bash
# gfx-grade end to end, on the fixture lab (tests/fixture_lab) and the real labs.
#   grader_test.sh CHECK GFX_GRADE SOURCE_DIR WORK_DIR
set -u
check=$1 grader=$2 src=$3 work=$4
tmp=$(mktemp -d)
chmod 755 "$tmp"  # the sandbox runs as an unprivileged uid
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
# Where the sandbox cannot isolate, the grader refuses to grade (exit 3):
# these checks test the grading, not the isolation (tests/robustness.cmake,
# tests/sandbox.cmake do), so there they grade --unsandboxed, and say so.
unsandboxed=()
if ! "$grader" doctor >/dev/null 2>&1; then
    unsandboxed=(--unsandboxed)
    echo "note: the sandbox cannot isolate here (gfx-grade doctor): grading --unsandboxed"
fi
fixture=(--labs-root "$src/tests/fixture_lab/labs" --solutions "$src/tests/fixture_lab/solutions" --work "$work"
         "${unsandboxed[@]}")
json() { python3 -c "import json,sys; r=json.load(open(sys.argv[1])); $1" "${@:2}"; }
# Grading the stubs of LABS_ROOT: every case "not attempted" with 0 points,
# except those whose manifest says they need no student code (todo = []),
# which pass.
stubs_verdicts() {  # stubs_verdicts REPORT_JSON LABS_ROOT
    python3 - "$1" "$2" <<'PY'
import json, pathlib, sys, tomllib
r, labs = json.load(open(sys.argv[1])), pathlib.Path(sys.argv[2])
given = {c["name"] for t in [*labs.glob("*/lab.toml"), *labs.glob("*/hidden.toml")]
         for c in tomllib.loads(t.read_text()).get("case", []) if c.get("todo") == []}
cs = [c for l in r["labs"] for c in l["cases"]]
bad = [(c["name"], c["verdict"], c["points"]) for c in cs
       if (c["verdict"], c["points"] == 0) != (("passed", False) if c["name"] in given else ("not attempted", True))]
assert cs and not bad, bad
PY
}

# The fixture untouched_stubs (issue 10): the labs' stubs, every student file
# with one cosmetic change (a comment line at its end), so that "the file
# differs from the stub" holds everywhere. Made from labs/ when the test runs,
# so that it never drifts from the stubs it stands for.
untouched_stubs() {  # untouched_stubs LABS_ROOT OUT_DIR
    python3 - "$1" "$2" <<'PY'
import pathlib, sys, tomllib
labs, out = pathlib.Path(sys.argv[1]), pathlib.Path(sys.argv[2])
for toml in sorted(labs.glob("*/lab.toml")):
    for name in tomllib.loads(toml.read_text())["student_files"]:
        to = out / toml.parent.name / name
        to.parent.mkdir(parents=True, exist_ok=True)
        to.write_text((toml.parent / name).read_text() + "\n// untouched_stubs: one cosmetic change\n")
PY
}

# The control of untouched_stubs: the cases its report says the stubs pass
# would have scored without the mend, their image alone being within the
# case's tolerance at every pixel; there are some (17 cases of 6 labs when
# this was written).
stubs_pass_control() {  # stubs_pass_control REPORT_JSON
    python3 - "$1" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
cs = [c for l in r["labs"] for c in l["cases"]]
weak = [c for c in cs if "equals what the untouched stubs draw" in c["message"]]
print(f"cases the stubs pass ({len(weak)}, not attempted while a stub is reached):", " ".join(c["name"] for c in weak))
assert weak, "no case that the stubs pass: the mend is not exercised here"
bad = [(c["name"], c["metrics"], c["tolerance"]) for c in weak if not c["metrics"] or
       c["metrics"]["nonfinite_pixels"] != 0 or c["metrics"]["max_error"] > c["tolerance"]]
assert not bad, f"not within tolerance on the image alone: {bad}"
PY
}

# The fixtures stub_marker_redefined and stub_marker_deleted (issue 10;
# tests/stub_fixtures.py): the labs' stubs with GFX_TODO redefined to
# nothing, or deleted, in every student file. No stub is reached, and every
# stub still returns its neutral value: on the cases the stubs pass, the image
# is the reference. Every case must score 0 (no_points), and the cases that
# the credit rule held back (pipeline/stub_credit.h) must be those the stubs
# pass, as the untouched stubs' report names them, each within its tolerance
# on its image alone: the control, they would have scored without the rule.
no_points() {  # no_points REPORT_JSON UNTOUCHED_REPORT_JSON
    python3 - "$1" "$2" <<'PY'
import json, sys
def cases(f): return [c for l in json.load(open(f))["labs"] for c in l["cases"]]
cs, untouched = cases(sys.argv[1]), cases(sys.argv[2])
scored = [(c["name"], c["verdict"], c["points"]) for c in cs if c["points"] != 0 or c["verdict"] == "passed"]
assert cs and not scored, f"scored without the work: {scored}"
held = {c["name"] for c in cs if "its image proves no work by itself" in c["message"]}
drawn = {c["name"] for c in untouched if "equals what the untouched stubs draw" in c["message"]}
assert held and held == drawn, f"held back {sorted(held)}, the stubs pass {sorted(drawn)}"
weak = [c for c in cs if c["name"] in held]
assert all(c["verdict"] == "not attempted" and c["points"] == 0 for c in weak), weak
bad = [(c["name"], c["metrics"], c["tolerance"]) for c in weak if not c["metrics"] or
       c["metrics"]["nonfinite_pixels"] != 0 or c["metrics"]["max_error"] > c["tolerance"]]
assert not bad, f"control: not within tolerance on the image alone: {bad}"
exact = sum(c["metrics"]["max_error"] == 0 for c in weak)
print(f"{sys.argv[1]}: 0 of {sum(c['max_points'] for c in cs)} points; {len(held)} cases held back by the credit rule "
      f"(the control: within tolerance on the image alone, {exact} with max error 0):", " ".join(sorted(held)))
PY
}

# The fixture partial_hdr: hdr's FILE done (the solution's), its other student
# file a stub with the markers deleted. Exactly the cases whose todo the tasks
# done cover pass, with their points, the cases the stubs pass among them too
# (their companions pass); every other case scores 0, and those the stubs pass
# say which case of which task would make them count.
partial_credit() {  # partial_credit REPORT_JSON UNTOUCHED_REPORT_JSON LABS_ROOT TASKS_DONE...
    python3 - "$@" <<'PY'
import json, pathlib, sys, tomllib
r, untouched, labs, done = json.load(open(sys.argv[1])), json.load(open(sys.argv[2])), pathlib.Path(sys.argv[3]), set(sys.argv[4:])
todo = {c["name"]: set(c["todo"]) for t in [labs / "hdr/lab.toml", labs / "hdr/hidden.toml"] if t.exists()
        for c in tomllib.loads(t.read_text())["case"]}
drawn = {c["name"] for l in untouched["labs"] for c in l["cases"] if "equals what the untouched stubs draw" in c["message"]}
cs = [c for l in r["labs"] if l["lab"] == "hdr" for c in l["cases"]]
assert done and cs, (done, len(cs))
bad = [(c["name"], c["verdict"], c["points"]) for c in cs
       if (c["verdict"] == "passed" and c["points"] == c["max_points"]) != (todo[c["name"]] <= done)
       or (c["verdict"] != "passed" and c["points"] != 0)]
assert not bad, f"credited other than the work done ({sorted(done)}): {bad}"
counted = sorted(n for n in drawn if n.startswith("hdr.") and todo[n] <= done)
held = [c for c in cs if c["name"] in drawn and not todo[c["name"]] <= done]
assert counted and held, f"the stubs pass no case of the tasks done ({counted}) or of those left ({held})"
for c in held:
    left = sorted(todo[c["name"]] - done)
    assert c["verdict"] == "not attempted" and f"a case of {left[0]} that the stubs fail (" in c["message"], c
print(f"partial_hdr: {sum(c['points'] for c in cs)} points for {sorted(done)}; counted though the stubs pass them:",
      " ".join(counted), "; held back:", " ".join(c["name"] for c in held))
PY
}

# The grader's trusted builds (its framework, the solutions) compile each file
# of theirs with the command of the build that made gfx-grade (its -Werror
# included), so that ccache has every object from that build: those under
# PREFIX in WORK_BUILD, at least LEAST of them, compiled as in gfx-grade's build
# but for paths inside each build folder (pipeline's generated header: those
# two files miss ccache).
same_compile_commands() {  # same_compile_commands WORK_BUILD PREFIX LEAST
    python3 - "$(dirname "$(dirname "$grader")")" "$@" <<'PY'
import json, sys
own, work, prefix, least = sys.argv[1], sys.argv[2], sys.argv[3], int(sys.argv[4])
def commands(d):
    return {e["file"]: e["command"].replace(d + "/", "BUILD/") for e in json.load(open(d + "/compile_commands.json"))}
built, theirs = commands(own), commands(work)
files = sorted(f for f in theirs if f.startswith(prefix) and f.endswith(".cpp"))
assert len(files) >= least, f"only {len(files)} files under {prefix} in {work}"
bad = [f for f in files if built.get(f) != theirs[f]]
assert not bad, f"{len(bad)} compiled otherwise than in {own}, {bad[0]}:\n  {work}: {theirs[bad[0]]}\n  {own}: {built.get(bad[0])}"
PY
}

# A copy of the fixture solution with one function wrong.
one_wrong() {
    mkdir -p "$1/fixture"
    sed 's/color.r \* tint, color.g \* tint/color.r * tint * 0.5f, color.g * tint/' \
        "$src/tests/fixture_lab/solutions/fixture/shade.cpp" >"$1/fixture/shade.cpp"
    grep -q '0.5f, color.g' "$1/fixture/shade.cpp" || fail "could not plant the bug"
}

case $check in
framework)
    # The setup of the tests that grade in a work folder of their own
    # (tests/robustness.cmake): the framework built here first, so that their
    # build of it, the same commands, finds every object in ccache. Started
    # together, as ctest did, the two folders compiled it twice.
    cp -r "$src/tests/fixture_lab/labs" "$tmp/framework_setup"
    "$grader" grade "$tmp/framework_setup" "${fixture[@]}" --case fixture.shade.gradient --out "$tmp/out" \
        >"$tmp/log" 2>&1
    rc=$?; [[ $rc == 0 || $rc == 1 ]] || { cat "$tmp/log"; fail "grading the stubs exited $rc"; }
    [[ -s $work/framework/framework/libgfx_framework.a ]] || fail "no framework library in $work/framework"
    same_compile_commands "$work/framework" "$src/framework/src/" 10 || fail "the framework is not compiled as in gfx-grade's build"
    ;;
fixture_solutions)
    "$grader" grade "$src/tests/fixture_lab/solutions" "${fixture[@]}" --out "$tmp/out" >"$tmp/log" 2>&1
    rc=$?; [[ $rc == 0 ]] || { cat "$tmp/log"; fail "grading the solution exited $rc"; }
    json 'assert r["labs"][0]["cases"] and all(c["verdict"]=="passed" for l in r["labs"] for c in l["cases"]), r' "$tmp/out/report.json" || fail "not all passed"
    json 's=sum(c["points"] for l in r["labs"] for c in l["cases"]); assert s==8, s' "$tmp/out/report.json" || fail "not full points"
    for f in report.html junit.xml results.json; do [[ -s $tmp/out/$f ]] || fail "no $f"; done
    json 'assert r["score"]==8 and len(r["tests"])==5, r' "$tmp/out/results.json" || fail "bad results.json"
    grep -q "fixture.shade.gradient" "$tmp/log" || fail "terminal table lacks the cases"
    xmllint --noout --schema "$src/tests/report/junit.xsd" "$tmp/out/junit.xml" || fail "junit.xml does not validate"
    # A copy of the same labs elsewhere (a release, a second checkout) compiles
    # no given code again: the grader finds its build by the labs' content
    # (pipeline/source_tree.h), not by the labs folder's path.
    given=$(grep -l -- "-DGFX_LABS=fixture\$" "$work"/given/*/gfx-grade-configure.txt | xargs -r dirname)
    [[ -n $given && -n $(find $given -name '*.o' | head -1) ]] || fail "no prebuilt given code of the fixture in $work/given"
    cp -r "$src/tests/fixture_lab" "$tmp/copied-lab" && touch "$tmp/before-copy"
    "$grader" grade "$src/tests/fixture_lab/solutions" --labs-root "$tmp/copied-lab/labs" \
        --solutions "$tmp/copied-lab/solutions" --work "$work" "${unsandboxed[@]}" --out "$tmp/copied" >"$tmp/log" 2>&1
    rc=$?; [[ $rc == 0 ]] || { cat "$tmp/log"; fail "grading with a copy of the labs exited $rc"; }
    objs=$(find $given "$work"/given "$work"/shared-build -path '*fixture*' -name '*.o' -newer "$tmp/before-copy" | head -3)
    [[ -z $objs ]] || fail "grading with a copy of the labs compiled the given code again: $objs"
    # The student file's compile finds the lab's header precompiled (pipeline/build_script.h).
    ls "$work"/shared-build/*/pch/fixture/shade.h.gch >/dev/null 2>&1 || fail "no precompiled shade.h in $work/shared-build"
    ;;
fixture_unsandboxed)
    # Fail closed: where bubblewrap cannot run (forced off here, as
    # GFX_SANDBOX=rlimits does), grade and batch refuse, exit 3, and write no
    # report; doctor says why. --unsandboxed grades, and every report says so.
    no_bwrap() { GFX_SANDBOX=rlimits "$grader" "$@"; }
    no_bwrap doctor >"$tmp/doctor" 2>&1
    rc=$?; [[ $rc == 3 ]] || { cat "$tmp/doctor"; fail "doctor without bubblewrap exited $rc, expected 3"; }
    grep -q "^bubblewrap *NO" "$tmp/doctor" || { cat "$tmp/doctor"; fail "doctor does not say bubblewrap is off"; }
    no_bwrap grade "$src/tests/fixture_lab/solutions" "${fixture[@]}" --out "$tmp/refused" >"$tmp/log" 2>&1
    rc=$?; [[ $rc == 3 ]] || { cat "$tmp/log"; fail "grading without isolation exited $rc, expected 3"; }
    grep -q "refusing to grade.*--unsandboxed" "$tmp/log" || { cat "$tmp/log"; fail "the refusal does not say why and what to do"; }
    [[ ! -e $tmp/refused/report.json ]] || fail "a refused grading wrote a report"
    mkdir -p "$tmp/class" && cp -r "$src/tests/fixture_lab/solutions" "$tmp/class/alice"
    no_bwrap batch "$tmp/class" "${fixture[@]}" --out "$tmp/refused-batch" >"$tmp/log" 2>&1
    rc=$?; [[ $rc == 3 ]] || { cat "$tmp/log"; fail "batch without isolation exited $rc, expected 3"; }
    # The control: the same grading with --unsandboxed goes on, says so everywhere.
    no_bwrap grade "$src/tests/fixture_lab/solutions" "${fixture[@]}" --unsandboxed --out "$tmp/out" >"$tmp/log" 2>&1
    rc=$?; [[ $rc == 0 ]] || { cat "$tmp/log"; fail "grading --unsandboxed exited $rc"; }
    json 'assert r["unsandboxed"] is True and r["sandbox"].startswith("UNSANDBOXED"), r["sandbox"]' "$tmp/out/report.json" || fail "report.json does not say unsandboxed"
    grep -q "^UNSANDBOXED" "$tmp/log" || fail "the terminal report does not say unsandboxed"
    grep -q 'class="unsandboxed"' "$tmp/out/report.html" || fail "report.html does not say unsandboxed"
    grep -q "UNSANDBOXED" "$tmp/out/junit.xml" || fail "junit.xml does not say unsandboxed"
    # Where bubblewrap works, doctor says so and exits 0.
    if [[ ${#unsandboxed[@]} == 0 ]]; then
        "$grader" doctor >"$tmp/doctor" 2>&1 || { cat "$tmp/doctor"; fail "doctor exited $? where bubblewrap works"; }
        grep -q "^network isolation *yes" "$tmp/doctor" || { cat "$tmp/doctor"; fail "doctor: no network isolation"; }
    fi
    ;;
fixture_stubs)
    "$grader" grade "$src/tests/fixture_lab/labs" "${fixture[@]}" --out "$tmp/out" >"$tmp/log" 2>&1
    rc=$?; [[ $rc == 1 ]] || { cat "$tmp/log"; fail "grading the stubs exited $rc, expected 1"; }
    json 'cs=[c for l in r["labs"] for c in l["cases"]]; assert len(cs)==5 and all(c["verdict"]=="not attempted" and c["points"]==0 for c in cs), cs' "$tmp/out/report.json" || fail "stubs not 'not attempted'"
    json 'cs={c["name"]:c["todos"] for l in r["labs"] for c in l["cases"]}; assert cs["fixture.shade.gradient"]==["fixture.shade"], cs' "$tmp/out/report.json" || fail "stub names not reported"
    ;;
fixture_one_wrong)
    one_wrong "$tmp/sub"
    "$grader" grade "$tmp/sub" "${fixture[@]}" --out "$tmp/out" >"$tmp/log" 2>&1
    rc=$?; [[ $rc == 1 ]] || { cat "$tmp/log"; fail "exited $rc, expected 1"; }
    json 'v={c["name"]:c["verdict"] for l in r["labs"] for c in l["cases"]}; assert v=={"fixture.shade.gradient":"passed","fixture.shade.wide":"passed","fixture.shade.float":"passed","fixture.tint.half":"wrong","fixture.tint.hidden":"wrong"}, v' "$tmp/out/report.json" || fail "wrong verdicts"
    json 's=sum(c["points"] for l in r["labs"] for c in l["cases"]); assert s==4, s' "$tmp/out/report.json" || fail "wrong score"
    json 'c=[c for l in r["labs"] for c in l["cases"] if c["name"]=="fixture.tint.half"][0]; w=c["metrics"]["worst"]; assert w and w[0]["error"]>0, c' "$tmp/out/report.json" || fail "no worst pixels"
    [[ -s $tmp/out/fixture/fixture.tint.half/heatmap.png ]] || fail "no heat map"
    # The graded quantity first, FLIP second; the pixel in window coordinates
    # (y up) with its image row in brackets, once; what kind the wrong pixels are.
    json 'c=[c for l in r["labs"] for c in l["cases"] if c["name"]=="fixture.tint.half"][0]; assert c["heatmap_image"].endswith("heatmap.png") and c["flip_image"].endswith("flip.png") and c["tolerance"]==c["tolerance"], c' "$tmp/out/report.json" || fail "no error map and FLIP map"
    [[ -s $tmp/out/fixture/fixture.tint.half/flip.png ]] || fail "no FLIP map"
    json 'import re; c=[c for l in r["labs"] for c in l["cases"] if c["name"]=="fixture.tint.half"][0]; m=c["message"]; assert re.search(r"worst pixel \(\d+, \d+\) \[row \d+\]: off by", m) and m.count("row")==1 and "of a wrong value" in m, m' "$tmp/out/report.json" || fail "the message does not name the pixel in window coordinates, or the kind"
    grep -q "error over the tolerance" "$tmp/out/report.html" || fail "report.html does not show the error map"
    xmllint --noout --schema "$src/tests/report/junit.xsd" "$tmp/out/junit.xml" || fail "junit.xml does not validate"
    grep -q '<failure' "$tmp/out/junit.xml" || fail "junit.xml has no failure for the wrong cases"
    grep -q "fixture.tint.half" "$tmp/out/report.html" || fail "report does not show the case"
    ;;
fixture_compile_error)
    mkdir -p "$tmp/sub/fixture"
    printf '#include "shade.h"\nthis is not C++;\n' >"$tmp/sub/fixture/shade.cpp"
    "$grader" grade "$tmp/sub" "${fixture[@]}" --out "$tmp/out" >"$tmp/log" 2>&1
    rc=$?; [[ $rc == 1 ]] || { cat "$tmp/log"; fail "exited $rc, expected 1"; }
    json 'l=r["labs"][0]; assert not l["build_ok"] and "error" in l["build_log"] and all(c["verdict"]=="build failed" for c in l["cases"]), l' "$tmp/out/report.json" || fail "no build failure with the compiler's message"
    # Under the student's own file name, not its path in the grader's work folder.
    json 'import re; l=r["labs"][0]["build_log"]; assert re.search(r"^fixture/shade\.cpp:2:\d+: error", l, re.M), l' "$tmp/out/report.json" || fail "the compiler's message does not name fixture/shade.cpp:2"
    # Once per lab, its first error alone: not under every case, no ninja lines.
    json 'e=r["labs"][0]["build_error"]; assert e.startswith("fixture/shade.cpp:2:") and "[1/" not in e and "FAILED" not in e, e' "$tmp/out/report.json" || fail "no first error"
    [[ $(grep -c "shade.cpp:2:" "$tmp/log") == 1 ]] || { cat "$tmp/log"; fail "the terminal does not show the first error exactly once"; }
    ! grep -q "Building CXX" "$tmp/log" || fail "the terminal shows ninja's lines"
    ;;
fixture_missing_file)
    # A copy of the repository whose student file has another name: the
    # verdict "missing file" with the path looked for, in the repository's labs/.
    mkdir -p "$tmp/sub/labs/fixture" "$tmp/sub/framework"
    touch "$tmp/sub/CMakeLists.txt" "$tmp/sub/labs/fixture/shade_v2.cpp"
    "$grader" grade "$tmp/sub" "${fixture[@]}" --out "$tmp/out" >"$tmp/log" 2>&1
    rc=$?; [[ $rc == 1 ]] || { cat "$tmp/log"; fail "exited $rc, expected 1"; }
    json 'l=r["labs"][0]; assert not l["build_ok"] and l["missing_file"]=="labs/fixture/shade.cpp" and "looked for" in l["build_log"], l' "$tmp/out/report.json" || fail "missing file not named"
    json 'assert all(c["verdict"]=="missing file" for l in r["labs"] for c in l["cases"]), r' "$tmp/out/report.json" || fail "not the verdict missing file"
    grep -q "missing file labs/fixture/shade.cpp (looked for $tmp/sub/labs/fixture/shade.cpp)" "$tmp/log" || { cat "$tmp/log"; fail "the terminal does not name the path looked for"; }
    # The same copy of the repository with the file in place is found and graded.
    cp "$src/tests/fixture_lab/solutions/fixture/shade.cpp" "$tmp/sub/labs/fixture/shade.cpp"
    "$grader" grade "$tmp/sub" "${fixture[@]}" --case fixture.shade.gradient --out "$tmp/out2" >"$tmp/log" 2>&1
    rc=$?; [[ $rc == 0 ]] || { cat "$tmp/log"; fail "a copy of the repository exited $rc, expected 0"; }
    grep -q "submission a copy of the repository (its labs/)" "$tmp/log" || { cat "$tmp/log"; fail "the layout is not named"; }
    ;;
fixture_golden)
    "$grader" bless "${fixture[@]}" --references "$tmp/ref" >"$tmp/log" 2>&1 || { cat "$tmp/log"; fail "bless failed"; }
    [[ -s $tmp/ref/fixture/fixture.tint.half.png && -s $tmp/ref/fixture/MANIFEST.json ]] || fail "bless wrote no goldens"
    "$grader" bless --check "${fixture[@]}" --references "$tmp/ref" >"$tmp/log" 2>&1 || { cat "$tmp/log"; fail "bless --check failed on fresh goldens"; }
    "$grader" grade "$src/tests/fixture_lab/solutions" --golden --references "$tmp/ref" "${fixture[@]}" --out "$tmp/out" >"$tmp/log" 2>&1 \
        || { cat "$tmp/log"; fail "the solution does not pass against its goldens"; }
    one_wrong "$tmp/sub"
    "$grader" grade "$tmp/sub" --golden --references "$tmp/ref" "${fixture[@]}" --out "$tmp/out2" >"$tmp/log" 2>&1
    [[ $? == 1 ]] || fail "a wrong submission passed against the goldens"
    # A broken reference (one golden corrupt, one missing) is the grader's
    # fault: "grader error" and exit 3, never the student's "wrong".
    cp -r "$tmp/ref" "$tmp/broken"
    printf 'not a png' >"$tmp/broken/fixture/fixture.shade.wide.png"
    rm "$tmp/broken/fixture/fixture.shade.gradient.png"
    "$grader" grade "$src/tests/fixture_lab/solutions" --golden --references "$tmp/broken" "${fixture[@]}" --out "$tmp/out3" >"$tmp/log" 2>&1
    rc=$?; [[ $rc == 3 ]] || { cat "$tmp/log"; fail "a broken reference exited $rc, expected 3"; }
    json 'v={c["name"]:c["verdict"] for l in r["labs"] for c in l["cases"]}; assert v["fixture.shade.wide"]==v["fixture.shade.gradient"]=="grader error" and v["fixture.tint.half"]=="passed", v' "$tmp/out3/report.json" || fail "a broken reference was not a grader error"
    cp "$tmp/ref/fixture/fixture.shade.wide.png" "$tmp/ref/fixture/fixture.tint.half.png"
    "$grader" bless --check "${fixture[@]}" --references "$tmp/ref" >"$tmp/log" 2>&1
    [[ $? == 1 ]] || fail "bless --check missed a changed golden"
    grep -q "differs: fixture/fixture.tint.half.png" "$tmp/log" || fail "bless --check does not name the image"
    ;;
fixture_batch)
    mkdir -p "$tmp/class"
    cp -r "$src/tests/fixture_lab/solutions" "$tmp/class/alice"
    cp -r "$src/tests/fixture_lab/labs" "$tmp/class/bob"
    one_wrong "$tmp/carol"
    tar -C "$tmp/carol" -czf "$tmp/class/carol.tar.gz" fixture
    # A corrupt archive: rejected, with the reason, and still a row.
    printf 'not a gzip stream' >"$tmp/class/dave.tar.gz"
    # 1: students failed (bob's stubs, carol's bug, dave's archive); 0 would be all passed, 3 a grader fault.
    "$grader" batch "$tmp/class" "${fixture[@]}" -j 2 --out "$tmp/all" >"$tmp/log" 2>&1
    rc=$?; [[ $rc == 1 ]] || { cat "$tmp/log"; fail "batch exited $rc, expected 1"; }
    python3 - "$tmp/all/class.csv" <<'PY' || fail "bad class summary"
import csv, sys
rows = {r["submission"]: r for r in csv.DictReader(open(sys.argv[1], newline=""))}
assert set(rows) == {"alice", "bob", "carol", "dave"}, rows
assert float(rows["alice"]["score"]) == 8 and float(rows["bob"]["score"]) == 0 and float(rows["carol"]["score"]) == 4, rows
assert rows["dave"]["status"] == "rejected" and "dave.tar.gz" in rows["dave"]["note"], rows["dave"]
assert float(rows["dave"]["score"]) == 0 and rows["alice"]["status"] == "graded", rows
PY
    # carol's archive, graded above from its unpacked tree (4 points), is
    # not kept unpacked in the work folder once graded.
    unpacked=$work/unpacked/$(python3 -c 'import hashlib, sys; print(hashlib.sha256(sys.argv[1].encode()).hexdigest()[:16])' "$tmp/class/carol.tar.gz")
    [[ ! -e $unpacked ]] || fail "carol's archive stays unpacked in $unpacked"
    # A submission named like the class summary is rejected, and the summary
    # still written (the control: tests/batch_test.cpp).
    mkdir -p "$tmp/clash" && cp -r "$src/tests/fixture_lab/solutions" "$tmp/clash/class.html"
    "$grader" batch "$tmp/clash" "${fixture[@]}" --out "$tmp/clash-out" >"$tmp/log" 2>&1
    rc=$?; [[ $rc == 1 ]] || { cat "$tmp/log"; fail "a batch with a rejected submission exited $rc"; }
    grep -q "rejected: a submission may not be named class.html" "$tmp/log" || { cat "$tmp/log"; fail "class.html not rejected"; }
    [[ -f $tmp/clash-out/class.html && -f $tmp/clash-out/class.csv ]] || fail "the class summary was not written"
    grep -q '^class.html,0,0,.*,rejected,' "$tmp/clash-out/class.csv" || { cat "$tmp/clash-out/class.csv"; fail "class.html has no rejected row"; }
    # Resume: a finished submission is not graded again.
    rm -rf "$tmp/all/bob"
    "$grader" batch "$tmp/class" "${fixture[@]}" --out "$tmp/all" >"$tmp/log" 2>&1
    [[ $? == 1 ]] || fail "resume failed"
    grep -q "3 resumed" "$tmp/log" || { cat "$tmp/log"; fail "did not resume"; }
    [[ -s $tmp/all/bob/report.json ]] || fail "bob not regraded"
    # Shards and merge give the same class summary.
    "$grader" batch "$tmp/class" "${fixture[@]}" --shard 1/2 --out "$tmp/s1" >/dev/null 2>&1
    [[ $? == 1 ]] || fail "shard 1"
    "$grader" batch "$tmp/class" "${fixture[@]}" --shard 2/2 --out "$tmp/s2" >/dev/null 2>&1
    [[ $? == 1 ]] || fail "shard 2"
    n1=$(ls "$tmp/s1" | grep -vc '^class'); n2=$(ls "$tmp/s2" | grep -vc '^class')
    [[ $((n1 + n2)) == 4 && $n1 -ge 1 && $n2 -ge 1 ]] || fail "shards split $n1 + $n2"
    "$grader" merge "$tmp/s1" "$tmp/s2" --out "$tmp/merged" >/dev/null 2>&1 || fail "merge failed"
    cut -d, -f1-3 "$tmp/all/class.csv" >"$tmp/a.csv"; cut -d, -f1-3 "$tmp/merged/class.csv" >"$tmp/b.csv"
    diff "$tmp/a.csv" "$tmp/b.csv" || fail "merged summary differs from the whole run"
    ;;
bad_input)
    "$grader" grade /no/such/tree "${fixture[@]}" --out "$tmp/out" >"$tmp/log" 2>&1; rc=$?
    [[ $rc == 1 || $rc == 2 ]] || fail "missing submission exited $rc"
    "$grader" grade "$src/tests/fixture_lab/solutions" --lab nope "${fixture[@]}" --out "$tmp/out" >"$tmp/log" 2>&1
    [[ $? == 2 ]] && grep -q "nope" "$tmp/log" || fail "unknown lab not refused"
    "$grader" batch "$tmp" --shard 3/2 "${fixture[@]}" --out "$tmp/out" >"$tmp/log" 2>&1
    [[ $? == 2 ]] || fail "bad shard not refused"
    "$grader" --no-such-flag >"$tmp/log" 2>&1
    [[ $? == 2 ]] || fail "unknown flag not refused"
    "$grader" grade "$src/tests/fixture_lab/solutions" --cuda maybe "${fixture[@]}" --out "$tmp/out" >"$tmp/log" 2>&1
    [[ $? == 2 ]] && grep -q "cuda" "$tmp/log" || fail "a bad --cuda not refused"
    ;;
labs_not_attempted)
    # One batch: the untouched stubs and the stubs with their markers gone
    # (and, with solutions, one task of hdr done), so that the builds and the
    # stubs' runs are shared.
    class=$tmp/class
    untouched_stubs "$src/labs" "$class/untouched_stubs" || fail "could not make the untouched_stubs fixture"
    for how in redefined deleted; do
        python3 "$src/tests/stub_fixtures.py" marker_$how "$src/labs" "$class/stub_marker_$how" ||
            fail "could not make the stub_marker_$how fixture"
    done
    if [[ -d $src/solutions ]]; then
        done_tasks=$(python3 "$src/tests/stub_fixtures.py" partial "$src/labs" "$src/solutions" hdr lighting.cpp \
                     "$class/partial_hdr") || fail "could not make the partial_hdr fixture"
    fi
    "$grader" batch "$class" --work "$work" "${unsandboxed[@]}" --out "$tmp/out" >"$tmp/log" 2>&1
    rc=$?; [[ $rc == 1 ]] || { tail -40 "$tmp/log"; fail "grading the stubs exited $rc, expected 1"; }
    stubs_verdicts "$tmp/out/untouched_stubs/report.json" "$src/labs" || fail "a stub was not 'not attempted' (or a given case did not pass)"
    stubs_pass_control "$tmp/out/untouched_stubs/report.json" || fail "the control of untouched_stubs"
    for how in redefined deleted; do
        no_points "$tmp/out/stub_marker_$how/report.json" "$tmp/out/untouched_stubs/report.json" ||
            fail "stub_marker_$how scored (or its control failed)"
    done
    if [[ -d $src/solutions ]]; then
        # shellcheck disable=SC2086  # one task a word
        partial_credit "$tmp/out/partial_hdr/report.json" "$tmp/out/untouched_stubs/report.json" "$src/labs" $done_tasks ||
            fail "partial_hdr was not credited exactly for its work"
    fi
    # The stubs' build compiled their student files alone: the labs' given
    # code comes from the grader's one build of it (work/given/).
    objs=$(find "$work/submissions" -path '*/given-*' -name '*.o' -newer "$tmp" | head -3)
    [[ -z $objs ]] || fail "the stubs' build compiled the labs' given code: $objs"
    [[ -n $(find "$work/given" -path '*/given-*' -name '*.o' | head -1) ]] || fail "no prebuilt given code in $work/given"
    # Without a GPU (--cuda auto) no build compiles CUDA code: the julia lab's
    # CPU path renders its cases either way, and nvcc was a third of its build.
    if [[ ! -e /dev/nvidiactl ]]; then
        # The builds of labs/ (a work folder kept from before --cuda may hold
        # others): the given code's and the one that every submission's build
        # takes its commands from (work/shared-build/), reconfigured by each
        # grader run whose configure differs. The shared build is configured
        # from the grader's allowlisted copy of labs/ (work/source/HASH/labs).
        caches=$(grep -lE -- "-DGFX_LABS_ROOT=($src|$work/source/[0-9a-f]+)/labs\$" "$work"/{given,shared-build}/*/gfx-grade-configure.txt "$work"/shared-build/*/build/gfx-grade-configure.txt 2>/dev/null | sed 's|gfx-grade-configure.txt$|CMakeCache.txt|')
        [[ -n $caches ]] || fail "no build configured in $work"
        ! grep -l '^GFX_CUDA:BOOL=ON' $caches || fail "a build compiled CUDA on a machine without a GPU"
        grep -l '^GFX_CUDA:BOOL=OFF' $caches | grep -q /shared-build/ || fail "the stubs' build was not configured without CUDA"
    fi
    ;;
labs_feedback)
    # Mistakes of the kind students make, on the real labs (issue 11), graded
    # with every lab selected so that the solutions' and the given code's
    # builds are solutions_full's and labs_not_attempted's.
    mkdir -p "$tmp/sub/zbuffer" "$tmp/sub/scanline"
    # The depth clear with width and height swapped: right on square images,
    # out of bounds on the others.
    python3 - "$src/solutions/zbuffer/zbuffer.cpp" "$tmp/sub/zbuffer/zbuffer.cpp" <<'PY' || fail "could not plant the swapped clear"
import sys
s = open(sys.argv[1]).read()
old = "    std::fill(depth.values().begin(), depth.values().end(), far_depth);\n"
assert old in s
s = s.replace(old, "    for (int y = 0; y < depth.width(); ++y)\n        for (int x = 0; x < depth.height(); ++x) depth.at(x, y) = far_depth;\n")
open(sys.argv[2], "w").write(s)
PY
    # Colour interpolation a little off (up to 4 of 255), and no column clipping.
    python3 - "$src/solutions/scanline/scanline.cpp" "$tmp/sub/scanline/scanline.cpp" <<'PY' || fail "could not plant the scanline mistakes"
import re, sys
s = open(sys.argv[1]).read()
old = "return {fa.r + tf * (fb.r - fa.r), fa.g + tf * (fb.g - fa.g), fa.b + tf * (fb.b - fa.b)};"
assert old in s
new = s.replace(old, "const float k = 253.0f / 255.0f;\n    return {fa.r + tf * (fb.r - fa.r) * k, fa.g + tf * (fb.g - fa.g) * k, fa.b + tf * (fb.b - fa.b) * k};")
new = new.replace("std::max(std::ceil(left.x), 0.0)", "std::ceil(left.x)").replace("std::min(std::ceil(right.x), width)", "std::ceil(right.x)")
assert new.count("253.0f") == 1 and "std::ceil(right.x);" in new, "pattern not found"
open(sys.argv[2], "w").write(new)
PY
    "$grader" grade "$tmp/sub" --work "$work" --case zbuffer.clear_depth --case scanline.interpolate.smooth \
        --case scanline.arbitrary.offscreen --out "$tmp/out" >"$tmp/log" 2>&1
    rc=$?; [[ $rc == 1 ]] || { tail -60 "$tmp/log"; fail "exited $rc, expected 1"; }
    python3 - "$tmp/out/report.json" <<'PY' || { cat "$tmp/log"; fail "the feedback on the planted mistakes is wrong"; }
import json, re, sys
r = json.load(open(sys.argv[1]))
c = {c["name"]: c for l in r["labs"] for c in l["cases"]}
# The square case passes; the non-square one crashes, on the standard
# library's assertion, and the sanitizers' rerun names the student's line.
assert c["zbuffer.clear_depth.cleared"]["verdict"] == "passed", c["zbuffer.clear_depth.cleared"]
# (Found by its verdict, not named: it is a hidden case, and the release
# refuses any file that names one.)
crashed = [v for k, v in c.items() if k.startswith("zbuffer.clear_depth.") and v["verdict"] == "crashed"]
assert crashed, {k: v["verdict"] for k, v in c.items()}
odd = crashed[0]
assert "Assertion" in odd["stderr_tail"], odd["stderr_tail"]
d = odd["diagnosis"]
assert "heap-buffer-overflow" in d and re.search(r"clear_depth.* zbuffer/zbuffer\.cpp:\d+", d), d
# Off by 4 over a tolerance of 1: wrong value pixels, named in window coordinates.
s = c["scanline.interpolate.smooth"]
assert s["verdict"] == "wrong" and 2 <= s["metrics"]["max_error"] <= 8, s
assert s["metrics"]["wrong_value_pixels"] > 0 and s["metrics"]["missing_pixels"] == 0, s["metrics"]
assert re.search(r"of a wrong value; worst pixel \(\d+, \d+\) \[row \d+\]: off by \d", s["message"]), s["message"]
assert s["heatmap_image"] and s["flip_image"], s
# The writes outside the image: the lab's note.
o = c["scanline.arbitrary.offscreen"]
assert any("outside the 64x64 image" in n for n in o["notes"]), o
PY
    grep -q "stderr: .*Assertion" "$tmp/log" || fail "the terminal does not show the crash's stderr"
    grep -q "heap-buffer-overflow" "$tmp/log" || fail "the terminal does not show the sanitizer's error"
    grep -q "note: .* outside the 64x64 image" "$tmp/log" || fail "the terminal does not show the lab's note"
    ;;
solutions_full)
    "$grader" grade "$src/solutions" --work "$work" "${unsandboxed[@]}" --out "$tmp/out" >"$tmp/log" 2>&1
    rc=$?; [[ $rc == 0 ]] || { tail -60 "$tmp/log"; fail "grading solutions/ exited $rc, expected 0"; }
    builds=$(grep -l -- "-DGFX_SOLUTIONS_ROOT=$src/solutions\$" "$work"/solutions/*/build/gfx-grade-configure.txt | xargs -r dirname)
    [[ -n $builds ]] || fail "no build of $src/solutions in $work/solutions"
    for b in $builds; do
        same_compile_commands "$b" "$src/solutions/" "$(ls "$src"/solutions/*/*.cpp | wc -l)" || fail "the solutions are not compiled as in gfx-grade's build"
    done
    ;;
bless_check)
    "$grader" bless --check --work "$work" >"$tmp/log" 2>&1 || { cat "$tmp/log"; fail "the solutions do not reproduce the golden images"; }
    ;;
release_contents)
    # What the release holds (tests/release_check.py; seconds, no build): no
    # solution file or function body, no hidden case, every handout image.
    "$grader" release "$tmp/release" --work "$work" --quiet >"$tmp/log" 2>&1 || { cat "$tmp/log"; fail "release failed"; }
    python3 "$src/tests/release_check.py" "$src" "$tmp/release" >"$tmp/log" 2>&1 || { cat "$tmp/log"; fail "the release leaks"; }
    # Each finding, planted at once in the same release, is reported.
    r=$tmp/release
    cp "$src/solutions/transparency/composite.cpp" "$r/labs/transparency/composite.cpp"
    sed 's/^/ /' "$src/solutions/zbuffer/zbuffer.cpp" >"$r/labs/zbuffer/given_copy.h"
    awk '/^TEST_CASE/,0' "$src/tests/transparency_test.cpp" | sed 's/^/  /' >"$r/tests/image_extra.cpp"
    cp "$src/labs/scanline/hidden.toml" "$r/labs/scanline/hidden.toml"
    secret=$(python3 -c 'import sys,tomllib; print(tomllib.load(open(sys.argv[1],"rb"))["case"][0]["name"])' "$src/labs/pipeline/hidden.toml")
    echo "Try $secret." >>"$r/docs/design.md"
    # A hidden case's two parameters that no visible case of its lab uses, in its handout.
    read -r plab pcase pparams < <(python3 - "$src/labs" <<'PY'
import pathlib, sys, tomllib
for h in sorted(pathlib.Path(sys.argv[1]).glob("*/hidden.toml")):
    seen = {(k, str(v)) for c in tomllib.loads((h.parent / "lab.toml").read_text()).get("case", [])
            for k, v in c.get("params", {}).items()}
    for c in tomllib.loads(h.read_text())["case"]:
        pairs = [f"{k} = {v}" for k, v in c.get("params", {}).items()
                 if (k, str(v)) not in seen and not isinstance(v, (bool, str))]
        if len(pairs) >= 2:
            sys.exit(print(h.parent.name, c["name"], ", ".join(pairs[:2])))
PY
)
    [[ -n $pcase ]] || fail "no hidden case with two parameters of its own"
    echo "The last case: $pparams." >>"$r/labs/$plab/README.md"
    echo '![](images/no_such.png)' >>"$r/labs/hdr/README.md"
    echo 'See [the bench](../../bench/tissue/README.md).' >>"$r/labs/tissue/README.md"
    echo '      - run: echo not linted' >>"$r/.github/workflows/grade.yml"
    python3 "$src/tests/release_check.py" "$src" "$r" >"$tmp/log" 2>&1 && { cat "$tmp/log"; fail "planted leaks passed"; }
    for expected in "labs/transparency/composite.cpp: a copy of solutions/transparency/composite.cpp" \
                    "labs/zbuffer/given_copy.h: holds a function body of solutions/zbuffer/zbuffer.cpp" \
                    "tests/image_extra.cpp: holds a function body of tests/transparency_test.cpp" \
                    "labs/scanline/hidden.toml released" "docs/design.md: names hidden case $secret" \
                    "labs/$plab/README.md: states the parameters of hidden case $pcase" \
                    "labs/hdr/README.md: image images/no_such.png is not in the release" \
                    "labs/tissue/README.md: link ../../bench/tissue/README.md is not in the release" \
                    ".github/workflows/grade.yml: not tools/ci/student-workflow.yml"; do
        grep -qF "FAIL: $expected" "$tmp/log" || { cat "$tmp/log"; fail "not reported: $expected"; }
    done
    ;;
release)
    "$grader" release "$tmp/release" --work "$work" >"$tmp/log" 2>&1 || { cat "$tmp/log"; fail "release failed"; }
    [[ ! -e $tmp/release/solutions ]] || fail "solutions/ released"
    [[ -f $tmp/release/labs/scanline/lab.toml ]] || fail "labs missing from the release"
    # What the release does not change needs no second build: its build files,
    # framework and grader are the repository's own, and so is every file that
    # the repository's build compiled gfx-grade and the framework from (a
    # header outside those folders included), so they compile as they did.
    python3 - "$src" "$tmp/release" "$(dirname "$(dirname "$grader")")" <<'PY' || fail "the release changed or lacks what its grader and framework are built from"
import filecmp, pathlib, subprocess, sys
src, rel, build = (pathlib.Path(a).resolve() for a in sys.argv[1:4])
shared = ["CMakeLists.txt", "CMakePresets.json", "cmake", "framework", "grader"]
try:
    listed = subprocess.run(["git", "-C", str(src), "ls-files", "-z", "--cached", "--others", "--exclude-standard",
                             "--", *shared], check=True, capture_output=True).stdout.decode().split("\0")
    files = {f for f in listed if f and (src / f).is_file()}
except (OSError, subprocess.CalledProcessError):  # not a git checkout
    files = {str(p.relative_to(src)) for d in shared for p in [src / d, *(src / d).rglob("*")] if p.is_file()}
# The compilers' record of what each object of the grader and the framework read.
deps = subprocess.run(["ninja", "-C", str(build), "-t", "deps"], check=True, capture_output=True, text=True).stdout
objects = 0
reading = False
for line in deps.splitlines():
    if line and not line[0].isspace():
        reading = "/gfx_framework.dir/" in line or line.startswith("grader/")
        objects += reading
    elif reading and line.strip():
        p = (build / line.strip()).resolve()
        if p.is_relative_to(src) and not p.is_relative_to(build):
            files.add(str(p.relative_to(src)))
assert objects >= 10, f"only {objects} objects of the grader and framework in {build}'s ninja deps"
bad = [f for f in sorted(files) if not (rel / f).is_file() or not filecmp.cmp(src / f, rel / f, shallow=False)]
extra = [str(p.relative_to(rel)) for d in shared for p in [rel / d, *(rel / d).rglob("*")]
         if p.is_file() and str(p.relative_to(rel)) not in files]
assert not bad and not extra, f"changed or missing in the release: {bad[:10]}; only in the release: {extra[:10]}"
PY
    # The students' repository: the release committed as it is (its
    # .gitignore applies), and a clone of that commit as the workflow's checkout.
    c=$tmp/checkout
    git -C "$tmp/release" init -q && git -C "$tmp/release" add -A &&
        git -C "$tmp/release" -c user.name=gfxlabs -c user.email=gfxlabs@localhost commit -qm release &&
        git clone -q "$tmp/release" "$c" || fail "could not commit and clone the release"
    # Its workflow's steps run there as a runner runs them (tests/workflow_run.py:
    # each step's shell, env and folder; the junit and upload steps' files
    # checked), with stand-ins for what a test must not do. Install packages:
    # tools/setup.sh installs nothing where they are there, and apt-get and sudo
    # refuse. Compile the release's gfx-grade again: its sources and build files
    # are the repository's byte for byte (checked above), so this build's
    # gfx-grade stands in, given the checkout's labs and golden images (no
    # solutions) and the shared work folder, whose builds of the labs it reuses.
    mkdir -p "$tmp/bin" "$c/build/default/bin"
    for tool in apt-get sudo; do
        printf '#!/bin/sh\necho "grader.release: tools/setup.sh would install packages: install them first" >&2\nexit 1\n' >"$tmp/bin/$tool"
    done
    cat >"$tmp/bin/cmake" <<EOF
#!/usr/bin/env bash
# tools/grade.sh's build of gfx-grade in the checkout: its stand-in is there; any other target there is unexpected.
[[ \$1 == --build && \$2 -ef "$c/build/default" ]] || exec "$(command -v cmake)" "\$@"
[[ " \$* " == *" --target gfx-grade "* ]] && exit 0
echo "grader.release: unexpected build in the checkout: cmake \$*" >&2; exit 1
EOF
    cat >"$c/build/default/bin/gfx-grade" <<EOF
#!/usr/bin/env bash
command=\$1; shift
PATH="$PATH" exec "$grader" "\$command" --labs-root "$c/labs" --solutions "$c/solutions" --references "$c/assets/reference" \\
    --work "$work" "\$@"
EOF
    chmod +x "$tmp/bin"/* "$c/build/default/bin/gfx-grade"
    # Grading the stubs, the grade step exits 1 (a case did not pass: the job
    # fails, as it should); every other step 0, the junit and upload ones included.
    PATH="$tmp/bin:$PATH" python3 "$src/tests/workflow_check.py" run "$c/.github/workflows/grade.yml" "$c" --grade-exit 1 >"$tmp/log" 2>&1 ||
        { tail -40 "$tmp/log"; fail "the workflow's steps did not run as expected in the release"; }
    grep -q "step .* 'Install the packages': exit 0" "$tmp/log" || { cat "$tmp/log"; fail "tools/setup.sh did not run"; }
    xmllint --noout --schema "$src/tests/report/junit.xsd" "$c/grade-out/junit.xml" || fail "the workflow's junit.xml does not validate"
    [[ -s $c/grade-out/report.html ]] || fail "the workflow uploads no grade-out/report.html"
    # tools/grade.sh configured the release (its preset), its tests included,
    # without the labs' own tests that stayed behind (tests/CMakeLists.txt
    # finds the unit tests by glob).
    grep -q "^build tests/test-image " "$c/build/default/build.ninja" || fail "the release's tests were not configured"
    ! grep -qE "^build tests/test-(transparency|zbuffer) " "$c/build/default/build.ninja" || fail "the release configured a lab's own test"
    # Its labs (given code, stubs, manifests without the hidden cases) built
    # against the framework and graded against its goldens, every case "not attempted".
    stubs_verdicts "$c/grade-out/report.json" "$c/labs" || fail "release grading wrong"
    json 'assert not any(c["hidden"] for l in r["labs"] for c in l["cases"])' "$c/grade-out/report.json" || fail "the release graded a hidden case"
    json 'assert sorted(l["lab"] for l in r["labs"])==sorted(sys.argv[2].split()), r["labs"]' "$c/grade-out/report.json" "$(ls "$src/labs")" || fail "the release grading left out a lab"
    # Every case of the release's manifests graded, once.
    python3 - "$c/grade-out/report.json" "$c/labs" <<'PY' || fail "the release grading is not every case of its manifests"
import json, pathlib, sys, tomllib
graded = [c["name"] for l in json.load(open(sys.argv[1]))["labs"] for c in l["cases"]]
declared = {c["name"] for t in pathlib.Path(sys.argv[2]).glob("*/lab.toml") for c in tomllib.loads(t.read_text())["case"]}
assert len(graded) == len(set(graded)) and set(graded) == declared, (sorted(declared - set(graded)), sorted(set(graded) - declared))
PY
    ;;
*) fail "unknown check $check" ;;
esac
echo "ok: $check"
