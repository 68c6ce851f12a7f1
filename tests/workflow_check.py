#!/usr/bin/env python3
"""Checks the students' GitHub Actions workflow (tools/ci/student-workflow.yml) and the
instructors' class matrix (tools/ci/class-matrix.yml).

  workflow_check.py lint WORKFLOW [MATRIX]    yamllint, then the checks below (exit 77: no yamllint)
  workflow_check.py structure WORKFLOW        the checks below alone
  workflow_check.py faults WORKFLOW [MATRIX]  each check catches its fault: a copy of the workflow
                                        with one fault each must fail, the workflow itself pass;
                                        and the same for its run (below) in a stand-in checkout,
                                        with a broken step command, a failing setup, ... (seconds)
  workflow_check.py run-steps WORKFLOW  print the `run:` commands a runner would execute after
                                        its container bootstrap
  workflow_check.py run WORKFLOW CHECKOUT [--grade-exit N]
                                        run the job's steps in CHECKOUT (a git checkout of a
                                        student repository) as a runner would (workflow_run.py):
                                        exit 0 when the grade step ended with N (default 0), every
                                        other step with 0, none was skipped after a failure, and
                                        the junit and upload steps found their files; 2 where the
                                        workflow uses what cannot run here

The checks: it runs on push, in Debian 12; checks out the repository; installs with
tools/setup.sh; grades with tools/grade.sh into grade-out/ and says so explicitly where it
grades without isolation; publishes grade-out/junit.xml and uploads grade-out/ even when the
grade step fails; and every `uses:` is pinned to a major version. The class matrix: a
matrix of shard jobs, each grading `--shard` job-index + 1 of job-total after `gfx-grade
doctor` and never --unsandboxed (that repository holds the solutions), each uploading its
shard; then one merge job that needs them all, merges every shard and runs tools/check-merge.
Each failure is one line naming what is missing; exit 1.
"""
import copy
import os
import pathlib
import shutil
import subprocess
import sys
import tempfile

import yaml

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import workflow_run  # noqa: E402

YAMLLINT_CONFIG = "{extends: default, rules: {line-length: {max: 110}, document-start: disable, truthy: {check-keys: false}}}"


def load(path):
    with open(path, encoding="utf-8") as f:
        return yaml.safe_load(f)


def steps_of(workflow):
    jobs = workflow.get("jobs") or {}
    if len(jobs) != 1:
        raise SystemExit(f"workflow: expected one job, found {len(jobs)}")
    job = next(iter(jobs.values()))
    return job, job.get("steps") or []


def problems(workflow):
    found = []
    # PyYAML reads the key `on` as the boolean True (YAML 1.1).
    triggers = workflow.get("on", workflow.get(True)) or {}
    if "push" not in triggers:
        found.append("does not run on push")
    job, steps = steps_of(workflow)
    if job.get("container") != "debian:12":
        found.append("does not run in debian:12 (the system tools/setup.sh installs for)")
    uses = [s["uses"] for s in steps if "uses" in s]
    runs = [s["run"] for s in steps if "run" in s]
    for u in uses:
        if "@v" not in u:
            found.append(f"action {u} is not pinned to a version")
    if not any(u.startswith("actions/checkout@") for u in uses):
        found.append("no actions/checkout step")
    if not any(r.strip() == "tools/setup.sh" for r in runs):
        found.append("no tools/setup.sh step")
    grade = [r for r in runs if r.strip().startswith("tools/grade.sh")]
    if len(grade) != 1:
        found.append("expected one tools/grade.sh step")
    elif "--out grade-out" not in grade[0] or "--unsandboxed" not in grade[0]:
        found.append("the grade step must write grade-out/ and say --unsandboxed (containers lack namespaces)")
    by_action = {s["uses"].split("@")[0]: s for s in steps if "uses" in s}
    junit = by_action.get("mikepenz/action-junit-report")
    if not junit or (junit.get("with") or {}).get("report_paths") != "grade-out/junit.xml":
        found.append("no step publishes grade-out/junit.xml")
    upload = by_action.get("actions/upload-artifact")
    if not upload or (upload.get("with") or {}).get("path") != "grade-out/":
        found.append("no step uploads grade-out/")
    for name, step in (("junit", junit), ("upload", upload)):
        if step and step.get("if") != "always()":
            found.append(f"the {name} step does not run when grading fails (if: always())")
    if "checks" not in (workflow.get("permissions") or {}):
        found.append("no checks permission for the junit check")
    return found


def matrix_problems(workflow):
    found = []
    jobs = workflow.get("jobs") or {}
    shard, merge = jobs.get("shard") or {}, jobs.get("merge") or {}
    strategy = shard.get("strategy") or {}
    if len((strategy.get("matrix") or {}).get("shard") or []) < 2:
        found.append("no matrix of two or more shard jobs")
    if strategy.get("fail-fast") is not False:
        found.append("fail-fast is on: one shard's failure would cancel the others' grading")
    runs = [s.get("run", "") for s in shard.get("steps") or []]
    batch = [i for i, r in enumerate(runs) if "gfx-grade batch" in r]
    doctor = [i for i, r in enumerate(runs) if "gfx-grade doctor" in r]
    if len(batch) != 1:
        found.append("expected one gfx-grade batch step in the shard job")
    else:
        b = runs[batch[0]]
        if "${{ strategy.job-index }} + 1" not in b or "${{ strategy.job-total }}" not in b:
            found.append("the shard is not job-index + 1 of job-total (shards lost or graded twice)")
        if "--unsandboxed" in b:
            found.append("grades --unsandboxed in the repository that holds the solutions")
        if not doctor or doctor[0] > batch[0]:
            found.append("no gfx-grade doctor step before grading")
    uses = [s for job in (shard, merge) for s in job.get("steps") or [] if "uses" in s]
    for s in uses:
        if "@v" not in s["uses"]:
            found.append(f"action {s['uses']} is not pinned to a version")
    if merge.get("needs") != "shard":
        found.append("the merge job does not wait for the shards (needs: shard)")
    merge_runs = " ".join(s.get("run", "") for s in merge.get("steps") or [])
    if "gfx-grade merge shards/shard-*" not in merge_runs:
        found.append("the merge job does not merge every shard")
    if "tools/check-merge" not in merge_runs:
        found.append("the merge job does not check the merged class (tools/check-merge)")
    return found


def with_matrix_fault(workflow, fault):
    w = copy.deepcopy(workflow)
    shard, merge = w["jobs"]["shard"], w["jobs"]["merge"]
    batch = next(s for s in shard["steps"] if "gfx-grade batch" in s.get("run", ""))
    if fault == "fixed shard count":
        batch["run"] = batch["run"].replace("${{ strategy.job-total }}", "4")
    elif fault == "unsandboxed":
        batch["run"] += " --unsandboxed"
    elif fault == "no doctor":
        shard["steps"] = [s for s in shard["steps"] if "gfx-grade doctor" not in s.get("run", "")]
    elif fault == "fail fast":
        shard["strategy"]["fail-fast"] = True
    elif fault == "merge does not wait":
        merge.pop("needs")
    elif fault == "no check":
        merge["steps"] = [s for s in merge["steps"] if "tools/check-merge" not in s.get("run", "")]
    return w


MATRIX_FAULTS = ["fixed shard count", "unsandboxed", "no doctor", "fail fast", "merge does not wait", "no check"]


def with_fault(workflow, fault):
    """A deep copy of `workflow` with one fault put in."""
    w = copy.deepcopy(workflow)
    _, steps = steps_of(w)
    grade = next(s for s in steps if s.get("run", "").startswith("tools/grade.sh"))
    action = {s["uses"].split("@")[0]: s for s in steps if "uses" in s}
    if fault == "no push":
        (w.get("on") or w[True]).pop("push")
    elif fault == "sandbox silently off":
        grade["run"] = grade["run"].replace(" --unsandboxed", "")
    elif fault == "report elsewhere":
        grade["run"] = grade["run"].replace("grade-out", "out")
    elif fault == "upload only on success":
        action["actions/upload-artifact"].pop("if")
    elif fault == "unpinned action":
        action["actions/checkout"]["uses"] = "actions/checkout@main"
    elif fault == "no setup":
        steps[:] = [s for s in steps if s.get("run") != "tools/setup.sh"]
    elif fault == "no checks permission":
        w.pop("permissions")
    return w


FAULTS = ["no push", "sandbox silently off", "report elsewhere", "upload only on success",
          "unpinned action", "no setup", "no checks permission"]


def grade_step(workflow):
    """The position (1-based, as workflow_run counts) of the one tools/grade.sh step."""
    _, steps = steps_of(workflow)
    (index,) = [i + 1 for i, s in enumerate(steps) if s.get("run", "").strip().startswith("tools/grade.sh")]
    return index


# A stand-in for tools/grade.sh in the faults' checkout: a report in --out DIR, one case failed.
FAKE_GRADE = """#!/usr/bin/env bash
set -eu
out=grade-out
while [[ $# -gt 0 ]]; do [[ $1 == --out ]] && out=$2; shift; done
mkdir -p "$out"
echo '<testsuites><testsuite name="l" tests="1"><testcase name="l.c"><failure/></testcase></testsuite></testsuites>' >"$out/junit.xml"
echo '<html></html>' >"$out/report.html"
exit 1
"""


def fake_checkout(root):
    """A git checkout with stand-ins for tools/setup.sh and tools/grade.sh."""
    (root / "tools").mkdir(parents=True)
    (root / "labs").mkdir()
    (root / "labs" / "README.md").write_text("labs\n")
    (root / "tools" / "setup.sh").write_text("#!/bin/sh\nexit 0\n")
    (root / "tools" / "grade.sh").write_text(FAKE_GRADE)
    for f in ("setup.sh", "grade.sh"):
        (root / "tools" / f).chmod(0o755)
    git = ["git", "-C", str(root), "-c", "user.name=gfxlabs", "-c", "user.email=gfxlabs@localhost"]
    for args in (["init", "-q"], ["add", "-A"], ["commit", "-qm", "release"]):
        subprocess.run(git + args, check=True)


def with_run_fault(workflow, fault):
    """A deep copy of `workflow` whose run goes wrong in one way."""
    w = copy.deepcopy(workflow)
    _, steps = steps_of(w)
    grade = steps[grade_step(w) - 1]
    setup = next(s for s in steps if s.get("run", "").strip() == "tools/setup.sh")
    junit = next(s for s in steps if s.get("uses", "").startswith("mikepenz/action-junit-report@"))
    if fault == "broken grade command":
        grade["run"] = grade["run"].replace("tools/grade.sh", "tools/grade-typo.sh")
    elif fault == "failing setup":
        setup["run"] = "tools/setup.sh && exit 3"
    elif fault == "grade step in another folder":
        grade["working-directory"] = "labs"
    elif fault == "grade step without PATH":
        grade["env"] = {"PATH": "/nonexistent"}
    elif fault == "no report written":
        grade["run"] = "mkdir -p grade-out; exit 1"
    elif fault == "junit.xml broken":
        grade["run"] = grade["run"].strip() + " || rc=$?; echo '<testsuites' >grade-out/junit.xml; exit ${rc:-0}"
    elif fault == "junit only on success":
        junit.pop("if")
    return w


# Each run fault, and what its run is to report.
RUN_FAULTS = {"broken grade command": "exit 127", "failing setup": "skipped after a failed step",
              "grade step in another folder": "exit 127", "grade step without PATH": "exit 127",
              "no report written": "junit.xml: no such file", "junit.xml broken": "junit.xml: not XML",
              "junit only on success": "skipped after a failed step"}

# The runner itself: each step exits non-zero where its shell, environment or
# folder is not the one the workflow sets; `after a failure` is skipped.
RUNNER_CHECK = {"env": {"WORKFLOW": "w"}, "jobs": {"t": {"env": {"JOB": "j"},
    "defaults": {"run": {"working-directory": "tools"}}, "steps": [
        {"uses": "actions/checkout@v4"},
        {"name": "default shell", "run": 'case $- in *e*) ;; *) exit 9;; esac\n'
                                         '[ "${PWD##*/}" = tools ] && [ "$JOB$WORKFLOW" = jw ] && [ "$CI" = true ]'},
        {"name": "bash", "shell": "bash", "run": "[[ -o pipefail ]]"},
        {"name": "step env and folder", "env": {"JOB": "s"}, "working-directory": "labs",
         "run": '[ "$JOB" = s ] && [ "${PWD##*/}" = labs ]'},
        {"name": "python", "shell": "python", "run": "import sys\nsys.exit(0)"},
        {"name": "fails", "run": "exit 4"},
        {"name": "after a failure", "run": "true"},
        {"name": "always", "if": "${{ always() }}", "run": "true"},
        {"name": "on failure", "if": "failure()", "run": "true"}]}}}


def quiet(_):
    pass


def run_faults(workflow):
    """Each run fault fails the run in a stand-in checkout, the workflow's own run
    passes, and the runner honours shells, env, folders and if:. 0: all so."""
    failed = 0
    with tempfile.TemporaryDirectory(prefix="workflow-faults-") as tmp:
        for name, w in [(None, workflow)] + [(f, with_run_fault(workflow, f)) for f in RUN_FAULTS]:
            checkout = pathlib.Path(tmp) / str(len(os.listdir(tmp)))
            fake_checkout(checkout)
            found = workflow_run.run_job(w, checkout, {grade_step(workflow): 1}, say=quiet)
            if name is None and found:
                print(f"workflow run: the workflow itself: {found}")
                failed = 1
            elif name and not any(RUN_FAULTS[name] in p for p in found):
                print(f"workflow run: the fault '{name}' is not reported ({RUN_FAULTS[name]}): {found}")
                failed = 1
        checkout = pathlib.Path(tmp) / "runner"
        fake_checkout(checkout)
        found = workflow_run.run_job(RUNNER_CHECK, checkout, {6: 4}, say=quiet)
        if found != ["step 7 'after a failure': skipped after a failed step"]:
            print(f"workflow run: the runner's own check: {found}")
            failed = 1
    return failed


def main():
    commands = ("lint", "structure", "faults", "run-steps", "run")
    if len(sys.argv) < 3 or sys.argv[1] not in commands:
        print(__doc__.strip().splitlines()[3], file=sys.stderr)
        return 2
    if sys.argv[1] == "run":
        return run_command(load(sys.argv[2]), sys.argv[3:])
    if len(sys.argv) > 4:
        print(__doc__.strip().splitlines()[3], file=sys.stderr)
        return 2
    command, path = sys.argv[1], sys.argv[2]
    matrix_path = sys.argv[3] if len(sys.argv) == 4 else None
    workflow = load(path)
    matrix = load(matrix_path) if matrix_path else None
    if command == "run-steps":
        _, steps = steps_of(workflow)
        for _, step in workflow_run.local_steps(steps):
            if "run" in step:
                print(step["run"].strip())
        return 0
    if command == "faults":
        failed = 0
        if problems(workflow):
            print(f"{path}: the workflow itself fails its checks: {problems(workflow)}")
            failed = 1
        for fault in FAULTS:
            if not problems(with_fault(workflow, fault)):
                print(f"{path}: the fault '{fault}' passes the checks")
                failed = 1
        if matrix:
            if matrix_problems(matrix):
                print(f"{matrix_path}: the matrix itself fails its checks: {matrix_problems(matrix)}")
                failed = 1
            for fault in MATRIX_FAULTS:
                if not matrix_problems(with_matrix_fault(matrix, fault)):
                    print(f"{matrix_path}: the fault '{fault}' passes the checks")
                    failed = 1
        failed |= run_faults(workflow)
        count = len(FAULTS) + (len(MATRIX_FAULTS) if matrix else 0)
        print(f"workflow: {count} faults and {len(RUN_FAULTS)} run faults, each caught" if not failed
              else "workflow: a fault was missed")
        return failed
    if command == "lint":
        if not shutil.which("yamllint"):
            print("workflow: yamllint is not installed (tools/setup.sh --test installs it): skipped")
            return 77
        lint = subprocess.run(["yamllint", "-f", "parsable", "-d", YAMLLINT_CONFIG, path] +
                              ([matrix_path] if matrix_path else []))
        if lint.returncode != 0:
            return 1
    found = [f"{path}: {p}" for p in problems(workflow)]
    if matrix:
        found += [f"{matrix_path}: {p}" for p in matrix_problems(matrix)]
    for p in found:
        print(p)
    return 1 if found else 0


def run_command(workflow, args):
    grade_exit = 0
    if len(args) == 3 and args[1] == "--grade-exit" and args[2].isdigit():
        grade_exit = int(args[2])
    elif len(args) != 1:
        print(__doc__.strip().splitlines()[3], file=sys.stderr)
        return 2
    checkout = args[0]
    try:
        found = workflow_run.run_job(workflow, checkout, {grade_step(workflow): grade_exit})
    except workflow_run.WorkflowError as e:
        print(f"workflow: cannot run here: {e}")
        return 2
    for p in found:
        print(f"workflow run: {p}")
    print("workflow: every step ran as expected" if not found else "workflow: the run went wrong")
    return 1 if found else 0


if __name__ == "__main__":
    sys.exit(main())
