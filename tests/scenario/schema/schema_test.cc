// The scenario schema as documents (src/scenario/schema/schema.cc, schema_markdown.cc): the JSON
// Schema is a valid draft 2020-12 schema, every file under scenarios/ validates against it with
// a real validator (Debian's python3-jsonschema), and it refuses what the loader refuses; the
// committed docs/scenario-reference.md is the one the declaration generates.
#include "mm/scenario/schema/schema.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "common/files.h"
#include "mm/scenario/scenario.h"

namespace mm::scenario {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

fs::path SourceDir() {
  const char* dir = std::getenv("MMSIM_SOURCE_DIR");  // set by ctest
  if (!dir) ADD_FAILURE() << "MMSIM_SOURCE_DIR is not set (run through ctest)";
  return dir ? fs::path(dir) : fs::path(".");
}

// Reads YAML as YAML 1.2's core schema does (as yaml-cpp does): only true/false are booleans
// (PyYAML's 1.1 rules also take on/off/yes/no), and 1e6 is a number. Prints one line per file:
// "OK path" or "INVALID path: message"; "SCHEMA OK" first if the schema itself is valid.
constexpr const char* kValidator = R"PY(
import json, re, sys
import jsonschema, yaml

class Loader(yaml.SafeLoader):
    pass

Loader.yaml_implicit_resolvers = {
    k: [r for r in v if r[0] not in ('tag:yaml.org,2002:bool', 'tag:yaml.org,2002:int',
                                      'tag:yaml.org,2002:float')]
    for k, v in yaml.SafeLoader.yaml_implicit_resolvers.items()}
Loader.add_implicit_resolver('tag:yaml.org,2002:bool',
                             re.compile(r'^(?:true|True|TRUE|false|False|FALSE)$'), list('tTfF'))
Loader.add_implicit_resolver('tag:yaml.org,2002:int', re.compile(r'^[-+]?[0-9]+$'),
                             list('-+0123456789'))
Loader.add_implicit_resolver(
    'tag:yaml.org,2002:float',
    re.compile(r'^(?:[-+]?(?:\.[0-9]+|[0-9]+(?:\.[0-9]*)?)(?:[eE][-+]?[0-9]+)?'
               r'|[-+]?\.(?:inf|Inf|INF)|\.(?:nan|NaN|NAN))$'),
    list('-+0123456789.'))

schema = json.load(open(sys.argv[1]))
jsonschema.Draft202012Validator.check_schema(schema)
print('SCHEMA OK')
validator = jsonschema.Draft202012Validator(schema)
for path in sys.argv[2:]:
    doc = yaml.load(open(path), Loader=Loader)
    errors = sorted(validator.iter_errors({} if doc is None else doc), key=lambda e: list(e.path))
    if errors:
        e = errors[0]
        print('INVALID %s: %s: %s' % (path, '.'.join(str(p) for p in e.path), e.message))
    else:
        print('OK %s' % path)
)PY";

class SchemaTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("mm_schema_test_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
            "_" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    std::ofstream(dir_ / "validate.py") << kValidator;
    std::ofstream(dir_ / "schema.json") << ScenarioJsonSchema();
  }
  void TearDown() override { fs::remove_all(dir_); }

  // The validator's output for `files`; fails the test if python cannot run it.
  std::string Validate(const std::vector<std::string>& files) const {
    std::string cmd = "/usr/bin/python3 '" + (dir_ / "validate.py").string() + "' '" +
                      (dir_ / "schema.json").string() + "'";
    for (const std::string& f : files) cmd += " '" + f + "'";
    cmd += " 2>&1";
    FILE* pipe = ::popen(cmd.c_str(), "r");
    if (!pipe) {
      ADD_FAILURE() << "cannot run " << cmd;
      return "";
    }
    std::string out;
    char buf[4096];
    while (std::size_t n = std::fread(buf, 1, sizeof(buf), pipe)) out.append(buf, n);
    EXPECT_EQ(::pclose(pipe), 0) << out;
    return out;
  }

  // Writes each of `yamls` as a scenario file and returns the validator's verdict line for
  // each ("OK FILE" or "INVALID FILE: ..."), in one run of python.
  std::vector<std::string> Verdicts(const std::vector<std::string>& yamls) const {
    std::vector<std::string> files;
    for (std::size_t i = 0; i < yamls.size(); ++i) {
      files.push_back((dir_ / ("case" + std::to_string(i) + ".yaml")).string());
      std::ofstream(files.back()) << yamls[i];
    }
    std::istringstream out(Validate(files));
    std::vector<std::string> verdicts(files.size());
    for (std::string line; std::getline(out, line);) {
      for (std::size_t i = 0; i < files.size(); ++i) {
        if (line.find(" " + files[i]) != std::string::npos) verdicts[i] = line;
      }
    }
    return verdicts;
  }

  fs::path dir_;
};

TEST_F(SchemaTest, IsAValidDraft202012SchemaClosedEverywhere) {
  const std::string schema = ScenarioJsonSchema();
  EXPECT_THAT(schema, HasSubstr("\"$schema\": \"https://json-schema.org/draft/2020-12/schema\""));
  EXPECT_THAT(Validate({}), HasSubstr("SCHEMA OK"));
  // Every object is closed: as many "additionalProperties": false as "type": "object".
  auto count = [&](const std::string& what) {
    int n = 0;
    for (auto at = schema.find(what); at != std::string::npos; at = schema.find(what, at + 1)) ++n;
    return n;
  };
  EXPECT_GT(count("\"type\": \"object\""), 15);
  EXPECT_EQ(count("\"type\": \"object\""), count("\"additionalProperties\": false"));
  EXPECT_THAT(schema, HasSubstr("\"description\": \"simulated time (s)\""));
}

TEST_F(SchemaTest, EveryScenarioFileValidates) {
  std::vector<std::string> files;
  for (const fs::path& p : mm::test::ScenarioFilesUnder(SourceDir() / "scenarios")) {
    files.push_back(p.string());
  }
  ASSERT_GE(files.size(), 28u);
  const std::string out = Validate(files);
  for (const std::string& f : files) EXPECT_THAT(out, HasSubstr("OK " + f + "\n")) << out;
  EXPECT_THAT(out, ::testing::Not(HasSubstr("INVALID")));
}

// Each bad file is refused by the loader and by the schema.
TEST_F(SchemaTest, RefusesWhatTheLoaderRefuses) {
  const std::vector<std::string> bad = {
      "controller: {Qx: 1}\n",                               // unknown key
      "lidar: {rate: 40}\n",                                 // unknown key in another section
      "duration_s: thirty\n",                                // wrong type
      "noise: {enabled: yes}\n",                             // not a YAML 1.2 boolean
      "seed: -1\n",                                          // out of range
      "duration_s: 2e6\n",                                   // beyond a scenario limit
      "controller: {push: {alpha_push: 0.5}}\n",             // out of a closed range
      "sim: {latency_ticks: 17}\n",                          // integer out of range
      "sim: {latency_ticks: 1.5}\n",                         // not an integer
      "controller: {R: [1, 1, 1]}\n",                        // list length
      "controller: {max_force_error_N: .inf}\n",             // infinity where it is not allowed
      "task: {mode: pse}\n",                                 // enum
      "task: {trajectory: {rotate: {axis1: [0, 0, 0]}}}\n",  // a zero axis
      "task: {trajectory: {line: {segments: 2}}}\n",         // not one of the values
      "robot: {arm: standart}\n",                            // home name
      "task: {wrench_schedule: [{t_s: 1}]}\n",               // a required key missing
      "environment: {obstacles: [{position_m: [1, 1], radius: 1}]}\n",  // unknown item key
      "faults: [{t_s: 1, duration_s: 1}]\n",                            // a fault without type
      "faults: [{type: lidar_blakout}]\n",                              // fault type
      "faults: [{type: encoder_freeze, joint: 7}]\n",                   // integer out of range
      "faults: [{type: ft_spike, count: 3}]\n",                  // another type's parameter
      "faults: [{type: lidar_blackout, sector_rad: [0, 1]}]\n",  // a parameterless type's
  };
  const std::vector<std::string> bad_verdicts = Verdicts(bad);
  for (std::size_t i = 0; i < bad.size(); ++i) {
    EXPECT_THROW(LoadScenarioString(bad[i], "bad.yaml"), ScenarioError) << bad[i];
    EXPECT_THAT(bad_verdicts[i], ::testing::StartsWith("INVALID ")) << bad[i];
  }
  // And accepts what the loader accepts, including the spellings that need care.
  const std::vector<std::string> good = {
      "controller: {max_torque_error_Nm: .inf, Q: 10, bounds: {arm_radps: 0.5}}\n",
      "lidar: {enabled: null, noise: false}\n", "robot: {arm: [0, -2, -1.5, -2, -1.5, 1.5]}\n",
      "duration_s: 1e3\nseed: 18446744073709551615\n",
      "faults: [{type: ft_spike, t_s: 2, force_N: [0, 0, -10]}]\n",
      "faults: [{type: lidar_occlusion, sector_rad: [-1, 1], recovery_s: 2}, {type: ft_freeze}]\n"};
  const std::vector<std::string> good_verdicts = Verdicts(good);
  for (std::size_t i = 0; i < good.size(); ++i) {
    EXPECT_NO_THROW(LoadScenarioString(good[i], "good.yaml")) << good[i];
    EXPECT_THAT(good_verdicts[i], ::testing::StartsWith("OK ")) << good[i];
  }
}

TEST(ScenarioReference, TheCommittedDocIsCurrent) {
  const fs::path doc = SourceDir() / "docs/scenario-reference.md";
  const std::string generated = ScenarioReferenceMarkdown();
  if (std::getenv("MMSIM_UPDATE_REFERENCE")) std::ofstream(doc) << generated;
  std::ifstream in(doc);
  std::ostringstream text;
  text << in.rdbuf();
  EXPECT_TRUE(text.str() == generated)
      << doc << " is not current; regenerate it with\n  MMSIM_UPDATE_REFERENCE=1 "
      << "build/schema_test --gtest_filter=ScenarioReference.*\n(or build/mmsim schema "
         "--reference > docs/scenario-reference.md) and commit it.";
  EXPECT_THAT(generated, HasSubstr("| `latency_ticks` | integer | [1, 16] |"));
  EXPECT_THAT(generated, HasSubstr("## `controller.obstacles`"));
  EXPECT_THAT(generated, HasSubstr("- safety_m < influence_m"));
  // Each scenario limit with its reason: the doc is the users' table of them.
  EXPECT_THAT(generated, HasSubstr("scenario limit: a value in [0.008, 1e+06] s (one 8 ms "
                                   "control tick to 1.25e8 ticks)"));
}

}  // namespace
}  // namespace mm::scenario
