# Grades a whole class in shards on GitHub Actions, then merges: the CI form of
# tools/slurm-grade (docs/instructor.md, "Beyond one machine"). An example for the
# instructors' repository (this one, with solutions/ and the hidden cases), at
# .github/workflows/grade-class.yml there; never for a student repository.
#
# The class is a folder of submissions in the checkout (the `submissions` input,
# e.g. a branch that holds the deadline's export). Each job of the matrix grades
# `--shard K/N` of it, K its place in the matrix and N the matrix's size
# (strategy.job-index + 1 and job-total: add or remove entries of `shard` and nothing
# else changes), and uploads its output as the artifact shard-K. The merge job
# downloads them all, runs `gfx-grade merge`, checks the merged class.csv holds
# every submission once (tools/check-merge) and uploads class/.
#
# This repository holds the solutions and the hidden cases: the students' code
# must not run here without isolation. So no --unsandboxed: `gfx-grade doctor`
# runs first and fails the job where bubblewrap cannot isolate (a plain
# container); the container is privileged so that it can. batch's exit 1 (a
# student failed a case) is not a failure of the job; 2 and 3 are. Not run on
# GitHub from here (no network); tests/workflow.cmake lints it.
name: grade-class
on:
  workflow_dispatch:
    inputs:
      submissions:
        description: folder of submissions in the checkout
        default: submissions
permissions:
  contents: read
env:
  SUBMISSIONS: ${{ inputs.submissions }}
jobs:
  shard:
    runs-on: ubuntu-latest
    container:
      image: debian:12
      options: --privileged  # bubblewrap's namespaces
    timeout-minutes: 120
    strategy:
      fail-fast: false  # one shard's failure keeps the others' grades
      matrix:
        shard: [1, 2, 3, 4]
    steps:
      - name: Install git (checkout keeps the history with it)
        run: apt-get update -qq && apt-get install -y -qq --no-install-recommends git ca-certificates
      - uses: actions/checkout@v4
      - name: Install the packages
        run: tools/setup.sh
      - name: Build the grader
        run: cmake --preset default && cmake --build build/default --target gfx-grade -j 4
      - name: Check the sandbox
        run: build/default/bin/gfx-grade doctor
      - name: Grade shard ${{ matrix.shard }}
        run: >-
          build/default/bin/gfx-grade batch "$SUBMISSIONS" -j 4 --quiet
          --shard "$((${{ strategy.job-index }} + 1))/${{ strategy.job-total }}"
          --out shard-${{ matrix.shard }} || [ $? -eq 1 ]
      - name: Upload the shard
        if: always()
        uses: actions/upload-artifact@v4
        with:
          name: shard-${{ matrix.shard }}
          path: shard-${{ matrix.shard }}/
          if-no-files-found: error
  merge:
    needs: shard
    runs-on: ubuntu-latest
    container: debian:12
    timeout-minutes: 30
    steps:
      - name: Install git (checkout keeps the history with it)
        run: apt-get update -qq && apt-get install -y -qq --no-install-recommends git ca-certificates
      - uses: actions/checkout@v4
      - name: Install the packages
        run: tools/setup.sh
      - name: Build the grader
        run: cmake --preset default && cmake --build build/default --target gfx-grade -j 4
      - uses: actions/download-artifact@v4
        with:
          pattern: shard-*
          path: shards/
      - name: Merge the shards
        run: build/default/bin/gfx-grade merge shards/shard-* --out class
      - name: Check the merged class
        run: tools/check-merge "$SUBMISSIONS" class shards/shard-*
      - name: Upload the class
        uses: actions/upload-artifact@v4
        with:
          name: class
          path: class/
