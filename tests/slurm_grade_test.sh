#!/usr/bin/env bash
# tools/slurm-grade, tools/check-merge and tools/compare-classes without Slurm and
# without grading (a second): the sbatch command --dry-run prints, the job script
# each array task runs (with a stand-in gfx-grade: the shard it is given, the exit
# status it records), bad input, and the two checks each catching its fault beside a
# control that passes. The grading itself (shards merged equal one batch) is
# grader.fixture_batch's; a real Slurm run is docs/instructor.md's.
#
#   slurm_grade_test.sh SOURCE_DIR SCRATCH
set -euo pipefail
SRC=$1
T=$2
rm -rf "$T" && mkdir -p "$T/class/alice" "$T/class/bob" "$T/class/carol" "$T/class/.hidden-notes"
fail() { echo "FAIL: $1" >&2; exit 1; }
expect_rc() {  # expected-status what command...
    local want=$1 what=$2 rc=0
    shift 2
    "$@" >"$T/out" 2>&1 || rc=$?
    [[ $rc -eq $want ]] || { cat "$T/out" >&2; fail "$what: exit $rc, expected $want"; }
}

# --dry-run: the array over N tasks, each task's batch given its shard and folder.
expect_rc 0 "dry run" "$SRC/tools/slurm-grade" "$T/class" --out "$T/run" --shards 3 --dry-run -- --lab scanline
grep -q -- "^sbatch .*--array=0-2 " "$T/out" || fail "the sbatch command has no --array=0-2: $(tail -1 "$T/out")"
grep -q -- "--shard \"\$k/3\"" "$T/out" || fail "the job script does not give batch --shard K/3"
grep -q -- "--lab scanline" "$T/out" || fail "the batch flags after -- are not passed on"

# The job script, as task 1 of the array would run it: shard 2/3 into shard-2.
cat >"$T/fake-grade" <<'EOF'
#!/usr/bin/env bash
echo "$*" >"$FAKE_ARGS"
exit "$FAKE_RC"
EOF
chmod +x "$T/fake-grade"
"$SRC/tools/slurm-grade" "$T/class" --out "$T/run" --shards 3 --grade "$T/fake-grade" --dry-run >/dev/null
task() { SLURM_ARRAY_TASK_ID=1 SLURM_ARRAY_JOB_ID=7 SLURM_CPUS_PER_TASK=1 FAKE_ARGS="$T/args" FAKE_RC=$1 \
    bash "$T/run/slurm/shard.sh"; }
expect_rc 0 "a task whose batch found a student's failure" task 1
grep -q -- "--shard 2/3 .*--out $T/run/shards/shard-2 " "$T/args" || fail "task 1 did not grade shard 2/3 into shard-2: $(cat "$T/args")"
[[ "$(cut -d' ' -f1 "$T/run/slurm/task-1.status")" == 1 ]] || fail "task 1 did not record batch's exit 1"
expect_rc 3 "a task whose batch hit a grader fault" task 3
[[ "$(cut -d' ' -f1 "$T/run/slurm/task-1.status")" == 3 ]] || fail "task 1 did not record batch's exit 3"

# Bad input: one message, exit 2.
expect_rc 2 "--shards 0" "$SRC/tools/slurm-grade" "$T/class" --out "$T/run" --shards 0 --dry-run
expect_rc 2 "a missing class" "$SRC/tools/slurm-grade" "$T/nothing" --out "$T/run" --dry-run
expect_rc 2 "an unknown option" "$SRC/tools/slurm-grade" "$T/class" --out "$T/run" --shard 3 --dry-run
mkdir -p "$T/used" && touch "$T/used/keep"
expect_rc 2 "a state folder that holds something" "$SRC/tools/slurm-grade" "$T/class" --out "$T/run" --state "$T/used" --dry-run

# check-merge: a merge of every submission once passes; one lost, or one twice, fails.
csv() {  # folder submission...
    mkdir -p "$1"
    local dir=$1
    shift
    { echo "submission,score"; for s in "$@"; do echo "$s,1"; done; } >"$dir/class.csv"
}
csv "$T/m/s1" alice carol && csv "$T/m/s2" bob && csv "$T/m/good" alice bob carol
expect_rc 0 "check-merge on a whole merge" "$SRC/tools/check-merge" "$T/class" "$T/m/good" "$T/m/s1" "$T/m/s2"
csv "$T/m/lost" alice carol
expect_rc 1 "check-merge with a submission lost" "$SRC/tools/check-merge" "$T/class" "$T/m/lost" "$T/m/s1"
csv "$T/m/twice" alice bob carol bob && csv "$T/m/s3" bob
expect_rc 1 "check-merge with a submission twice" "$SRC/tools/check-merge" "$T/class" "$T/m/twice" "$T/m/s1" "$T/m/s2" "$T/m/s3"

# compare-classes: two outputs that differ in timings only are the same grades; a
# changed verdict is not.
report() {  # folder submission verdict seconds
    mkdir -p "$1/$2"
    printf '{"submission": "%s", "graded_at": "%s", "seconds": %s, "labs": [{"build_seconds": %s, "cases": [{"name": "c", "verdict": "%s", "student_seconds": %s}]}]}\n' \
        "$2" "2026-01-0$4" "$4" "$4" "$3" "$4" >"$1/$2/report.json"
    printf '<testsuites time="%s"><testsuite name="s" timestamp="2026-01-0%sT00:00:00"/></testsuites>\n' "$4" "$4" >"$1/$2/junit.xml"
    echo "<p>graded in $4 s</p>" >"$1/$2/report.html"
    printf '{"execution_time": %s, "tests": [{"output": "c: %s\\ntime: student 0.%s s, solution 0.1 s (%s.00x)"}]}\n' \
        "$4" "$3" "$4" "$4" >"$1/$2/results.json"
}
csv "$T/c/one" alice && report "$T/c/one" alice passed 1
csv "$T/c/sharded" alice && report "$T/c/sharded" alice passed 2
expect_rc 0 "compare-classes, timings apart" "$SRC/tools/compare-classes" "$T/c/one" "$T/c/sharded"
grep -q "ignored student_seconds: .*differed in 1 place" "$T/out" || fail "compare-classes does not say which ignored field differed"
grep -q "ignored time line: .*differed in 1 place" "$T/out" || fail "compare-classes does not set a case text's timing line aside"
csv "$T/c/wrong" alice && report "$T/c/wrong" alice wrong 1
expect_rc 1 "compare-classes, a verdict changed" "$SRC/tools/compare-classes" "$T/c/one" "$T/c/wrong"
grep -q "DIFFERS alice/report.json.labs\[0\].cases\[0\].verdict" "$T/out" || fail "compare-classes does not name the verdict that differs"
grep -q "DIFFERS alice/results.json.tests\[0\].output" "$T/out" || fail "compare-classes does not see a case text that differs beyond its timing"
echo "slurm-grade: dry run, job script, bad input, check-merge and compare-classes behave"
