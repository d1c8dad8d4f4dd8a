#include "genome/genome_file.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <limits>

#include "base/input_error.h"
#include "genome/genome_operators.h"
#include "tests/genome/test_helpers.h"

namespace animat {
namespace {

using namespace animat::test;

TEST(GenomeFile, RoundTripsExactlyOnRandomGenomes) {
  MutationParams p;
  p.p_coord = 0.5;
  for (int i = 0; i < 1000; ++i) {
    Genome g = random_test_genome(61, i);
    Rng rng(derive_seed(62, {static_cast<std::uint64_t>(i)}));
    mutate(g, p, rng);
    const std::string text = genome_to_yaml(g);
    const Genome back = parse_genome(text, "mem.yaml");
    ASSERT_EQ(back, g) << text;
    ASSERT_EQ(genome_to_yaml(back), text);
  }
}

TEST(GenomeFile, RoundTripsAwkwardDoubles) {
  const double awkward[] = {0.1,
                            1.0 / 3.0,
                            -0.0,
                            5e-324,
                            2.2250738585072014e-308,
                            1e300,
                            -7.0,
                            std::nextafter(1.0, 2.0),
                            123456789.125};
  Genome g;
  for (double v : awkward) g.elements.push_back(T(v, -v));
  const Genome back = parse_genome(genome_to_yaml(g), "mem.yaml");
  ASSERT_EQ(back.elements.size(), g.elements.size());
  for (std::size_t i = 0; i < g.elements.size(); ++i)
    for (int c = 0; c < 2; ++c) {
      EXPECT_EQ(std::signbit(back.elements[i].coords[c]), std::signbit(g.elements[i].coords[c]));
      EXPECT_EQ(back.elements[i].coords[c], g.elements[i].coords[c]);
    }
}

TEST(GenomeFile, EmptyElementListRoundTrips) {
  EXPECT_EQ(parse_genome(genome_to_yaml(Genome{}), "mem.yaml"), Genome{});
}

TEST(GenomeFile, WritesAtomicallyAndReadsBack) {
  const auto dir = std::filesystem::temp_directory_path() / "animat_genome_file_test";
  std::filesystem::create_directories(dir);
  const auto path = dir / "g.yaml";
  const Genome g = random_test_genome(63, 0);
  write_genome_file(path, g);
  EXPECT_EQ(read_genome_file(path), g);
  int files = 0;
  for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir)) ++files;
  EXPECT_EQ(files, 1);  // no temporary left behind
  std::filesystem::remove_all(dir);
}

// Each malformed input names the source, the line and column, and the field.
struct Malformed {
  const char* name;
  std::string text;
  std::string expect;  // a substring of the one-line error
};
void PrintTo(const Malformed& m, std::ostream* os) {
  *os << m.name;
}

class GenomeFileMalformed : public ::testing::TestWithParam<Malformed> {};

TEST_P(GenomeFileMalformed, OneLineNamingFileLineAndField) {
  const Malformed& m = GetParam();
  try {
    parse_genome(m.text, "bad.yaml");
    FAIL() << "no error for " << m.name;
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find(m.expect), std::string::npos) << msg;
    EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
    EXPECT_EQ(msg.rfind("bad.yaml:", 0), 0u) << msg;
  }
}

const std::string kHead = "format: animat-genome\nversion: 1\nelements:\n";

INSTANTIATE_TEST_SUITE_P(
    Cases, GenomeFileMalformed,
    ::testing::Values(
        Malformed{"unknown_type",
                  kHead + "  - {type: P, sign: +1, coords: [1, 2]}\n  - {type: X, sign: +1, "
                          "coords: [1, 2]}\n",
                  "bad.yaml:5:12: elements[1].type: unknown type 'X'"},
        Malformed{"three_coords", kHead + "  - {type: T, sign: -1, coords: [1, 2, 3]}\n",
                  "bad.yaml:4:33: elements[0].coords: expected 2 numbers, got 3"},
        Malformed{"one_coord", kHead + "  - {type: T, sign: -1, coords: 4}\n",
                  "elements[0].coords: expected 2 numbers"},
        Malformed{"non_numeric", kHead + "  - {type: T, sign: -1, coords: [1, abc]}\n",
                  "bad.yaml:4:37: elements[0].coords[1]: 'abc' is not a number"},
        Malformed{"nan", kHead + "  - {type: T, sign: -1, coords: [.nan, 1]}\n",
                  "elements[0].coords[0]: '.nan' is not a number"},
        Malformed{"bad_sign", kHead + "  - {type: T, sign: 2, coords: [1, 1]}\n",
                  "bad.yaml:4:21: elements[0].sign"},
        Malformed{"missing_role", kHead + "  - {type: I, sign: +1, coords: [1, 1]}\n",
                  "elements[0].role: missing"},
        Malformed{"bad_role", kHead + "  - {type: O, role: jump, sign: +1, coords: [1, 1]}\n",
                  "elements[0].role: unknown output role 'jump'"},
        Malformed{"role_on_gene", kHead + "  - {type: T, role: bias, sign: +1, coords: [1, 1]}\n",
                  "elements[0].role: only I and O"},
        Malformed{"unknown_key", kHead + "  - {type: T, sign: +1, coords: [1, 1], colour: red}\n",
                  "unknown key 'colour'"},
        Malformed{"empty", "", "bad.yaml:1:1: file: empty"},
        Malformed{"only_comments", "# nothing here\n\n", "bad.yaml:1:1: file: empty"},
        Malformed{"binary_nul",
                  std::string("\x7f"
                              "ELF\x02\x01\x01\0\0\0garbage",
                              17),
                  "bad.yaml:1:8: file: not a text file"},
        Malformed{"binary_high_bytes", std::string("\xff\xfe\x9c\x81{[\x01\x02:::\x93", 12),
                  "bad.yaml:1:"},
        Malformed{"not_yaml", "elements: [unclosed\n", "bad.yaml:2:1: file: not valid YAML"},
        Malformed{"future_version", "format: animat-genome\nversion: 2\nelements: []\n",
                  "bad.yaml:2:10: version: 2 is newer than this program reads (1)"},
        Malformed{"fractional_version", "format: animat-genome\nversion: 1.5\nelements: []\n",
                  "version: expected a whole number"},
        Malformed{"wrong_format", "format: something-else\nversion: 1\nelements: []\n",
                  "bad.yaml:1:9: format: 'something-else'"},
        Malformed{"missing_elements", "format: animat-genome\nversion: 1\n", "elements: missing"},
        Malformed{"elements_not_list", "format: animat-genome\nversion: 1\nelements: 3\n",
                  "bad.yaml:3:11: elements: expected a list"},
        Malformed{"element_not_map", kHead + "  - [T, +1, 1, 2]\n",
                  "bad.yaml:4:5: elements[0]: expected a mapping"},
        Malformed{"top_level_list", "- 1\n- 2\n", "bad.yaml:1:1: file: expected a mapping"}),
    [](const ::testing::TestParamInfo<Malformed>& info) { return std::string(info.param.name); });

TEST(GenomeFile, MissingFileIsAnInputError) {
  EXPECT_THROW(read_genome_file("/nonexistent/dir/g.yaml"), InputError);
  EXPECT_THROW(read_genome_file(std::filesystem::temp_directory_path()), InputError);
}

}  // namespace
}  // namespace animat
