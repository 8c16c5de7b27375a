// background_writer: buffers reach their files whole and in submission order, a failed write
// stops its channel only, and the thread comes and goes with its users.
#include <gtest/gtest.h>

#include <fcntl.h>
#include <pthread.h>
#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstdlib>
#include <cstdint>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "tests/support/test_paths.h"
#include "traces/background_writer.h"

namespace tte {
namespace {

using traces::background_writer;

std::vector<std::uint8_t> read_all(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

int create(const std::string& path) { return ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644); }

// Buffer b of a file: `bytes` bytes, each (b * 7 + i) mod 251, so a buffer out of place, cut
// short or written twice changes the file.
std::vector<std::uint8_t> buffer(int b, std::size_t bytes) {
    std::vector<std::uint8_t> v(bytes);
    for (std::size_t i = 0; i < bytes; ++i) v[i] = static_cast<std::uint8_t>((b * 7 + i) % 251);
    return v;
}

TEST(background_writer, buffers_of_several_channels_reach_each_file_in_submission_order) {
    const std::string dir = test::scratch_dir("background_writer_order");
    background_writer& w = background_writer::shared();
    w.acquire();
    constexpr int files = 3, buffers = 40;
    std::vector<int> fds;
    std::vector<background_writer::channel> channels(files);
    std::vector<std::vector<std::vector<std::uint8_t>>> data(files);
    std::vector<std::vector<std::uint8_t>> expected(files);
    for (int f = 0; f < files; ++f) {
        fds.push_back(create(dir + "/f" + std::to_string(f)));
        ASSERT_GE(fds.back(), 0);
        for (int b = 0; b < buffers; ++b) {
            // Sizes from 1 byte to about 100 kB, different per file.
            data[f].push_back(buffer(b + 100 * f, 1 + static_cast<std::size_t>((b * 2654435761u + f * 977u) % 100'000)));
            expected[f].insert(expected[f].end(), data[f].back().begin(), data[f].back().end());
        }
    }
    // Interleaved across the channels, all queued before any wait: the queue grows past its
    // first capacity (16 jobs).
    for (int b = 0; b < buffers; ++b)
        for (int f = 0; f < files; ++f)
            w.submit(channels[f], fds[f], data[f][b].data(), data[f][b].size());
    for (int f = 0; f < files; ++f) {
        EXPECT_EQ(w.wait(channels[f]), 0);
        EXPECT_EQ(channels[f].in_flight, 0);
        ::close(fds[f]);
        EXPECT_EQ(read_all(dir + "/f" + std::to_string(f)), expected[f]) << "file " << f;
    }
    w.release();
}

TEST(background_writer, a_failed_write_reports_its_errno_and_stops_only_its_channel) {
    if (::access("/dev/full", W_OK) != 0) GTEST_SKIP() << "no /dev/full";
    const std::string dir = test::scratch_dir("background_writer_error");
    background_writer& w = background_writer::shared();
    w.acquire();
    const int full = ::open("/dev/full", O_WRONLY);
    const int good = create(dir + "/good");
    ASSERT_GE(full, 0);
    ASSERT_GE(good, 0);
    background_writer::channel failing, fine;
    const auto a = buffer(1, 5000), b = buffer(2, 7000);
    w.submit(failing, full, a.data(), a.size());
    w.submit(fine, good, a.data(), a.size());
    w.submit(failing, good, b.data(), b.size());   // after the failure: not written
    w.submit(fine, good, b.data(), b.size());
    EXPECT_EQ(w.wait(failing), ENOSPC);
    EXPECT_EQ(w.wait(fine), 0);
    ::close(full);
    ::close(good);
    std::vector<std::uint8_t> expected(a);
    expected.insert(expected.end(), b.begin(), b.end());
    EXPECT_EQ(read_all(dir + "/good"), expected);
    w.release();
}

TEST(background_writer, release_by_the_last_user_finishes_every_write_and_the_thread_comes_back) {
    const std::string dir = test::scratch_dir("background_writer_release");
    background_writer& w = background_writer::shared();
    for (int round = 0; round < 3; ++round) {
        w.acquire();
        w.acquire();   // two users: the first release leaves the thread running
        const std::string path = dir + "/r" + std::to_string(round);
        const int fd = create(path);
        ASSERT_GE(fd, 0);
        background_writer::channel c;
        std::vector<std::vector<std::uint8_t>> data;
        std::vector<std::uint8_t> expected;
        for (int b = 0; b < 20; ++b) {
            data.push_back(buffer(b + round, 30'000));
            expected.insert(expected.end(), data.back().begin(), data.back().end());
        }
        for (const auto& d : data) w.submit(c, fd, d.data(), d.size());
        w.release();
        w.release();   // the last: returns once the queue is written
        EXPECT_EQ(c.in_flight, 0);
        ::close(fd);
        EXPECT_EQ(read_all(path), expected) << "round " << round;
    }
    w.release();   // no user left: nothing happens
}

TEST(background_writer, a_user_left_at_exit_still_gets_its_writes_done) {
    // exit() with the thread running (a user that never released): the writer's destructor
    // finishes the queue and joins, instead of std::terminate for a joinable thread.
    const std::string path = test::scratch_dir("background_writer_exit") + "/left";
    const auto data = buffer(9, 200'000);
    EXPECT_EXIT(
        {
            background_writer& w = background_writer::shared();
            w.acquire();
            static background_writer::channel c;
            const int fd = create(path);
            for (int i = 0; i < 5; ++i) w.submit(c, fd, data.data(), data.size());
            std::exit(3);
        },
        ::testing::ExitedWithCode(3), "");
    std::vector<std::uint8_t> expected;
    for (int i = 0; i < 5; ++i) expected.insert(expected.end(), data.begin(), data.end());
    EXPECT_EQ(read_all(path), expected);
}

volatile std::sig_atomic_t handled = 0;   // 1: on the test's thread, 2: on another
pthread_t test_thread;
void on_usr1(int) { handled = pthread_equal(pthread_self(), test_thread) ? 1 : 2; }

TEST(background_writer, its_thread_takes_no_signal) {
    // A process-directed signal goes to a thread that does not block it. With the test's
    // thread blocking it, a writer that took signals would run the handler at once; one that
    // blocks them leaves the signal pending until the test's thread takes it (as the
    // simulation's thread takes SIGINT/SIGTERM, to stop the run).
    background_writer& w = background_writer::shared();
    test_thread = pthread_self();
    struct sigaction act{}, old{};
    act.sa_handler = on_usr1;
    sigaction(SIGUSR1, &act, &old);
    w.acquire();
    sigset_t usr1, before;
    sigemptyset(&usr1);
    sigaddset(&usr1, SIGUSR1);
    pthread_sigmask(SIG_BLOCK, &usr1, &before);
    ::kill(::getpid(), SIGUSR1);
    ::usleep(100'000);   // time for another thread to take it
    EXPECT_EQ(handled, 0) << "the writer's thread ran the handler";
    pthread_sigmask(SIG_SETMASK, &before, nullptr);   // pending: delivered here, now
    EXPECT_EQ(handled, 1);
    w.release();
    sigaction(SIGUSR1, &old, nullptr);
}

} // namespace
} // namespace tte
