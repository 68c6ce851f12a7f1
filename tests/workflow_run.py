"""Runs a GitHub Actions job's steps on this machine, as a runner would in a
checkout of the repository (used by workflow_check.py `run`).

A step's `run:` goes to a script file run by its shell, the way GitHub runs it
on Linux (https://docs.github.com/actions/reference/workflow-syntax-for-github-actions,
"jobs.<job_id>.steps[*].shell"): no `shell` is `bash -e {0}`, `bash` is
`bash --noprofile --norc -eo pipefail {0}`, `sh` is `sh -e {0}`, `python` is
`python3 {0}`, anything else a command with `{0}`. Its environment is this
process's with the workflow's, the job's and the step's `env:` on top (the
step's last) and the runner's own CI variables; its folder the step's
`working-directory`, else `defaults.run`'s of the job, else of the workflow,
else the checkout; the step's or the job's `timeout-minutes` bound it.

Steps before actions/checkout prepare the runner's bare container (the
workflow installs git there): a machine that runs this has what they
install, so they are listed and skipped. `uses:` steps are not run: each
known action has a stand-in that checks what it would read (the checkout is
a git work tree, junit.xml files parse as JUnit, uploaded paths exist); an
unknown action, or an expression (`${{ }}`) anywhere but an allowlisted
`if:`, cannot run here: WorkflowError.

`if:` is one of success() (the default), always(), failure(), cancelled():
a step runs as GitHub would run it after the steps before it.
"""
import glob
import os
import pathlib
import subprocess
import tempfile
import xml.etree.ElementTree as ET

SHELLS = {
    None: ["bash", "-e", "{0}"],
    "bash": ["bash", "--noprofile", "--norc", "-eo", "pipefail", "{0}"],
    "sh": ["sh", "-e", "{0}"],
    "python": ["python3", "{0}"],
}
CONDITIONS = {"success()", "always()", "failure()", "cancelled()"}


class WorkflowError(Exception):
    """The workflow uses something that this runner cannot do here."""


def no_expression(where, value):
    if isinstance(value, str) and "${{" in value:
        raise WorkflowError(f"{where}: expressions cannot be evaluated here: {value!r}")
    if isinstance(value, dict):
        for k, v in value.items():
            no_expression(f"{where}.{k}", v)


def condition(step):
    cond = str(step.get("if", "success()")).strip()
    if cond.startswith("${{") and cond.endswith("}}"):
        cond = cond[3:-2].strip()
    if cond not in CONDITIONS:
        raise WorkflowError(f"step {step_name(step)}: if: {cond} cannot be evaluated here")
    return cond


def should_run(cond, failed):
    return {"success()": not failed, "always()": True, "failure()": failed, "cancelled()": False}[cond]


def step_name(step):
    return repr(step.get("name") or step.get("uses") or step.get("run", "").strip().splitlines()[0])


def shell_command(step, defaults, script):
    shell = step.get("shell", defaults.get("shell"))
    template = SHELLS.get(shell) if shell in SHELLS else str(shell).split()
    if "{0}" not in template:
        raise WorkflowError(f"step {step_name(step)}: shell {shell!r} has no {{0}}")
    return [script if a == "{0}" else a for a in template]


def run_step(step, job, workflow, checkout, scratch, index, say):
    """Runs one `run:` step; returns its exit code (124 on its timeout)."""
    defaults = {**((workflow.get("defaults") or {}).get("run") or {}), **((job.get("defaults") or {}).get("run") or {})}
    env = {**os.environ, "CI": "true", "GITHUB_ACTIONS": "true", "GITHUB_WORKSPACE": str(checkout),
           "RUNNER_TEMP": str(scratch), "RUNNER_OS": "Linux"}
    for scope in (workflow, job, step):
        no_expression("env", scope.get("env") or {})
        env.update({k: str(v) for k, v in (scope.get("env") or {}).items()})
    for key in ("run", "working-directory", "shell"):
        no_expression(f"step {step_name(step)}.{key}", step.get(key))
    shell = step.get("shell", defaults.get("shell"))
    script = scratch / (f"step-{index}.py" if shell == "python" else f"step-{index}.sh")
    script.write_text(step["run"])
    folder = checkout / step.get("working-directory", defaults.get("working-directory", "."))
    minutes = step.get("timeout-minutes", job.get("timeout-minutes", 360))
    say(f"workflow: step {index} {step_name(step)}: run in {folder.relative_to(checkout)}/")
    try:
        return subprocess.run(shell_command(step, defaults, str(script)), cwd=folder, env=env,
                              timeout=float(minutes) * 60).returncode
    except subprocess.TimeoutExpired:
        return 124
    except (FileNotFoundError, NotADirectoryError) as e:
        say(f"workflow: step {index}: {e}")
        return 127


def junit_problems(checkout, paths):
    found = []
    for pattern in (p.strip() for p in str(paths).replace(",", "\n").splitlines() if p.strip()):
        matches = sorted(glob.glob(str(checkout / pattern), recursive=True))
        if not matches:
            found.append(f"{pattern}: no such file")
        for m in matches:
            try:
                root = ET.parse(m).getroot()
            except ET.ParseError as e:
                found.append(f"{pattern}: not XML ({e})")
                continue
            if root.tag not in ("testsuites", "testsuite") or root.find(".//testcase") is None:
                found.append(f"{pattern}: no JUnit test cases (root <{root.tag}>)")
    return found


def upload_problems(checkout, paths):
    found = []
    for pattern in (p.strip() for p in str(paths).splitlines() if p.strip() and not p.strip().startswith("!")):
        matches = glob.glob(str(checkout / pattern), recursive=True)
        if not matches or all(pathlib.Path(m).is_dir() and not any(pathlib.Path(m).iterdir()) for m in matches):
            found.append(f"{pattern}: nothing to upload")
    return found


def action_problems(step, checkout):
    """What the action's stand-in finds missing (an empty list: all there)."""
    action = step["uses"].split("@")[0]
    given = step.get("with") or {}
    no_expression(f"step {step_name(step)}.with", given)
    if action == "actions/checkout":
        if given:
            raise WorkflowError(f"actions/checkout with {sorted(given)}: no stand-in here")
        r = subprocess.run(["git", "-C", str(checkout), "rev-parse", "--verify", "-q", "HEAD"], capture_output=True)
        return [] if r.returncode == 0 else [f"{checkout}: not a git checkout with a commit"]
    if action == "mikepenz/action-junit-report":
        return junit_problems(checkout, given.get("report_paths", "**/junit-reports/TEST-*.xml"))
    if action == "actions/upload-artifact":
        return upload_problems(checkout, given.get("path", ""))
    raise WorkflowError(f"action {action}: no stand-in here")


def local_steps(steps):
    """The steps from actions/checkout on, with their positions (1-based)."""
    start = next((i for i, s in enumerate(steps) if str(s.get("uses", "")).startswith("actions/checkout@")), 0)
    return [(i + 1, s) for i, s in enumerate(steps) if i >= start]


def run_job(workflow, checkout, expected_exit=None, say=lambda line: print(line, flush=True)):
    """Runs the one job's steps in `checkout`. expected_exit: {position: the
    exit code a step is to end with} (others 0). Returns the problems found:
    a step that ended otherwise, one skipped after a failure, an action's
    missing files."""
    checkout = pathlib.Path(checkout).resolve()
    expected_exit = expected_exit or {}
    (job,) = (workflow.get("jobs") or {}).values()
    steps = job.get("steps") or []
    problems, failed = [], False
    for i, step in enumerate(steps[:local_steps(steps)[0][0] - 1]):
        say(f"workflow: step {i + 1} {step_name(step)}: prepares the runner's container, skipped here")
    with tempfile.TemporaryDirectory(prefix="workflow-run-") as scratch:
        for index, step in local_steps(steps):
            cond = condition(step)
            if not should_run(cond, failed):
                say(f"workflow: step {index} {step_name(step)}: skipped (if: {cond})")
                if cond == "success()":  # a step that the runs before it were to let run
                    problems.append(f"step {index} {step_name(step)}: skipped after a failed step")
                continue
            if "uses" in step:
                found = action_problems(step, checkout)
                problems += [f"step {index} {step_name(step)}: {p}" for p in found]
                code = 1 if found else 0
            else:
                code = run_step(step, job, workflow, checkout, pathlib.Path(scratch), index, say)
            say(f"workflow: step {index} {step_name(step)}: exit {code}")
            if code != expected_exit.get(index, 0):
                problems.append(f"step {index} {step_name(step)}: exit {code}, expected {expected_exit.get(index, 0)}")
            failed |= code != 0 and not step.get("continue-on-error", False)
    return problems
