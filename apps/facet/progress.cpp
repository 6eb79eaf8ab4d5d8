#include "progress.hpp"

#include <cmath>
#include <cstdio>

namespace facet::cli {
namespace {

std::string clock(double seconds) {
    const long s = long(std::lround(seconds));
    char text[32];
    if (s >= 3600)
        std::snprintf(text, sizeof text, "%ld:%02ld:%02ld", s / 3600, s / 60 % 60, s % 60);
    else
        std::snprintf(text, sizeof text, "%ld:%02ld", s / 60, s % 60);
    return text;
}

}  // namespace

Progress::Progress(ProgressStyle style, int total) : style_(style), total_(total) {
    if (style_ == ProgressStyle::bar) drawBar();
}

void Progress::drawBar() {
    const double elapsed =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    constexpr int kWidth = 30;
    const int filled = total_ > 0 ? kWidth * done_ / total_ : kWidth;
    std::string bar(std::size_t(filled), '#');
    bar.resize(kWidth, '-');
    std::string eta = "--:--";
    if (done_ > 0 && done_ < total_) eta = clock(elapsed / done_ * (total_ - done_));
    if (done_ == total_) eta = clock(0);
    char line[256];
    std::snprintf(line, sizeof line, "\r\033[K[%s] %d/%d jobs  %.1f images/s  ETA %s%s",
                  bar.c_str(), done_, total_, elapsed > 0 ? images_ / elapsed : 0.0, eta.c_str(),
                  failed_ ? ("  " + std::to_string(failed_) + " failed").c_str() : "");
    std::fputs(line, stderr);
    std::fflush(stderr);
    drawn_ = std::chrono::steady_clock::now();
}

void Progress::done(int line, bool ok, bool skipped, const std::string& what, int images,
                    double seconds) {
    std::lock_guard<std::mutex> lock(mutex_);
    ++done_;
    failed_ += !ok;
    images_ += images;
    const std::string status = !ok ? "failed: " : skipped ? "skipped (done before): " : "";
    if (!ok || style_ == ProgressStyle::plain) {
        if (style_ == ProgressStyle::bar) std::fputs("\r\033[K", stderr);
        char timing[64] = "";
        if (ok && !skipped)
            std::snprintf(timing, sizeof timing, " (%d image%s, %.2f s)", images,
                          images == 1 ? "" : "s", seconds);
        std::fprintf(stderr, "facet: job %d/%d, line %d: %s%s%s\n", done_, total_, line,
                     status.c_str(), what.c_str(), timing);
    }
    // Redrawn at most 20 times a second, and at the end.
    if (style_ == ProgressStyle::bar &&
        (done_ == total_ || !ok ||
         std::chrono::steady_clock::now() - drawn_ > std::chrono::milliseconds(50)))
        drawBar();
}

void Progress::say(const std::string& text) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (style_ == ProgressStyle::bar) std::fputs("\r\033[K", stderr);
    std::fprintf(stderr, "%s\n", text.c_str());
    if (style_ == ProgressStyle::bar) drawBar();
}

void Progress::finish() {
    std::lock_guard<std::mutex> lock(mutex_);
    if (style_ == ProgressStyle::bar) {
        drawBar();
        std::fputs("\n", stderr);
    }
}

}  // namespace facet::cli
