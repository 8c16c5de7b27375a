#include "traces/background_writer.h"

#include <cerrno>
#include <csignal>

#include <pthread.h>
#include <unistd.h>

namespace tte::traces {

background_writer& background_writer::shared() {
    static background_writer writer;
    return writer;
}

background_writer::~background_writer() {
    std::unique_lock<std::mutex> lock(mutex_);
    stop(lock);
}

void background_writer::acquire() {
    std::lock_guard<std::mutex> lock(mutex_);
    if (users_++ > 0) return;
    stop_ = false;
    idle_ = false;
    if (jobs_.empty()) jobs_.resize(16);
    // The thread takes no signal: SIGINT/SIGTERM stop the run on the simulation's thread, and
    // a write interrupted there would only be retried.
    sigset_t all, before;
    sigfillset(&all);
    pthread_sigmask(SIG_BLOCK, &all, &before);
    thread_ = std::thread([this] { run(); });
    pthread_sigmask(SIG_SETMASK, &before, nullptr);
}

void background_writer::release() {
    std::unique_lock<std::mutex> lock(mutex_);
    if (users_ == 0 || --users_ > 0) return;
    stop(lock);
}

void background_writer::stop(std::unique_lock<std::mutex>& lock) {
    // Decided under the lock (no acquire() in between); the thread ends after the jobs still
    // queued, and is joined without the lock it needs for them.
    stop_ = true;
    std::thread ending = std::move(thread_);
    lock.unlock();
    work_.notify_one();
    if (ending.joinable()) ending.join();
}

void background_writer::submit(channel& c, int fd, const std::uint8_t* bytes, std::size_t n) {
    bool wake = false;
    {
        std::lock_guard<std::mutex> lock(mutex_);
        if (count_ == jobs_.size()) {   // full: unroll the ring into one twice as large
            std::vector<job> larger(2 * jobs_.size());
            for (std::size_t i = 0; i < count_; ++i) larger[i] = jobs_[(head_ + i) % jobs_.size()];
            jobs_.swap(larger);
            head_ = 0;
        }
        jobs_[(head_ + count_) % jobs_.size()] = {&c, fd, bytes, n};
        ++count_;
        ++c.in_flight;
        // A busy thread finds the job when it looks again: waking it costs a system call.
        wake = idle_;
    }
    if (wake) work_.notify_one();
}

int background_writer::wait(channel& c) {
    std::unique_lock<std::mutex> lock(mutex_);
    done_.wait(lock, [&] { return c.in_flight == 0; });
    return c.error;
}

void background_writer::run() {
    std::unique_lock<std::mutex> lock(mutex_);
    for (;;) {
        if (count_ == 0) {
            if (stop_) return;
            idle_ = true;
            work_.wait(lock, [this] { return count_ > 0 || stop_; });
            idle_ = false;
            continue;
        }
        const job j = jobs_[head_];
        head_ = (head_ + 1) % jobs_.size();
        --count_;
        const bool skip = j.owner->error != 0;   // nothing after a failed write
        lock.unlock();
        const int error = skip ? 0 : write_all(j.fd, j.bytes, j.n);
        lock.lock();
        if (error != 0 && j.owner->error == 0) j.owner->error = error;
        if (--j.owner->in_flight == 0) done_.notify_all();
    }
}

int background_writer::write_all(int fd, const std::uint8_t* bytes, std::size_t n) {
    while (n > 0) {
        const ssize_t w = ::write(fd, bytes, n);
        if (w < 0 && errno == EINTR) continue;
        if (w <= 0) return w < 0 ? errno : EIO;
        bytes += w;
        n -= static_cast<std::size_t>(w);
    }
    return 0;
}

} // namespace tte::traces
