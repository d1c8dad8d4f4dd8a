// The fixture of the CLI tests: runs the real build/animat binary in a shell, with a temporary
// folder per test, and compares file trees before and after.
#pragma once

#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

namespace animat_test {

namespace fs = std::filesystem;

inline const std::string kHeader = "format: animat-experiment\nversion: 1\n";
// A few generations in well under a second.
inline const std::string kTiny =
    kHeader +
    "name: tiny\n"
    "development: {steps: 200, max_cells: 12}\n"
    "tests: {locomotion_steps: 200, settle_steps: 20, food_steps: 200}\n"
    "fitness: {t_max: 200}\n"
    "ga: {population: 6, elitism: 1, tournament: 2, max_generations: 3}\n"
    "output: {checkpoint_every: 2}\n";

// An adult body driven by a waveform: what crossval, replay and analyze can run at once.
inline const std::string kScene = kHeader +
                                  "name: scene\nscene:\n  start: body\n  rows: [2, 1]\n"
                                  "  controller: waveform\ncrossval:\n  horizons: [1, 3]\n";
inline const std::string kEmbryo = ANIMAT_SOURCE_DIR "/experiments/genomes/embryo_1015.yaml";

struct Result {
  int code;
  std::string out, err;
};

inline std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

inline bool has(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

inline int lines(const std::string& s) {
  return static_cast<int>(std::count(s.begin(), s.end(), '\n'));
}

// A CSV the program wrote without its first line, which must be the provenance comment
// (base/provenance.h); empty when it is not.
inline std::string csv_body(const std::string& csv) {
  if (csv.rfind("# provenance: version=", 0) != 0 || csv.find("; commit=") == std::string::npos)
    return {};
  return csv.substr(csv.find('\n') + 1);
}

// A champion file without the lines that say which session wrote it (its start time, threads
// and ranks): what an uninterrupted and a resumed run, or two processes, must agree on.
inline std::string unsessioned(const std::string& champion) {
  std::istringstream in(champion);
  std::string line, out;
  while (std::getline(in, line))
    if (line.rfind("  started: ", 0) != 0 && line.rfind("  threads: ", 0) != 0 &&
        line.rfind("  ranks: ", 0) != 0)
      out += line + "\n";
  return out;
}

// Only the columns of generations.csv that do not measure time: what an uninterrupted and a
// resumed run must agree on.
inline std::string untimed(const std::string& csv) {
  std::istringstream in(csv);
  std::string line, out;
  while (std::getline(in, line)) {
    std::size_t cut = 0;
    for (int k = 0; k < 11 && cut != std::string::npos; ++k) cut = line.find(',', cut + 1);
    out += line.substr(0, cut) + "\n";
  }
  return out;
}

// Every entry below root (links not followed): its kind and, for files, its content.
inline std::map<std::string, std::string> tree(const fs::path& root) {
  std::map<std::string, std::string> out;
  for (auto it = fs::recursive_directory_iterator(root); it != fs::recursive_directory_iterator();
       ++it) {
    const std::string name = fs::relative(it->path(), root).string();
    const fs::file_status st = it->symlink_status();
    if (fs::is_symlink(st))
      out[name] = "link -> " + fs::read_symlink(it->path()).string();
    else if (fs::is_directory(st))
      out[name] = "folder";
    else if (fs::is_regular_file(st))
      out[name] = "file: " + slurp(it->path());
    else
      out[name] = "special";
  }
  return out;
}

class Cli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("animat_cli_test_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  Result run(const std::string& args, const std::string& env = "") {
    const std::string cmd = env + (env.empty() ? "" : " ") + std::string(ANIMAT_BINARY) + " " +
                            args + " >" + (dir_ / "out").string() + " 2>" + (dir_ / "err").string();
    const int status = std::system(cmd.c_str());
    return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, slurp(dir_ / "out"), slurp(dir_ / "err")};
  }
  fs::path write(const std::string& name, const std::string& text) {
    fs::create_directories((dir_ / name).parent_path());
    std::ofstream(dir_ / name, std::ios::binary) << text;
    return dir_ / name;
  }
  fs::path dir_;
};

}  // namespace animat_test
