// A batch's progress on standard error: a bar redrawn in place on a terminal (jobs done of the
// total, images a second, time left), one plain line a job otherwise, or nothing but failures.
// Safe to call from the batch's worker threads.
#pragma once

#include <chrono>
#include <mutex>
#include <string>

namespace facet::cli {

enum class ProgressStyle { bar, plain, quiet };

class Progress {
  public:
    Progress(ProgressStyle style, int total);
    // A job done: `line` its place in the file, `what` its output or error.
    void done(int line, bool ok, bool skipped, const std::string& what, int images, double seconds);
    // A warning or note, printed above the bar.
    void say(const std::string& text);
    // The bar's last state, and the line under it.
    void finish();

  private:
    void drawBar();
    ProgressStyle style_;
    int total_, done_ = 0, failed_ = 0, images_ = 0;
    std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
    std::chrono::steady_clock::time_point drawn_{};
    std::mutex mutex_;
};

}  // namespace facet::cli
