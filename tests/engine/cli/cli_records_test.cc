// What the commands report and record beyond their results: summary's table of odd runs, a run
// directory's provenance and JSON Lines log, the progress of long jobs, and the notes about the
// environment.
#include <regex>

#include "tests/engine/cli/cli_fixture.h"

namespace animat_test {
namespace {

// The lines of `text` that begin with `prefix`.
std::vector<std::string> lines_with(const std::string& text, const std::string& prefix) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);)
    if (line.rfind(prefix, 0) == 0) out.push_back(line);
  return out;
}

int count(const std::string& text, const std::string& part) {
  int n = 0;
  for (std::size_t at = text.find(part); at != std::string::npos; at = text.find(part, at + 1)) ++n;
  return n;
}

// The cells of a Markdown table row: split at the bars that are not escaped.
std::vector<std::string> cells(const std::string& row) {
  std::vector<std::string> out(1);
  for (std::size_t k = 1; k + 1 < row.size(); ++k) {
    if (row[k] == '\\' && k + 2 < row.size()) {
      out.back() += row.substr(k, 2);
      ++k;
    } else if (row[k] == '|') {
      out.emplace_back();
    } else {
      out.back() += row[k];
    }
  }
  return out;
}

// The field of column `name` in a CSV row that begins with `start` (fields without commas or
// quotes before it).
std::string csv_field(const std::string& body, const std::string& start, const std::string& name) {
  const auto split = [](const std::string& line) {
    std::vector<std::string> out;
    std::istringstream fields(line);
    for (std::string f; std::getline(fields, f, ',');) out.push_back(f);
    return out;
  };
  const std::vector<std::string> head = split(body.substr(0, body.find('\n')));
  const std::size_t at = body.rfind("\n" + start);
  if (at == std::string::npos) return "(no row)";
  const std::vector<std::string> row = split(body.substr(at + 1, body.find('\n', at + 1) - at - 1));
  const std::size_t k = std::find(head.begin(), head.end(), name) - head.begin();
  return k < row.size() ? row[k] : "(no field)";
}

// A run name with a bar and a newline, a thread count that is no whole number and a
// generations.csv without its seconds: the table keeps its columns and says what is unknown.
TEST_F(Cli, SummaryEscapesNamesAndSaysWhatIsUnknown) {
  const fs::path exp = write("tiny.yaml", kTiny), odd = dir_ / "a|b\nc", untimed = dir_ / "untimed";
  ASSERT_EQ(run("evolve " + exp.string() + " --threads 1 --out " + (dir_ / "r").string()).code, 0);
  fs::copy(dir_ / "r", odd);
  fs::copy(dir_ / "r", untimed);
  std::string p = slurp(odd / "provenance.yaml");
  p.replace(p.find("    threads: 1\n"), 15, "    threads: 1e9\n");
  write("a|b\nc/provenance.yaml", p);
  std::string csv, line;
  std::istringstream in(slurp(untimed / "generations.csv"));
  while (std::getline(in, line)) {  // the seconds column and the one after it go
    std::size_t cut = 0;
    for (int k = 0; k < 11; ++k) cut = line.find(',', cut + 1);
    csv += line.substr(0, cut) + "\n";
  }
  write("untimed/generations.csv", csv);
  const fs::path out = dir_ / "s.csv";
  const Result r =
      run("summary '" + odd.string() + "' " + untimed.string() + " --csv " + out.string());
  ASSERT_EQ(r.code, 0) << r.err;
  const std::vector<std::string> rows = lines_with(r.out, "|");
  ASSERT_EQ(rows.size(), 4u) << r.out;
  const std::size_t columns = cells(rows[0]).size();
  for (const std::string& row : rows) EXPECT_EQ(cells(row).size(), columns) << row;
  EXPECT_EQ(cells(rows[2])[0], " a\\|b<br>c ") << rows[2];
  EXPECT_TRUE(std::regex_search(cells(rows[2])[3], std::regex("^ [0-9]+\\.[0-9] \\(unknown\\) $")))
      << rows[2];
  EXPECT_EQ(cells(rows[3])[3], " unknown (1) ") << rows[3];
  // The CSV: the name quoted whole, the unknown fields empty, the fitness at full precision.
  const std::string body = csv_body(slurp(out));
  EXPECT_EQ(body.find("\n\"a|b\nc\","), body.find('\n')) << body;
  const std::string champion = slurp(untimed / "champion.yaml");
  const std::size_t f = champion.find("  fitness: \"") + 12;
  const std::string fitness = champion.substr(f, champion.find('"', f) - f);
  EXPECT_EQ(csv_field(body, "untimed,", "fitness"), fitness) << body;
  EXPECT_EQ(csv_field(body, "untimed,", "minutes"), "") << body;
  EXPECT_EQ(csv_field(body, "untimed,", "threads"), "1") << body;
}

TEST_F(Cli, SummaryTakesTheFlagItAsksFor) {
  const fs::path examples = fs::path(ANIMAT_BINARY).parent_path() / "plugin_examples";
  fs::create_directories(dir_ / "mine");
  fs::copy_file(examples / "example_task.so", dir_ / "mine" / "example_task.so");
  const fs::path exp = write("e.yaml", kTiny + "task: distance\nplugin_dirs: [mine]\n");
  const fs::path run_dir = dir_ / "run", csv = dir_ / "s.csv";
  ASSERT_EQ(run("evolve --allow-plugin-dirs " + exp.string() + " --out " + run_dir.string()).code,
            0);
  const auto before = tree(run_dir);
  const Result refused = run("summary " + run_dir.string() + " --csv " + csv.string());
  EXPECT_EQ(refused.code, 2);
  EXPECT_EQ(lines(refused.err), 1) << refused.err;
  EXPECT_TRUE(has(refused.err, "plugin_dirs: ")) << refused.err;
  EXPECT_TRUE(has(refused.err, "give --allow-plugin-dirs")) << refused.err;
  EXPECT_TRUE(tree(run_dir) == before);
  EXPECT_FALSE(fs::exists(csv));
  const Result ok =
      run("summary --allow-plugin-dirs " + run_dir.string() + " --csv " + csv.string());
  EXPECT_EQ(ok.code, 0) << ok.err;
  EXPECT_TRUE(has(ok.out, "\n| run | 1 | 3 | ")) << ok.out;
}

// A fitness of the order of 1e299 (every food test worth -s_r): a few characters, not 300 digits.
TEST_F(Cli, AHugeFitnessIsPrintedCompactly) {
  std::string huge = kTiny;
  huge.replace(huge.find("fitness: {t_max: 200}"), 21, "fitness: {t_max: 100, s_r: 1e299}");
  const fs::path exp = write("tiny.yaml", huge);
  const fs::path run_dir = dir_ / "run", csv = dir_ / "s.csv";
  const Result e = run("evolve " + exp.string() + " --generations 1 --out " + run_dir.string());
  ASSERT_EQ(e.code, 0) << e.err;
  for (const std::string& line : lines_with(e.out, "generation "))
    EXPECT_LT(line.size(), 100u) << line;
  EXPECT_TRUE(has(e.out, "e+299 mean ")) << e.out;
  const Result s = run("summary " + run_dir.string() + " --csv " + csv.string());
  ASSERT_EQ(s.code, 0) << s.err;
  const std::string row = lines_with(s.out, "| run | 1 |").at(0);
  EXPECT_TRUE(std::regex_search(cells(row)[4], std::regex("^ -[0-9.]+e\\+299 $"))) << row;
  const std::string body = csv_body(slurp(csv));
  EXPECT_TRUE(
      std::regex_search(csv_field(body, "run,", "fitness"), std::regex("^-[0-9.]+e\\+299$")))
      << body;
}

// Every number of a CSV reads back as the text written at 17 significant digits (a field
// written at 6 would not: 12.3457 is 12.345700000000001).
TEST_F(Cli, CsvFilesHoldFullPrecision) {
  const fs::path assay = dir_ / "assay.csv", genomes = dir_ / "genomes.csv";
  ASSERT_EQ(run("assay " ANIMAT_SOURCE_DIR "/experiments/genomes/chemotactic_seed6.yaml "
                "--placements 2 --forage-tests 1 --csv " +
                assay.string())
                .code,
            0);
  ASSERT_EQ(run("crossval " ANIMAT_SOURCE_DIR "/experiments/crossval_embryo.yaml --genomes 2 "
                "--set crossval.genomes_seed=3 --set development.steps=300 --set "
                "tests.locomotion_steps=200 --csv " +
                genomes.string())
                .code,
            0);
  for (const fs::path& csv : {assay, genomes}) {
    const std::string body = csv_body(slurp(csv));
    std::istringstream in(body.substr(body.find('\n') + 1));
    int long_fields = 0;
    for (std::string line; std::getline(in, line);) {
      std::istringstream fields(line);
      for (std::string f; std::getline(fields, f, ',');) {
        if (f.find('.') == std::string::npos) continue;
        char text[64];
        std::snprintf(text, sizeof text, "%.17g", std::stod(f));
        EXPECT_EQ(f, text) << csv << ": " << line;
        long_fields += f.size() > 12;
      }
    }
    EXPECT_GT(long_fields, 0) << csv << ":\n" << body;
  }
}

TEST_F(Cli, ARunRecordsItsCommandLineEndAndExitStatus) {
  const fs::path exp = write("tiny.yaml", kTiny), run_dir = dir_ / "run";
  ASSERT_EQ(
      run("evolve " + exp.string() + " --generations 2 --seed 4 --out " + run_dir.string()).code,
      0);
  ASSERT_EQ(run("evolve --resume " + run_dir.string() + " --generations 3").code, 0);
  const std::string p = slurp(run_dir / "provenance.yaml");
  EXPECT_TRUE(has(p, "\n    argv: [\"" + std::string(ANIMAT_BINARY) + "\", \"evolve\", \"" +
                         exp.string() +
                         "\", \"--generations\", \"2\", \"--seed\", \"4\", \"--out\", \"" +
                         run_dir.string() + "\"]\n"))
      << p;
  EXPECT_TRUE(has(p, "    argv: [\"" + std::string(ANIMAT_BINARY) + "\", \"evolve\", \"--resume\""))
      << p;
  EXPECT_EQ(count(p, "\n    exit_status: 0\n"), 2) << p;
  EXPECT_EQ(lines_with(p, "    ended: \"").size(), 2u) << p;
  // Each session's end comes after its start, in the session's own entry.
  const std::size_t second = p.find("  - from_generation: 2\n");
  ASSERT_NE(second, std::string::npos) << p;
  EXPECT_LT(p.find("    ended: "), second);
  EXPECT_GT(p.rfind("    ended: "), second);
}

TEST_F(Cli, ARunKeepsAJsonLinesLogBesideTheTextOne) {
  const fs::path exp = write("tiny.yaml", kTiny), run_dir = dir_ / "run";
  ASSERT_EQ(run("evolve " + exp.string() + " --generations 2 --out " + run_dir.string()).code, 0);
  ASSERT_EQ(run("evolve --resume " + run_dir.string() + " --generations 3").code, 0);
  const std::string log = slurp(run_dir / "evolve.jsonl");
  ASSERT_FALSE(log.empty());
  std::istringstream in(log);
  std::vector<std::string> events;
  for (std::string line; std::getline(in, line);) {
    EXPECT_EQ(line.rfind("{\"event\":\"", 0), 0u) << line;
    EXPECT_EQ(line.back(), '}') << line;
    EXPECT_TRUE(has(line, ",\"time\":\"20")) << line;
    events.push_back(line.substr(10, line.find('"', 10) - 10));
  }
  // The resume sets ga.max_generations 2 -> 3: a note.
  const std::vector<std::string> expected{"start",      "session",    "generation", "generation",
                                          "generation", "finished",   "note",       "resume",
                                          "session",    "generation", "finished"};
  EXPECT_EQ(events, expected) << log;
  // A generation's numbers as generations.csv has them, read back exactly.
  const std::string csv = slurp(run_dir / "generations.csv");
  const std::string last = csv.substr(csv.rfind('\n', csv.size() - 2) + 1);
  const double best = std::stod(last.substr(2, last.find(',', 2) - 2));
  const std::vector<std::string> gens = lines_with(log, "{\"event\":\"generation\"");
  const std::string g3 = gens.back();
  EXPECT_TRUE(has(g3, "\"generation\":3,")) << g3;
  const std::size_t at = g3.find("\"best_fitness\":") + 15;
  EXPECT_EQ(std::stod(g3.substr(at, g3.find(',', at) - at)), best) << g3 << "\n" << last;
  // A run file like evolve.log: --force replaces it with the new run's.
  ASSERT_EQ(
      run("evolve " + exp.string() + " --generations 1 --force --out " + run_dir.string()).code, 0);
  EXPECT_EQ(count(slurp(run_dir / "evolve.jsonl"), "\"event\":\"generation\""), 2);
}

// The long jobs report on standard error (here at every step) and their results do not change.
TEST_F(Cli, LongJobsReportProgressWithoutChangingTheirResults) {
  const std::string every = "ANIMAT_PROGRESS_SECONDS=0";
  // Two viable genomes among the first few hundred, in under a second.
  const std::string genomes = "crossval " ANIMAT_SOURCE_DIR
                              "/experiments/crossval_embryo.yaml --genomes 2 --set "
                              "crossval.genomes_seed=3 --set development.steps=300 --set "
                              "tests.locomotion_steps=200 --csv ";
  const fs::path quiet_csv = dir_ / "quiet.csv", loud_csv = dir_ / "loud.csv";
  const Result quiet = run(genomes + quiet_csv.string());
  const Result loud = run(genomes + loud_csv.string(), every);
  ASSERT_EQ(quiet.code, 0) << quiet.err;
  ASSERT_EQ(loud.code, 0) << loud.err;
  EXPECT_EQ(quiet.err, "");  // done before the first line was due
  EXPECT_EQ(csv_body(slurp(loud_csv)), csv_body(slurp(quiet_csv)));
  EXPECT_EQ(lines(csv_body(slurp(quiet_csv))), 3);
  EXPECT_TRUE(has(loud.err,
                  "animat: crossval embryo: viable random genomes on native: 1 of 2 found (0:00:"))
      << loud.err;
  EXPECT_TRUE(
      has(loud.err, "animat: crossval embryo: viable random genomes on native: 2 of 2 found (0:"))
      << loud.err;
  EXPECT_TRUE(has(loud.err, "animat: crossval embryo: the genomes on box2d: 2 of 2 genomes (0:"))
      << loud.err;
  EXPECT_EQ(count(loud.err, ", done)\n"), 2) << loud.err;

  const fs::path exp = write("tiny.yaml", kTiny), a = dir_ / "a", b = dir_ / "b";
  const Result e1 = run("evolve " + exp.string() + " --out " + a.string());
  const Result e2 = run("evolve " + exp.string() + " --out " + b.string(), every);
  ASSERT_EQ(e1.code, 0) << e1.err;
  ASSERT_EQ(e2.code, 0) << e2.err;
  EXPECT_EQ(e1.err, "");
  EXPECT_TRUE(
      has(e2.err, "animat: seed search: 16 random genomes tried for a viable seed (at most "))
      << e2.err;
  EXPECT_EQ(untimed(slurp(a / "generations.csv")), untimed(slurp(b / "generations.csv")));
  EXPECT_EQ(unsessioned(slurp(a / "champion.yaml")), unsessioned(slurp(b / "champion.yaml")));

  const Result st = run("bench stability --quick --genomes 2 --box2d-genomes 2", every);
  ASSERT_EQ(st.code, 0) << st.err;
  EXPECT_TRUE(has(st.err, "animat: bench stability: the grid: 1 of ")) << st.err;
  EXPECT_TRUE(has(st.err, "animat: bench stability: random genomes on box2d: 2 of 2 genomes ("))
      << st.err;
  const Result bad = run(genomes + quiet_csv.string(), "ANIMAT_PROGRESS_SECONDS=soon");
  EXPECT_EQ(bad.code, 0) << bad.err;
  EXPECT_EQ(bad.err,
            "animat: note: ANIMAT_PROGRESS_SECONDS=soon is not a number of seconds from 0 to 1e9; "
            "ignored\n");
}

// The same folder named twice, and the same library reached through a link: each plugin once.
TEST_F(Cli, APluginFolderNamedTwiceIsLoadedOnce) {
  const fs::path examples = fs::path(ANIMAT_BINARY).parent_path() / "plugin_examples";
  fs::create_directories(dir_ / "p");
  fs::create_directories(dir_ / "links");
  fs::copy_file(examples / "example_task.so", dir_ / "p" / "example_task.so");
  fs::create_symlink(dir_ / "p" / "example_task.so", dir_ / "links" / "task.so");
  const std::string p = (dir_ / "p").string(), l = (dir_ / "links").string();
  const Result r = run("plugins", "ANIMAT_PLUGIN_PATH=" + p + ":" + p + ":" + l);
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.err, "");
  EXPECT_EQ(lines_with(r.out, "distance ").size(), 1u) << r.out;
}

TEST_F(Cli, ABadLaneTargetIsNotedOnce) {
  const fs::path exp = write("tiny.yaml", kTiny);
  const Result r = run("evolve " + exp.string() + " --generations 1 --out " + (dir_ / "r").string(),
                       "ANIMAT_LANE_TARGET=v9");
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.err, "animat: note: ANIMAT_LANE_TARGET=v9 is not build, v3 or v4; ignored\n");
}

}  // namespace
}  // namespace animat_test
