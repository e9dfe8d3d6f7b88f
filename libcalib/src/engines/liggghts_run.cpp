// Running LIGGGHTS on a deck (liggghts_engine.hpp): export into a folder, one process (or mpirun),
// its log checked for the ERROR line, the dumps read back.
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>

#include <chrono>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <stdexcept>

#include <fmt/format.h>

#include "demcal/calib/liggghts_engine.hpp"
#include "text_trim.hpp"

namespace demcal::calib {

namespace fs = std::filesystem;

namespace {

/// Single quotes for the shell (a path with spaces or quotes stays one word).
std::string shell_quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

std::string on_path(const std::string& name) {
  const char* path = std::getenv("PATH");
  std::stringstream ss(path ? path : "");
  std::string dir;
  while (std::getline(ss, dir, ':')) {
    if (dir.empty()) continue;
    const fs::path p = fs::path(dir) / name;
    std::error_code ec;
    // As the shell skips folders. Absolute: the run starts it from its own temporary folder.
    if (::access(p.c_str(), X_OK) == 0 && !fs::is_directory(p, ec)) return fs::absolute(p, ec).string();
  }
  return "";
}

/// The first line of the log with "ERROR" (LIGGGHTS' own message), or its last non-blank lines
/// joined by " | ": one line either way, so that a summary that quotes it stays one line.
std::string log_error(const fs::path& log) {
  std::ifstream in(log);
  std::string line, tail;
  std::vector<std::string> last;
  while (std::getline(in, line)) {
    line = trim(line);
    if (line.find("ERROR") != std::string::npos) return line;
    if (line.empty()) continue;
    last.push_back(line);
    if (last.size() > 5) last.erase(last.begin());
  }
  for (const auto& l : last) tail += (tail.empty() ? "" : " | ") + l;
  return tail.empty() ? "(no output)" : tail;
}

}  // namespace

bool LiggghtsRunOptions::IsValid(std::string* error) const {
  std::string e;
  if (mpi_ranks < 1) e = fmt::format("mpi_ranks must be >= 1, got {}", mpi_ranks);
  else export_options.IsValid(&e);
  if (error) *error = e;
  return e.empty();
}

std::string find_liggghts(const std::string& command) {
  const std::string name = command.empty() ? "liggghts" : command;
  if (name.find('/') != std::string::npos) {
    std::error_code ec;
    if (fs::is_directory(name, ec))
      throw std::invalid_argument(fmt::format(
          "LIGGGHTS executable {} is a folder, not an executable: give the path of the liggghts program itself "
          "(Debian package `liggghts`: /usr/bin/liggghts)", name));
    // Absolute: the run starts it from its own temporary folder, where ./liggghts is not found.
    if (::access(name.c_str(), X_OK) == 0) return fs::absolute(name, ec).string();
    throw std::invalid_argument(fmt::format(
        "LIGGGHTS executable {} is missing or not executable (Debian package `liggghts`: apt-get install liggghts)", name));
  }
  const std::string found = on_path(name);
  if (found.empty())
    throw std::invalid_argument(fmt::format(
        "LIGGGHTS ('{}') is not on PATH: install the Debian package `liggghts` (apt-get install liggghts) "
        "or give its path with --liggghts", name));
  return found;
}

LiggghtsRun run_liggghts(const io::Deck& deck, const refsolver::Options& options, const LiggghtsRunOptions& run) {
  std::string error;
  if (!run.IsValid(&error)) throw std::invalid_argument("LIGGGHTS run: " + error);
  const std::string exe = find_liggghts(run.command);
  std::string mpirun;
  if (run.mpi_ranks > 1) {
    mpirun = on_path("mpirun");
    if (mpirun.empty()) throw std::runtime_error("mpirun is not on PATH (Debian: openmpi-bin) for --mpi > 1");
  }
  io::LiggghtsExportOptions eo = run.export_options;
  if (options.duration > 0) eo.duration = options.duration;
  if (options.save_interval > 0) eo.save_interval = options.save_interval;
  if (options.time_step > 0) eo.time_step = options.time_step;

  LiggghtsRun out;
  out.script = io::export_liggghts(deck, eo);
  fs::path dir = run.work_dir;
  const bool temporary = dir.empty();
  if (temporary) {
    std::random_device rd;
    dir = fs::temp_directory_path() / fmt::format("demcal-liggghts-{}-{:x}", ::getpid(), rd());
  }
  io::write_liggghts(out.script, dir.string());
  out.work_dir = dir.string();

  std::string cmd = "cd " + shell_quote(dir.string()) + " && ";
  if (!mpirun.empty())
    cmd += fmt::format("{} {}--oversubscribe -np {} ", shell_quote(mpirun), ::geteuid() == 0 ? "--allow-run-as-root " : "",
                       run.mpi_ranks);
  cmd += shell_quote(exe) + " -in " + shell_quote(out.script.main_file) +
         " -log log.liggghts -echo none -nocite > screen.liggghts 2>&1";
  const auto t0 = std::chrono::steady_clock::now();
  const int status = std::system(cmd.c_str());
  out.wall_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  auto cleanup = [&] {
    std::error_code ec;
    if (temporary && !run.keep) fs::remove_all(dir, ec);
  };
  if (status != 0) {
    const std::string why = log_error(dir / "screen.liggghts");
    cleanup();
    // The shell reports a child ended by signal N as exit code 128 + N; the shell itself may be
    // signalled too (Ctrl-C reaches the whole foreground group).
    int signal = 0;
    if (WIFSIGNALED(status)) signal = WTERMSIG(status);
    else if (WIFEXITED(status) && WEXITSTATUS(status) > 128) signal = WEXITSTATUS(status) - 128;
    if (signal != 0) {
      if (signal == SIGINT) std::raise(SIGINT);
      throw LiggghtsInterrupted(fmt::format("LIGGGHTS was ended by signal {} ({})", signal, ::strsignal(signal)));
    }
    const int code = WIFEXITED(status) ? WEXITSTATUS(status) : status;
    // 126 and 127 are the shell's own: it found no program to run (a script's `#!` interpreter
    // missing counts as the script not found; so does, from the dynamic loader, a shared library
    // the program needs) or could not execute it. Nothing about the scene.
    if (WIFEXITED(status) && (code == 126 || code == 127))
      throw LiggghtsNotRunnable(fmt::format(
          "the LIGGGHTS executable {}{} could not be run (exit code {}, the shell's \"{}\": {}): check that it is "
          "the liggghts program and that it starts (`EXE -h` runs: a shared library it needs, or an interpreter "
          "named on a script's #! line, must exist)",
          exe, mpirun.empty() ? "" : " (through " + mpirun + ")", code,
          code == 127 ? "command not found" : "cannot execute", why));
    throw std::runtime_error(fmt::format("LIGGGHTS failed (exit code {}): {}", code, why));
  }
  try {
    out.trajectory = read_liggghts_dumps(deck, out.script, dir.string());
  } catch (...) {
    cleanup();
    throw;
  }
  out.steps = out.script.steps;
  cleanup();
  return out;
}

}  // namespace demcal::calib
