#!/usr/bin/env python3
"""Checks the students' GitHub Actions workflow (tools/ci/student-workflow.yml) and the
instructors' class matrix (tools/ci/class-matrix.yml).

  workflow_check.py lint WORKFLOW [MATRIX]    yamllint, then the checks below (exit 77: no yamllint)
  workflow_check.py structure WORKFLOW        the checks below alone
  workflow_check.py faults WORKFLOW [MATRIX]  each check catches its fault: a copy of the workflow
                                        with one fault each must fail, the workflow itself pass
  workflow_check.py run-steps WORKFLOW  print the `run:` commands a runner would execute after
                                        its container bootstrap, one per line (for a test that
                                        runs them locally)

The checks: it runs on push, in Debian 12; checks out the repository; installs with
tools/setup.sh; grades with tools/grade.sh into grade-out/ and says so explicitly where it
grades without isolation; publishes grade-out/junit.xml and uploads grade-out/ even when the
grade step fails; and every `uses:` is pinned to a major version. The class matrix: a
matrix of shard jobs, each grading `--shard` job-index + 1 of job-total after `gfx-grade
doctor` and never --unsandboxed (that repository holds the solutions), each uploading its
shard; then one merge job that needs them all, merges every shard and runs tools/check-merge.
Each failure is one line naming what is missing; exit 1.
"""
import shutil
import subprocess
import sys

import yaml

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
    import copy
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
    import copy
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


def main():
    if len(sys.argv) not in (3, 4) or sys.argv[1] not in ("lint", "structure", "faults", "run-steps"):
        print(__doc__.strip().splitlines()[3], file=sys.stderr)
        return 2
    command, path = sys.argv[1], sys.argv[2]
    matrix_path = sys.argv[3] if len(sys.argv) == 4 else None
    workflow = load(path)
    matrix = load(matrix_path) if matrix_path else None
    if command == "run-steps":
        _, steps = steps_of(workflow)
        # The first step bootstraps git inside the bare container (apt-get): not for a local run.
        for step in steps[1:]:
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
        count = len(FAULTS) + (len(MATRIX_FAULTS) if matrix else 0)
        print(f"workflow: {count} faults, each caught" if not failed else "workflow: a fault was missed")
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


if __name__ == "__main__":
    sys.exit(main())
