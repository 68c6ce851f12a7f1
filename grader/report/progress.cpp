#include "report/progress.h"

#include <fmt/format.h>
#include <sys/ioctl.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "report/report_internal.h"

namespace gfx::grade {

namespace {

Progress::Clock steady_clock() {
    const auto start = std::chrono::steady_clock::now();
    return [start] {
        return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    };
}

int terminal_columns(std::FILE* stream) {
    winsize ws{};
    if (::ioctl(::fileno(stream), TIOCGWINSZ, &ws) == 0 && ws.ws_col > 0) return ws.ws_col;
    if (const char* c = std::getenv("COLUMNS")) {
        const int n = std::atoi(c);
        if (n > 0) return n;
    }
    return 80;
}

// The first `width` columns of `text`, with "..." where it was cut.
std::string fit(const std::string& text, std::size_t width) {
    if (detail::display_width(text) <= width) return text;
    if (width <= 3) return std::string(width, '.');
    std::string out;
    std::size_t columns = 0;
    for (std::size_t pos = 0; pos < text.size() && columns + 3 < width;) {
        const detail::Decoded d = detail::decode_utf8(text, pos);
        out.append(text.substr(pos, d.length));
        pos += d.length;
        ++columns;
    }
    return out + "...";
}

// Redraws this close together are skipped: a thousand quick cases would
// otherwise spend more time on the terminal than on grading.
constexpr double redraw_interval_s = 0.05;

}  // namespace

Progress::Progress(std::size_t total, std::FILE* stream)
    : Progress(total, stream, ::isatty(::fileno(stream)) == 1) {}

Progress::Progress(std::size_t total, std::FILE* stream, bool interactive, Clock clock, int columns)
    : total_(total),
      stream_(stream),
      interactive_(interactive),
      clock_(clock ? std::move(clock) : steady_clock()),
      columns_(columns > 0 ? columns : (interactive ? terminal_columns(stream) : 80)) {}

Progress::~Progress() { finish(); }

std::string Progress::format_elapsed(double seconds) {
    if (!std::isfinite(seconds) || seconds < 0) seconds = 0;
    const long long s = static_cast<long long>(seconds);
    if (s >= 3600) return fmt::format("{}:{:02}:{:02}", s / 3600, s / 60 % 60, s % 60);
    return fmt::format("{}:{:02}", s / 60, s % 60);
}

std::size_t Progress::done() const {
    std::lock_guard lock(mutex_);
    return done_;
}

void Progress::begin(std::string_view case_name) {
    std::lock_guard lock(mutex_);
    if (finished_) return;
    running_.push_back(detail::terminal_safe(case_name));
    if (interactive_) {
        const double now = clock_();
        if (now - last_draw_ >= redraw_interval_s) draw_locked();
    }
}

void Progress::end(std::string_view case_name, Verdict verdict, double seconds) {
    std::lock_guard lock(mutex_);
    if (finished_) return;
    const std::string name = detail::terminal_safe(case_name);
    const auto it = std::find(running_.begin(), running_.end(), name);
    if (it != running_.end()) running_.erase(it);
    ++done_;
    if (verdict != Verdict::passed) ++not_passed_;
    const std::string count = fmt::format("[{}/{}]", done_, total_);
    const std::string line =
        fmt::format("{} {}: {} ({}, elapsed {})", count, name, verdict_name(verdict),
                    detail::format_seconds(seconds), format_elapsed(clock_()));
    if (!interactive_) {
        write_locked(line + "\n");
        return;
    }
    // On a terminal only the cases that need attention stay on screen.
    if (verdict != Verdict::passed) {
        clear_locked();
        write_locked(line + "\n");
    }
    draw_locked();
}

void Progress::note(std::string_view line) {
    std::lock_guard lock(mutex_);
    if (finished_) return;
    clear_locked();
    write_locked(detail::terminal_safe(line) + "\n");
    if (interactive_ && bar_shown_) draw_locked();
}

void Progress::finish() {
    std::lock_guard lock(mutex_);
    if (finished_) return;
    finished_ = true;
    if (interactive_ && bar_shown_) {
        draw_locked();
        write_locked("\n");
    }
}

std::string Progress::bar_locked() const {
    const double elapsed = clock_();
    std::string tail = fmt::format(" {}/{}  {}", done_, total_, format_elapsed(elapsed));
    if (done_ > 0 && done_ < total_)
        tail += " (eta " +
                format_elapsed(elapsed / static_cast<double>(done_) *
                               static_cast<double>(total_ - done_)) +
                ")";
    if (not_passed_ > 0) tail += fmt::format("  {} not passed", not_passed_);
    if (!running_.empty()) {
        tail += "  " + running_.back();
        if (running_.size() > 1) tail += fmt::format(" +{}", running_.size() - 1);
    }
    constexpr std::size_t bar_cells = 24;
    const std::size_t filled =
        total_ == 0 ? bar_cells : std::min(bar_cells, done_ * bar_cells / total_);
    const std::string bar =
        "[" + std::string(filled, '#') + std::string(bar_cells - filled, '-') + "]";
    // One column short of the width: writing the last column makes some
    // terminals wrap, and then \r no longer returns to the bar's line.
    const std::size_t width = static_cast<std::size_t>(std::max(columns_ - 1, 10));
    return fit(bar + tail, width);
}

void Progress::draw_locked() {
    last_draw_ = clock_();
    write_locked("\r\x1b[K" + bar_locked());
    bar_shown_ = true;
}

void Progress::clear_locked() {
    if (interactive_ && bar_shown_) write_locked("\r\x1b[K");
}

void Progress::write_locked(std::string_view text) {
    std::fwrite(text.data(), 1, text.size(), stream_);
    std::fflush(stream_);
}

}  // namespace gfx::grade
