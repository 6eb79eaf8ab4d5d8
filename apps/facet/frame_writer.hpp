// Frames encoded and written on threads of their own while the next ones are rendered: an image
// sequence's files (a turntable's, a dataset's views) cost the renderer a copy of each frame,
// and their encoding and the wait for the disk overlap the rendering.
#pragma once

#include <condition_variable>
#include <deque>
#include <exception>
#include <functional>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

#include <facet/render.hpp>

namespace facet::cli {

class FrameWriter {
  public:
    // `threads` writers; at most `queued` frames wait for one (the renderer waits beyond that).
    FrameWriter(int threads, int queued);
    ~FrameWriter();  // waits for what is queued; errors then are dropped (call finish())
    FrameWriter(const FrameWriter&) = delete;
    FrameWriter& operator=(const FrameWriter&) = delete;

    // A copy of the frame's image and buffers, to be written by `write` on a writer thread.
    void submit(const Frame& frame, std::function<void(const Frame&)> write);
    // Waits for every frame submitted to be written; rethrows the first error any write threw.
    void finish();

  private:
    struct Task {
        std::unique_ptr<Frame> frame;
        std::function<void(const Frame&)> write;
    };
    void work();
    bool failed();

    std::mutex mutex_;
    std::condition_variable changed_;
    std::deque<Task> tasks_;
    std::vector<std::unique_ptr<Frame>> spare_;  // frames written, their buffers kept for reuse
    int queued_, busy_ = 0;
    bool stopping_ = false;
    std::exception_ptr error_;
    std::vector<std::thread> threads_;
};

}  // namespace facet::cli
