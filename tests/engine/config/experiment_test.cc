// The experiment schema: defaults round-trip, every kind of bad input is named with its
// line:column and key path, and the shipped experiments are valid.
#include <gtest/gtest.h>

#include <filesystem>
#include <functional>
#include <span>
#include <string>
#include <variant>

#include "base/input_error.h"
#include "base/yaml_reader.h"
#include "engine/config/experiment.h"

namespace animat {
namespace {

const std::string kHeader = "format: animat-experiment\nversion: 1\n";

std::string error_of(const std::string& text) {
  try {
    parse_experiment(text, "e.yaml", ".");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(Experiment, DefaultsRoundTrip) {
  const std::string yaml = experiment_to_yaml(Experiment{});
  const Experiment back = parse_experiment(yaml, "defaults", ".");
  EXPECT_EQ(experiment_to_yaml(back), yaml);
}

// A key's path is its field's path: every key of a section binds a field of the struct that
// section names (the model's sections with "model." left out), never one elsewhere.
TEST(Experiment, EveryKeyBindsAFieldOfTheStructItsPathNames) {
  Experiment e;
  const auto within = [](const void* p, const auto& s) {
    const char* b = reinterpret_cast<const char*>(&s);
    return p >= b && p < b + sizeof(s);
  };
  const std::vector<std::pair<std::string, std::function<bool(const void*)>>> sections = {
      {"scene.", [&](const void* p) { return within(p, e.scene); }},
      {"physics.", [&](const void* p) { return within(p, e.model.physics); }},
      {"grn.", [&](const void* p) { return within(p, e.model.grn); }},
      {"development.", [&](const void* p) { return within(p, e.model.development); }},
      {"diffusion.", [&](const void* p) { return within(p, e.model.diffusion); }},
      {"food.", [&](const void* p) { return within(p, e.model.food); }},
      {"tests.", [&](const void* p) { return within(p, e.model.tests); }},
      {"fitness.", [&](const void* p) { return within(p, e.model.fitness); }},
      {"guard.", [&](const void* p) { return within(p, e.model.guard); }},
      {"skips.", [&](const void* p) { return within(p, e.model.skips); }},
      {"perturbation.", [&](const void* p) { return within(p, e.model.perturbation); }},
      {"ga.", [&](const void* p) { return within(p, e.ga); }},
      {"output.", [&](const void* p) { return within(p, e.output); }},
      {"crossval.", [&](const void* p) { return within(p, e.crossval); }},
  };
  const ConfigSchema schema = experiment_schema(e);
  int checked = 0;
  for (const ConfigField& f : schema.fields()) {
    const void* target = std::visit(
        [](const auto& t) -> const void* {
          using T = std::decay_t<decltype(t)>;
          if constexpr (std::is_pointer_v<T>)
            return t;
          else if constexpr (std::is_same_v<T, std::span<double>>)
            return t.data();
          else
            return nullptr;  // an enumeration: checked through its value below
        },
        f.target);
    if (!target) {
      const auto& en = std::get<EnumBinding>(f.target);
      const int was = en.get();
      en.set(was == 0 ? 1 : 0);
      EXPECT_NE(experiment_values_yaml(e), experiment_values_yaml(Experiment{})) << f.path;
      en.set(was);
      continue;
    }
    bool sectioned = false;
    for (const auto& [prefix, inside] : sections)
      if (f.path.starts_with(prefix)) {
        EXPECT_TRUE(inside(target)) << f.path;
        sectioned = true;
        ++checked;
      }
    EXPECT_TRUE(sectioned || f.path.find('.') == std::string::npos) << f.path;
  }
  EXPECT_GT(checked, 90);
}

TEST(Experiment, ValuesAreRead) {
  const Experiment e = parse_experiment(kHeader +
                                            "name: x\nphysics:\n  spring_k: 2.5\n  integrator: "
                                            "rk4\n  box2d: {substeps: 7}\ncrossval:\n  horizons: "
                                            "[5, 50]\ndevelopment:\n  morphogens: {angles_deg: "
                                            "[1, 2, 3]}\n",
                                        "e.yaml", ".");
  EXPECT_EQ(e.name, "x");
  EXPECT_EQ(e.model.physics.spring_k, 2.5);
  EXPECT_EQ(e.model.physics.integrator, Integrator::kRk4);
  EXPECT_EQ(e.model.physics.box2d.substeps, 7);
  EXPECT_EQ(e.crossval.horizons, (std::vector<int>{5, 50}));
  EXPECT_EQ(e.model.development.morphogens.angles_deg[2], 3.0);
  EXPECT_EQ(e.model.physics.spring_c, PhysicsParams{}.spring_c);  // untouched keys keep defaults
}

struct BadCase {
  const char* name;
  std::string body;
  std::string expected;  // substring of the one-line error
};

class BadExperiment : public ::testing::TestWithParam<BadCase> {};

TEST_P(BadExperiment, IsRejectedWithLocationAndKey) {
  const std::string err = error_of(kHeader + GetParam().body);
  EXPECT_NE(err.find(GetParam().expected), std::string::npos) << err;
  EXPECT_EQ(err.find('\n'), std::string::npos) << err;
  EXPECT_EQ(err.rfind("e.yaml:", 0), 0u) << err;
}

const BadCase kBad[] = {
    {"UnknownKeyNearest", "physics:\n  spring_kk: 1\n",
     "e.yaml:4:3: physics.spring_kk: unknown key; did you mean 'spring_k'?"},
    {"UnknownSection", "physcs:\n  spring_k: 1\n", "physcs: unknown key; did you mean 'physics'?"},
    {"UnknownFarKeyListsAll", "physics:\n  zzzzzzzzzzzz: 1\n", "expected one of cell_mass"},
    {"NotWhole", "physics:\n  substeps: 2.5\n", "physics.substeps: '2.5' is not a whole number"},
    {"OutOfRange", "physics:\n  actuation_max: 0.3\n", "physics.actuation_max: 0.3 is outside"},
    {"Negative", "physics:\n  spring_k: -1\n", "physics.spring_k: -1 is below the minimum 0"},
    {"NaN", "physics:\n  spring_k: .nan\n", "physics.spring_k: '.nan' is not a number"},
    {"Inf", "physics:\n  spring_k: 1e999\n", "physics.spring_k:"},
    {"NotANumber", "physics:\n  spring_k: stiff\n", "'stiff' is not a number"},
    {"Duplicate", "physics:\n  spring_k: 1\n  spring_k: 2\n", "5:3: physics.spring_k: duplicate"},
    {"DuplicateSection", "physics: {}\nphysics: {}\n", "physics: duplicate key"},
    {"BadEnum", "physics:\n  integrator: euler\n", "'euler' is not one of semi_implicit_euler"},
    {"SectionNotMap", "physics: 3\n", "physics: expected a mapping with keys cell_mass"},
    {"ListExpected", "crossval:\n  horizons: 5\n", "crossval.horizons: expected a list"},
    {"FixedListLength", "development:\n  morphogens:\n    angles_deg: [1, 2]\n",
     "expected 3 numbers, got 2"},
    {"ScalarExpected", "name: [a, b]\n", "name: expected a single value"},
    {"BadBool", "development:\n  reset_division_output: yes please\n", "is not true or false"},
    {"ZygoteWaveform", "scene:\n  controller: waveform\n", "scene.controller: a zygote needs"},
    {"OneBackend", "crossval:\n  backends: [native]\n", "crossval.backends: needs at least two"},
    {"DeepNesting", "name: " + std::string(200, '[') + std::string(200, ']') + "\n",
     "nested more than 32 levels deep"},
    {"DeepBlockNesting",
     [] {
       std::string s;
       for (int d = 0; d < 40; ++d) s += std::string(2 * d, ' ') + "k:\n";
       return s;
     }(),
     "nested more than 32 levels deep"},
    {"TooBig", "name: " + std::string(kMaxExperimentBytes, 'x') + "\n", "is more than the limit"},
    {"InvalidYaml", "physics: [1, 2\n", "not valid YAML"},
};

INSTANTIATE_TEST_SUITE_P(Cases, BadExperiment, ::testing::ValuesIn(kBad),
                         [](const auto& info) { return std::string(info.param.name); });

// The checks between keys hold whatever set them, and point at what broke them.
TEST(Experiment, OverridesAreCheckedLikeTheFile) {
  const std::string text = kHeader + "ga:\n  population: 10\n  elitism: 4\n";
  const auto error = [&](const std::vector<std::string>& set) {
    Experiment e = parse_experiment(text, "e.yaml", ".");
    try {
      apply_overrides(e, set);
    } catch (const InputError& err) {
      return std::string(err.what());
    }
    return std::string();
  };
  EXPECT_EQ(error({"ga.elitism=100"}),
            "--set: ga.elitism: ga.elitism (100) must be smaller than ga.population (10)");
  EXPECT_EQ(error({"ga.population=4"}),
            "--set: ga.population: ga.elitism (4) must be smaller than ga.population (4)");
  EXPECT_EQ(error({"ga.tournament=11"}).rfind("--set: ga.tournament: ", 0), 0u);
  EXPECT_EQ(error({"tests.food_distance_min=401"}).rfind("--set: tests.food_distance_min: ", 0),
            0u);
  EXPECT_EQ(error({"ga.population=20", "ga.elitism=19"}), "");
  // Given in the file: located there.
  const std::string in_file = error_of(kHeader + "ga:\n  population: 10\n  elitism: 10\n");
  EXPECT_EQ(in_file.rfind("e.yaml:5:12: ga.elitism: ga.elitism (10) must be smaller", 0), 0u)
      << in_file;
}

TEST(Experiment, WrongHeaderIsRejected) {
  EXPECT_NE(error_of("format: animat-genome\nversion: 1\n").find("format"), std::string::npos);
  EXPECT_NE(error_of("format: animat-experiment\nversion: 9\n").find("newer"), std::string::npos);
}

TEST(Experiment, ShippedExperimentsAreValid) {
  int n = 0;
  for (const auto& f : std::filesystem::directory_iterator(ANIMAT_SOURCE_DIR "/experiments")) {
    if (f.path().extension() != ".yaml") continue;
    EXPECT_NO_THROW(read_experiment_file(f.path())) << f.path();
    ++n;
  }
  EXPECT_GE(n, 3);
}

TEST(Experiment, EditDistance) {
  EXPECT_EQ(edit_distance("spring_kk", "spring_k"), 1);
  EXPECT_EQ(edit_distance("", "abc"), 3);
  EXPECT_EQ(edit_distance("kitten", "sitting"), 3);
}

}  // namespace
}  // namespace animat

namespace animat {
namespace {

// Every text key, set to text YAML gives meaning to, is written by experiment_to_yaml so that
// it reads back as the same text (an unquoted '#' once cut a name short and made runs
// unresumable).
TEST(Experiment, HostileTextRoundTripsThroughEveryTextKey) {
  const std::vector<std::string> hostile = {"a # b",
                                            "proj #2/x.yaml",
                                            "a: b",
                                            "- x",
                                            "[x]",
                                            "{x: 1}",
                                            "\"q\"",
                                            "'q'",
                                            "line\nbreak",
                                            "tab\tx",
                                            " lead",
                                            "trail ",
                                            "true",
                                            "null",
                                            "~",
                                            "123",
                                            "",
                                            "x, y",
                                            "&anchor",
                                            "*alias",
                                            "!tag",
                                            "%dir",
                                            "@x",
                                            "`x",
                                            "é ü",
                                            "back\\slash",
                                            "a #",
                                            "#start",
                                            "key:",
                                            "cr\r",
                                            "|",
                                            ">",
                                            "? q",
                                            "x]",
                                            "--- x",
                                            "...",
                                            "0x1F",
                                            "1e5"};
  Experiment probe;
  std::vector<std::string> text_keys;
  const ConfigSchema probe_schema = experiment_schema(probe);
  for (const ConfigField& f : probe_schema.fields())
    if (std::holds_alternative<std::string*>(f.target) ||
        std::holds_alternative<std::vector<std::string>*>(f.target))
      text_keys.push_back(f.path);
  ASSERT_GE(text_keys.size(), 4u);
  const auto field = [](Experiment& e, const std::string& path) {
    const ConfigSchema schema = experiment_schema(e);
    for (const ConfigField& f : schema.fields())
      if (f.path == path) return f.target;
    ADD_FAILURE() << path;
    return FieldTarget{};
  };
  for (const std::string& key : text_keys)
    for (const std::string& text : hostile) {
      SCOPED_TRACE(key + " = [" + text + "]");
      Experiment e;
      const FieldTarget t = field(e, key);
      if (auto* s = std::get_if<std::string*>(&t)) **s = text;
      if (auto* v = std::get_if<std::vector<std::string>*>(&t)) **v = {text, text + "2"};
      const std::string yaml = experiment_to_yaml(e);
      Experiment back;
      const YamlReader rd("round-trip");
      ASSERT_NO_THROW(experiment_schema(back).read(rd.load(yaml), rd, {"format", "version"}));
      const FieldTarget b = field(back, key);
      if (auto* s = std::get_if<std::string*>(&b)) {
        EXPECT_EQ(**s, text);
      }
      if (auto* v = std::get_if<std::vector<std::string>*>(&b)) {
        EXPECT_EQ(**v, (std::vector<std::string>{text, text + "2"}));
      }
    }
}

TEST(Experiment, AFileHoldsOneDocument) {
  const std::string one = "format: animat-experiment\nversion: 1\nname: a\n";
  EXPECT_NO_THROW(parse_experiment("---\n" + one, "e.yaml", "."));
  try {
    parse_experiment(one + "---\nname: b\n", "e.yaml", ".");
    ADD_FAILURE() << "a second document was accepted";
  } catch (const InputError& err) {
    EXPECT_NE(std::string(err.what()).find("e.yaml:5:1: file: 2 YAML documents"), std::string::npos)
        << err.what();
  }
}

TEST(Experiment, ANameIsOneFolderName) {
  const std::string head = "format: animat-experiment\nversion: 1\n";
  for (const char* bad : {"\"../../x\"", "a/b", "\"..\"", "\".\"", "\"\"", "\"a\\tb\""}) {
    SCOPED_TRACE(bad);
    EXPECT_THROW(parse_experiment(head + "name: " + bad + "\n", "e.yaml", "."), InputError);
  }
  EXPECT_NO_THROW(parse_experiment(head + "name: \"a # b\"\n", "e.yaml", "."));
}

TEST(Experiment, EmptyHorizonsAndOutOfRangeValuesSayWhatIsWrong) {
  const std::string head = "format: animat-experiment\nversion: 1\n";
  EXPECT_THROW(parse_experiment(head + "crossval: {horizons: []}\n", "e.yaml", "."), InputError);
  try {
    parse_experiment(head + "physics: {spring_k: 1e308}\n", "e.yaml", ".");
    ADD_FAILURE();
  } catch (const InputError& err) {
    const std::string what = err.what();
    EXPECT_EQ(what.find("below"), std::string::npos) << what;
    EXPECT_NE(what.find("outside"), std::string::npos) << what;
  }
}

}  // namespace
}  // namespace animat
