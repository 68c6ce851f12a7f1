#pragma once
// Progress of a grading run: cases done of total, the case running, time
// elapsed. On a terminal one line redrawn in place, with a line kept for each
// case that did not pass; elsewhere (CI logs, files) one plain line per case
// done. Safe to call from the runner's worker threads.
#include <chrono>
#include <cstdio>
#include <functional>
#include <mutex>
#include <string>
#include <string_view>
#include <vector>

#include "report/result.h"

namespace gfx::grade {

class Progress {
  public:
    // Seconds since some fixed start; tests pass their own.
    using Clock = std::function<double()>;

    // Interactive when `stream` is a terminal.
    explicit Progress(std::size_t total, std::FILE* stream = stderr);
    // `interactive`: redraw in place (a terminal) or print plain lines.
    // `columns`: the line's width on a terminal (0: ask the terminal).
    Progress(std::size_t total, std::FILE* stream, bool interactive, Clock clock = {},
             int columns = 0);
    ~Progress();  // finish()
    Progress(const Progress&) = delete;
    Progress& operator=(const Progress&) = delete;

    // A case started; several may run at once.
    void begin(std::string_view case_name);
    // A case ended with this verdict after `seconds` of the student's time.
    void end(std::string_view case_name, Verdict verdict, double seconds);
    // A line of its own (a build starting, a warning), kept above the bar.
    void note(std::string_view line);
    // Ends the bar's line (on a terminal); later calls print nothing more.
    void finish();

    std::size_t done() const;
    std::size_t total() const { return total_; }

    // "0:07", "12:34", "1:02:03".
    static std::string format_elapsed(double seconds);

  private:
    void draw_locked();
    void clear_locked();
    void write_locked(std::string_view text);
    std::string bar_locked() const;

    mutable std::mutex mutex_;
    std::size_t total_;
    std::size_t done_ = 0;
    std::size_t not_passed_ = 0;
    std::FILE* stream_;
    bool interactive_;
    bool finished_ = false;
    bool bar_shown_ = false;
    Clock clock_;
    int columns_;
    double last_draw_ = -1;
    std::vector<std::string> running_;
};

}  // namespace gfx::grade
