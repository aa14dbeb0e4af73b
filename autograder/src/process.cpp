#include "raylab/process.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstring>
#include <fstream>
#include <stdexcept>
#include <thread>

#include <fmt/format.h>

extern char** environ;

namespace raylab {
namespace {

/// How often a running program is checked on; short, since most programs here end in a second.
constexpr auto poll_interval = std::chrono::milliseconds(5);

/// Reads at most \p limit bytes of \p path; says whether there was more.
std::string read_capped(const std::filesystem::path& path, std::size_t limit, bool& truncated) {
  std::ifstream in(path, std::ios::binary);
  std::string text(limit, '\0');
  in.read(text.data(), static_cast<std::streamsize>(limit));
  text.resize(static_cast<std::size_t>(in.gcount()));
  truncated = in.peek() != std::ifstream::traits_type::eof();
  return text;
}

/// A temporary file name in the system's temporary folder, unique to this process and call.
std::filesystem::path capture_file(const char* what) {
  static int counter = 0;
  return std::filesystem::temp_directory_path() /
         fmt::format("raylab-{}-{}-{}.txt", ::getpid(), counter++, what);
}

}  // namespace

std::string ProcessResult::describe() const {
  if (timed_out) {
    return fmt::format("timed out after {:.1f} s and was killed", seconds);
  }
  if (signal) {
    return fmt::format("killed by signal {} ({})", *signal, strsignal(*signal));
  }
  if (exit_code) {
    return fmt::format("exit {}", *exit_code);
  }
  return "ended for an unknown reason";
}

ProcessResult run_process(const std::vector<std::string>& argv, const ProcessOptions& options) {
  if (argv.empty()) {
    throw std::invalid_argument("run_process: no program given");
  }
  const std::filesystem::path out_path = capture_file("out");
  const std::filesystem::path err_path = capture_file("err");

  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 1, out_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
  posix_spawn_file_actions_addopen(&actions, 2, err_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
  if (!options.working_directory.empty()) {
    posix_spawn_file_actions_addchdir_np(&actions, options.working_directory.c_str());
  }
  posix_spawnattr_t attributes;
  posix_spawnattr_init(&attributes);
  posix_spawnattr_setflags(&attributes, POSIX_SPAWN_SETPGROUP);
  posix_spawnattr_setpgroup(&attributes, 0);  // its own group, so a kill reaches its children

  std::vector<std::string> storage = argv;
  std::vector<char*> args;
  for (std::string& arg : storage) {
    args.push_back(arg.data());
  }
  args.push_back(nullptr);

  const auto start = std::chrono::steady_clock::now();
  pid_t pid = 0;
  const int spawned = posix_spawn(&pid, args[0], &actions, &attributes, args.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  posix_spawnattr_destroy(&attributes);
  if (spawned != 0) {
    std::filesystem::remove(out_path);
    std::filesystem::remove(err_path);
    throw std::runtime_error(fmt::format("cannot start {}: {}", argv[0], std::strerror(spawned)));
  }

  ProcessResult result;
  int status = 0;
  const auto limit = std::chrono::duration<double>(options.timeout_seconds);
  while (true) {
    const pid_t done = ::waitpid(pid, &status, WNOHANG);
    if (done == pid) {
      break;
    }
    if (done < 0 && errno != EINTR) {
      break;
    }
    if (std::chrono::steady_clock::now() - start > limit) {
      result.timed_out = true;
      ::kill(-pid, SIGKILL);
      ::waitpid(pid, &status, 0);
      break;
    }
    std::this_thread::sleep_for(poll_interval);
  }
  ::kill(-pid, SIGKILL);  // anything it left running in its group ends with it
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (!result.timed_out) {
    if (WIFEXITED(status)) {
      result.exit_code = WEXITSTATUS(status);
    } else if (WIFSIGNALED(status)) {
      result.signal = WTERMSIG(status);
    }
  }
  result.out = read_capped(out_path, options.max_captured_bytes, result.out_truncated);
  result.err = read_capped(err_path, options.max_captured_bytes, result.err_truncated);
  std::filesystem::remove(out_path);
  std::filesystem::remove(err_path);
  return result;
}

std::filesystem::path executable_folder() {
  std::error_code error;
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", error);
  if (error) {
    return std::filesystem::current_path();
  }
  return self.parent_path();
}

}  // namespace raylab
