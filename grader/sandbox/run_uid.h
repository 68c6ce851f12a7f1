#pragma once
// Which of the grader process's 1000 uids a run gets (sandbox.cpp: uid =
// 200000000 + (pid % 100000) * 1000 + slot). No two runs in flight share one:
// RLIMIT_NPROC counts per uid, and where no cgroup counts CPU, the end of a
// run kills every process of its uid (tree_cpu.h). A counter alone (run
// number % 1000) gave a run the uid of one 1000 runs older that was still
// going: a 15-minute build beside a batch's cases.

namespace gfx::grade {

// A slot held for one run, given back when it goes out of scope; the free
// slot after the last one handed out. `ok()` is false when all 1000 are held.
class RunUidSlot {
  public:
    RunUidSlot();
    ~RunUidSlot();
    RunUidSlot(const RunUidSlot&) = delete;
    RunUidSlot& operator=(const RunUidSlot&) = delete;

    static constexpr unsigned count = 1000;
    bool ok() const { return slot_ < count; }
    unsigned slot() const { return slot_; }

  private:
    unsigned slot_ = count;
};

}  // namespace gfx::grade
