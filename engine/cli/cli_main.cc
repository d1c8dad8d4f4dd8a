// build/animat: the command-line entry point. Bad input of any kind ends with one line on
// stderr and exit code 2; no exception leaves main. An evolve stopped by SIGINT or SIGTERM
// ends with a line saying what was saved, and exit code 128 + the signal (under mpirun on every
// rank, the others silent). Output that could not be written to standard output (a full disk, a
// closed pipe) ends with exit code 2 too.
#include <CLI/CLI.hpp>

#include <fcntl.h>
#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <system_error>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "base/atomic_file.h"
#include "base/input_error.h"
#include "base/provenance.h"
#include "engine/cli/cli_analyze.h"
#include "engine/cli/cli_assay.h"
#include "engine/cli/cli_bench.h"
#include "engine/cli/cli_config.h"
#include "engine/cli/cli_crossval.h"
#include "engine/cli/cli_evolve.h"
#include "engine/cli/cli_genome.h"
#include "engine/cli/cli_mpi.h"
#include "engine/cli/cli_numbers.h"
#include "engine/cli/cli_plot.h"
#include "engine/cli/cli_plugins.h"
#include "engine/cli/cli_replay.h"
#include "engine/cli/cli_robustness.h"
#include "engine/cli/cli_suggest.h"
#include "engine/cli/cli_summary.h"
#include "engine/evolution/evolution_run.h"

namespace {

// On rank 0 of a run under mpirun the other ranks wait for it: an error ends them all.
int ended(int code) {
  if (animat::mpi::size() > 1 && code != 0) animat::mpi::abort(code);
  return code;
}

// A command stopped by a signal leaves no temporary file of an output it was writing (evolve
// installs its own handlers, which stop a run after its generation).
extern "C" void on_fatal_signal(int sig) {
  animat::remove_pending_temp_files();
  ::signal(sig, SIG_DFL);
  ::raise(sig);
}

// Every catchable signal whose default action ends the process: a scheduler's time-limit
// warning (SIGUSR1, SIGALRM, SIGXCPU) and a fault alike. An output over `ulimit -f` is an error
// of its write (EFBIG), reported like a full disk, not a kill (SIGXFSZ ignored).
void remove_temp_files_on_signals() {
  struct sigaction sa {};
  sa.sa_handler = on_fatal_signal;
  sigemptyset(&sa.sa_mask);
  for (const int sig : {SIGINT,  SIGTERM,   SIGHUP,  SIGPIPE, SIGQUIT, SIGUSR1,  SIGUSR2,
                        SIGALRM, SIGVTALRM, SIGPROF, SIGXCPU, SIGPOLL, SIGABRT,  SIGSEGV,
                        SIGBUS,  SIGFPE,    SIGILL,  SIGTRAP, SIGSYS,  SIGSTKFLT})
    ::sigaction(sig, &sa, nullptr);
  for (int sig = SIGRTMIN; sig <= SIGRTMAX; ++sig) ::sigaction(sig, &sa, nullptr);
  ::signal(SIGXFSZ, SIG_IGN);
}

// The last word of a command: never throws, even when standard error cannot be written (a full
// disk under a log file).
template <typename... Args>
void say(fmt::format_string<Args...> format, Args&&... args) noexcept {
  try {
    const std::string line = fmt::format(format, std::forward<Args>(args)...);
    (void)!::write(STDERR_FILENO, line.data(), line.size());
  } catch (...) {
  }
}

// Standard output is checked like any output file: what could not be written is an error.
int flushed(int code) {
  errno = 0;
  std::cout.flush();
  if (std::fflush(stdout) != 0 || std::ferror(stdout) || !std::cout) {
    const int err = errno;
    std::clearerr(stdout);
    say("animat: standard output: cannot write: {}\n", err ? std::strerror(err) : "write error");
    return code == 0 ? 2 : code;
  }
  return code;
}

// A closed standard stream's descriptor would go to the next file opened (a run's marker would
// receive the progress line): each is held by /dev/null, read-only, so writes to it still fail.
void hold_closed_standard_streams() {
  for (int fd = 0; fd <= 2; ++fd)
    if (::fcntl(fd, F_GETFD) == -1 && errno == EBADF) {
      const int held = ::open("/dev/null", O_RDONLY);
      if (held >= 0 && held != fd) {
        ::dup2(held, fd);
        ::close(held);
      }
    }
}

// A first argument that names no command gets the nearest command's name, and no arguments the
// list (CLI11 says "A subcommand is required" for both).
void check_command_name(CLI::App& app, int argc, char** argv) {
  std::vector<std::string> names;
  for (const CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; }))
    names.push_back(sub->get_name());
  const auto list = [&] { return fmt::format("{}", fmt::join(names, ", ")); };
  if (argc < 2)
    throw animat::InputError(fmt::format(
        "a command is required: one of {} (animat --help says what each does)", list()));
  const std::string first = argv[1];
  if (first.empty() || first[0] == '-') return;
  if (std::find(names.begin(), names.end(), first) != names.end()) return;
  if (const auto near = animat::closest_name(first, names))
    throw animat::InputError(fmt::format("unknown command '{}'; did you mean '{}'?", first, *near));
  throw animat::InputError(fmt::format("unknown command '{}'; the commands are {}", first, list()));
}

}  // namespace

int main(int argc, char** argv) {
  animat::note_start_time();
  hold_closed_standard_streams();
  remove_temp_files_on_signals();
  const animat::mpi::Session mpi(&argc, &argv);
  animat::note_command_line(argc, argv);
  CLI::App app{"animat: soft-bodied animats grown and driven by a gene regulatory network"};
  app.require_subcommand(1);
  app.set_version_flag("--version", animat::version_text(),
                       "Print the version, commit, compiler and build");
  animat::add_genome_command(app);
  animat::add_plugins_commands(app);
  animat::add_bench_commands(app);
  animat::add_config_commands(app);
  animat::add_crossval_command(app);
  animat::add_evolve_command(app, argc > 0 ? argv[0] : "animat");
  animat::add_replay_command(app);
  animat::add_analyze_command(app);
  animat::add_assay_command(app);
  animat::add_robustness_command(app);
  animat::add_plot_command(app);
  animat::add_summary_command(app);
  animat::check_numeric_options(app);
  try {
    check_command_name(app, argc, argv);
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return flushed(app.exit(e));
  } catch (const CLI::CallForAllHelp& e) {
    return flushed(app.exit(e));
  } catch (const CLI::CallForVersion& e) {
    return flushed(app.exit(e));
  } catch (const CLI::ParseError& e) {
    say("animat: {}\n", e.what());
    return ended(2);
  } catch (const animat::InputError& e) {
    say("animat: {}\n", e.what());
    return ended(2);
  } catch (const animat::Interrupted& e) {
    if (e.dir().empty())
      say("animat: {}\n", e.what());
    else
      say("animat: {}; continue with: {} evolve --resume {}\n", e.what(), argv[0],
          e.dir().string());
    // No abort: rank 0 has ended its workers with this code; under --runs each rank stops alone.
    return 128 + e.signal();
  } catch (const animat::mpi::Ended& e) {
    return e.code;
  } catch (const std::system_error& e) {
    // fmt::print throws this when standard output cannot be written.
    say("animat: {}{}\n", std::ferror(stdout) ? "standard output: " : "", e.what());
    return ended(2);
  } catch (const std::exception& e) {
    say("animat: {}\n", e.what());
    return ended(2);
  } catch (...) {
    say("animat: stopped by an unknown error\n");
    return ended(2);
  }
  return ended(flushed(0));
}
