// SPDX-License-Identifier: MIT
#include "donut/files/write_all.hpp"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/time.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <ctime>
#include <string>
#include <thread>

#include "donut/files/unique_fd.hpp"

namespace donut {
namespace {

struct Pipe {
  UniqueFd read_end;
  UniqueFd write_end;
};

Pipe make_pipe(int flags = 0) {
  int ends[2] = {-1, -1};
  EXPECT_EQ(::pipe2(ends, O_CLOEXEC | flags), 0);
  return {UniqueFd(ends[0]), UniqueFd(ends[1])};
}

// Bytes that show where they were cut or reordered: no two 251-byte stretches alike in a row.
std::string pattern(std::size_t size) {
  std::string bytes(size, '\0');
  for (std::size_t at = 0; at < size; ++at) {
    bytes[at] = static_cast<char>(at % 251);
  }
  return bytes;
}

// Everything from `fd` until its write end closes, in reads of at most `chunk` bytes.
std::string read_to_end(int fd, std::size_t chunk) {
  std::string got;
  std::string buffer(chunk, '\0');
  for (;;) {
    const ssize_t read = ::read(fd, buffer.data(), buffer.size());
    if (read > 0) {
      got.append(buffer, 0, static_cast<std::size_t>(read));
    } else if (read == 0 || errno != EINTR) {
      return got;
    }
  }
}

// A pipe that holds at most a page: every large write to it is short.
void shrink(int fd) {
  ::fcntl(fd, F_SETPIPE_SZ, 4096);
}

double thread_cpu_seconds() {
  timespec now{};
  ::clock_gettime(CLOCK_THREAD_CPUTIME_ID, &now);
  return static_cast<double>(now.tv_sec) + static_cast<double>(now.tv_nsec) * 1e-9;
}

TEST(WriteAll, ShortWritesGoOnWhereTheyStopped) {
  Pipe pipe = make_pipe();
  shrink(pipe.write_end.get());
  const std::string bytes = pattern(std::size_t{1} << 20);
  std::string got;
  std::thread reader([&] { got = read_to_end(pipe.read_end.get(), 1000); });
  EXPECT_EQ(write_all(pipe.write_end.get(), bytes), 0);
  pipe.write_end.reset();
  reader.join();
  EXPECT_EQ(got, bytes);
}

std::atomic<int> g_interruptions{0};
extern "C" {
static void count_interruption(int /*signal*/) {
  g_interruptions.fetch_add(1);
}
}  // extern "C"

TEST(WriteAll, InterruptedWritesAreTriedAgain) {
  // SIGALRM every millisecond, without SA_RESTART: a write blocked on the full pipe returns
  // EINTR (or what it managed) each time.
  struct sigaction action {};
  action.sa_handler = count_interruption;
  sigemptyset(&action.sa_mask);
  struct sigaction before {};
  ASSERT_EQ(::sigaction(SIGALRM, &action, &before), 0);
  Pipe pipe = make_pipe();
  shrink(pipe.write_end.get());
  const std::string bytes = pattern(std::size_t{256} << 10);
  std::string got;
  std::atomic<bool> written{false};
  std::thread reader([&] {
    // Held up until the alarm has interrupted the writer a few times.
    while (g_interruptions.load() < 5 && !written.load()) {
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    got = read_to_end(pipe.read_end.get(), 512);
  });
  sigset_t alarm_only;
  sigemptyset(&alarm_only);
  sigaddset(&alarm_only, SIGALRM);
  ::pthread_sigmask(SIG_UNBLOCK, &alarm_only, nullptr);
  const itimerval every_millisecond{{0, 1000}, {0, 1000}};
  ::setitimer(ITIMER_REAL, &every_millisecond, nullptr);
  errno = 1234;
  const int error = write_all(pipe.write_end.get(), bytes);
  const int errno_after = errno;
  const itimerval off{};
  ::setitimer(ITIMER_REAL, &off, nullptr);
  written = true;
  pipe.write_end.reset();
  reader.join();
  ::sigaction(SIGALRM, &before, nullptr);
  EXPECT_EQ(error, 0);
  EXPECT_EQ(errno_after, 1234);
  EXPECT_GE(g_interruptions.load(), 5);
  EXPECT_EQ(got, bytes);
}

TEST(WriteAll, NonBlockingDescriptorThatFillsIsWaitedForAsleep) {
  Pipe pipe = make_pipe(O_NONBLOCK);
  shrink(pipe.write_end.get());
  // Full: the next write would say EAGAIN.
  const std::string filler(4096, 'x');
  while (::write(pipe.write_end.get(), filler.data(), filler.size()) > 0) {
  }
  ASSERT_EQ(errno, EAGAIN);
  const std::string bytes = pattern(std::size_t{64} << 10);
  std::string got;
  std::thread reader([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(500));  // a reader that stalls
    ::fcntl(pipe.read_end.get(), F_SETFL, 0);
    got = read_to_end(pipe.read_end.get(), 4096);
  });
  const double cpu_before = thread_cpu_seconds();
  const int error = write_all(pipe.write_end.get(), bytes);
  const double cpu_spent = thread_cpu_seconds() - cpu_before;
  pipe.write_end.reset();
  reader.join();
  EXPECT_EQ(error, 0);
  ASSERT_GT(got.size(), bytes.size());
  EXPECT_EQ(got.find_first_not_of('x'), got.size() - bytes.size());  // the filler, then all
  EXPECT_TRUE(got.ends_with(bytes));
  // A spinning writer would spend the reader's whole stall on the CPU.
  EXPECT_LT(cpu_spent, 0.25) << "write_all spun while the pipe was full";
}

TEST(WriteAll, ReportsTheErrorThatStopsIt) {
  const auto previous = std::signal(SIGPIPE, SIG_IGN);
  Pipe pipe = make_pipe(O_NONBLOCK);
  pipe.read_end.reset();
  EXPECT_EQ(write_all(pipe.write_end.get(), "lost"), EPIPE);
  EXPECT_EQ(write_all(-1, "lost"), EBADF);
  EXPECT_EQ(write_all(pipe.write_end.get(), ""), 0);
  std::signal(SIGPIPE, previous);
}

TEST(UniqueFd, ClosesWhatItHoldsOnceAndOnlyThat) {
  int ends[2] = {-1, -1};
  ASSERT_EQ(::pipe(ends), 0);
  {
    UniqueFd read_end(ends[0]);
    UniqueFd moved(std::move(read_end));
    EXPECT_FALSE(read_end.valid());  // NOLINT(bugprone-use-after-move): moved from, by design
    EXPECT_EQ(moved.get(), ends[0]);
    UniqueFd write_end(ends[1]);
    EXPECT_EQ(write_end.release(), ends[1]);
    EXPECT_FALSE(write_end.valid());
  }
  EXPECT_EQ(::fcntl(ends[0], F_GETFD), -1);  // closed with its last owner
  EXPECT_NE(::fcntl(ends[1], F_GETFD), -1);  // released: still open
  UniqueFd taken(ends[1]);
  UniqueFd other;
  other = std::move(taken);
  EXPECT_EQ(other.reset(), 0);
  EXPECT_EQ(::fcntl(ends[1], F_GETFD), -1);
}

}  // namespace
}  // namespace donut
