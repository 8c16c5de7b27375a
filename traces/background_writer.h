#pragma once
// Writes buffers to files on a thread of its own, so that the simulation does not wait for
// the kernel's write path (a pcap of every port of star.yaml is 54 MB per simulated 10 s: the
// file system's buffered write of it was two thirds of what the capture added to the run).
//
// One writer for the process, running while at least one user holds it (users: the pcap
// captures; the thread ends with the last one, so a process that forks later has no thread).
// Each user has a `channel`: its buffers are written in the order submitted, by one thread,
// so a file's bytes are the same as with write(2) on the simulation's own thread. A buffer
// submitted stays the user's but must not be touched until wait() returns. After a failed
// write the channel writes nothing more and wait() returns the errno.
#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <mutex>
#include <thread>
#include <vector>

namespace tte::traces {

class background_writer {
  public:
    struct channel {
        int in_flight = 0;   // buffers submitted, not yet written (guarded by the writer's mutex)
        int error = 0;       // the first failed write's errno
    };

    // The process's writer; acquire() starts its thread for the first user, release() stops
    // it after the last one (every write submitted is done by then).
    static background_writer& shared();
    // At the process's end: the writes still queued are done (a user that never released,
    // e.g. a capture left open at exit(), would otherwise end the process in std::terminate).
    ~background_writer();
    void acquire();
    void release();

    // Queue `n` bytes at `bytes` for `fd`; done (or skipped after an error) in order.
    void submit(channel& c, int fd, const std::uint8_t* bytes, std::size_t n);
    // Until every buffer of `c` is written; returns c.error.
    int wait(channel& c);

  private:
    struct job {
        channel* owner;
        int fd;
        const std::uint8_t* bytes;
        std::size_t n;
    };
    void run();
    void stop(std::unique_lock<std::mutex>& lock);   // the thread, after its queue; unlocks
    static int write_all(int fd, const std::uint8_t* bytes, std::size_t n);   // 0 or errno

    std::mutex mutex_;
    std::condition_variable work_, done_;
    // A ring of jobs (its capacity grows while it is full, then stays: nothing is allocated
    // per buffer once warm). Guarded by mutex_, like everything below.
    std::vector<job> jobs_;
    std::size_t head_ = 0, count_ = 0;
    bool idle_ = false;    // the thread waits for work (only then is it woken)
    bool stop_ = false;
    int users_ = 0;
    std::thread thread_;
};

} // namespace tte::traces
