# Grades the visible cases of a gfxlabs student repository on every push.
# Copy this file to .github/workflows/grade.yml in the student repository (a
# `gfx-grade release` of the course). It grades labs/ as it stands, with the
# golden images in assets/reference/ (a release has no solutions), and
# uploads the report folder (report.html, report.json, junit.xml) as an
# artifact. The job fails when a case does not pass.
#
# Debian 12 in a container, the system tools/setup.sh installs for. Inside
# GitHub's containers bubblewrap usually cannot make its namespaces: the
# grader then runs the cases under resource limits only and says so in the
# report; that is enough for a student's own code on a throwaway runner.
name: grade
on:
  push:
  pull_request:
  workflow_dispatch:
jobs:
  grade:
    runs-on: ubuntu-latest
    container: debian:12
    timeout-minutes: 60
    steps:
      - name: Install git (checkout keeps the history with it)
        run: apt-get update -qq && apt-get install -y -qq --no-install-recommends git ca-certificates
      - uses: actions/checkout@v4
      - name: Install the packages
        run: tools/setup.sh
      - name: Grade labs/
        # To grade one lab only: tools/grade.sh labs --lab scanline --out grade-out
        run: tools/grade.sh labs --out grade-out
      - name: Upload the report
        if: always()
        uses: actions/upload-artifact@v4
        with:
          name: grade-report
          path: grade-out/
          if-no-files-found: warn
