#include "frame_writer.hpp"

namespace facet::cli {
namespace {

// The parts of a frame an output reads: its image and surface buffers (not its window depth,
// which only the single image's "why is nothing drawn" reads), into buffers already as large.
void copyFrame(const Frame& from, Frame& to) {
    to.width = from.width;
    to.height = from.height;
    to.firstRow = from.firstRow;
    to.rgba.assign(from.rgba.begin(), from.rgba.end());
    to.eyeDepth.assign(from.eyeDepth.begin(), from.eyeDepth.end());
    to.normals.assign(from.normals.begin(), from.normals.end());
    to.instanceId.assign(from.instanceId.begin(), from.instanceId.end());
    to.triangleId.assign(from.triangleId.begin(), from.triangleId.end());
    to.visibleLines = from.visibleLines;
    to.hiddenLines = from.hiddenLines;
}

}  // namespace

FrameWriter::FrameWriter(int threads, int queued) : queued_(queued) {
    for (int i = 0; i < threads; ++i) threads_.emplace_back([this] { work(); });
}

FrameWriter::~FrameWriter() {
    {
        std::lock_guard<std::mutex> lock(mutex_);
        stopping_ = true;
    }
    changed_.notify_all();
    for (std::thread& t : threads_) t.join();
}

void FrameWriter::submit(const Frame& frame, std::function<void(const Frame&)> write) {
    std::unique_ptr<Frame> copy;
    {
        std::unique_lock<std::mutex> lock(mutex_);
        changed_.wait(lock, [&] { return int(tasks_.size()) < queued_ || error_; });
        if (error_) std::rethrow_exception(error_);
        if (!spare_.empty()) copy = std::move(spare_.back()), spare_.pop_back();
    }
    if (!copy) copy = std::make_unique<Frame>();
    copyFrame(frame, *copy);
    {
        std::lock_guard<std::mutex> lock(mutex_);
        tasks_.push_back({std::move(copy), std::move(write)});
    }
    changed_.notify_all();
}

void FrameWriter::finish() {
    std::unique_lock<std::mutex> lock(mutex_);
    changed_.wait(lock, [&] { return (tasks_.empty() && busy_ == 0) || error_; });
    if (error_) std::rethrow_exception(error_);
}

bool FrameWriter::failed() {
    std::lock_guard<std::mutex> lock(mutex_);
    return bool(error_);
}

void FrameWriter::work() {
    for (;;) {
        Task task;
        {
            std::unique_lock<std::mutex> lock(mutex_);
            changed_.wait(lock, [&] { return !tasks_.empty() || stopping_; });
            if (tasks_.empty()) return;
            task = std::move(tasks_.front());
            tasks_.pop_front();
            ++busy_;
        }
        changed_.notify_all();
        std::exception_ptr error;
        try {
            if (!failed()) task.write(*task.frame);  // after a failure, none of the rest
        } catch (...) {
            error = std::current_exception();
        }
        {
            std::lock_guard<std::mutex> lock(mutex_);
            --busy_;
            if (error && !error_) error_ = error;
            spare_.push_back(std::move(task.frame));
        }
        changed_.notify_all();
    }
}

}  // namespace facet::cli
