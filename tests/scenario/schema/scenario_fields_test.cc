// The round trip of every declared field, generated from the declaration (scenario_fields.h):
// for each field in turn, a scenario with only that field changed to another valid value is
// written (ToYaml) and read back, and every declared value must come back. The fields are
// found by walking ScenarioFields, so a key added to any config's Fields is covered without
// editing this test; a key the writer or the reader forgets fails it.
#include "scenario/schema/scenario_fields.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdint>
#include <optional>
#include <string>
#include <type_traits>
#include <utility>
#include <variant>
#include <vector>

#include "mm/scenario/scenario.h"

namespace mm::scenario {
namespace {

using detail::IntSpec;
using detail::ListSpec;
using detail::NumberSpec;
using detail::VectorSpec;

// Another value than v that the spec allows, or v when none of the candidates fits.
double OtherNumber(double v, const NumberSpec& s) {
  const double candidates[] = {v * 1.25, v * 0.5, v + 0.5, 0.5, v - 0.5, 1.0};
  for (double c : candidates) {
    if (c == v || !s.range.Contains(c)) continue;
    if (s.limit.IsSet() && !s.limit.Contains(c)) continue;
    if (s.check && !s.check(c).empty()) continue;
    return c;
  }
  return v;
}

// Walks the declaration; the field numbered `target` (in walk order) gets another value.
// Counts the fields, and names the target for messages.
class Perturber {
 public:
  explicit Perturber(int target) : target_(target) {}
  int count() const { return next_; }
  const std::string& name() const { return name_; }

  void Number(const char* k, double* v, const NumberSpec& s) {
    if (!Mine(k)) return;
    *v = OtherNumber(*v, s);
    if (s.mirror) *s.mirror = *v;
  }
  void Integer(const char* k, int* v, const IntSpec& s) {
    if (!Mine(k)) return;
    for (long long c : {*v + 1LL, *v - 1LL, s.lo, s.hi}) {
      if (c != *v && s.Contains(c)) {
        *v = static_cast<int>(c);
        return;
      }
    }
    for (long long c : s.only) {
      if (c != *v) *v = static_cast<int>(c);
    }
  }
  void Seed(const char* k, std::uint64_t* v, const char*) {
    if (Mine(k)) *v += 1;
  }
  void Bool(const char* k, bool* v, const char*) {
    if (Mine(k)) *v = !*v;
  }
  void OptionalBool(const char* k, std::optional<bool>* v, bool resolved, const char*,
                    const char*) {
    if (Mine(k)) *v = !resolved;
  }
  // robot.model must name a robot folder: the default UR10 named explicitly is another value.
  void String(const char* k, std::string* v, const char*) {
    if (!Mine(k)) return;
    *v = std::string(k) == "model" && v->empty() ? "ur10_ridgeback" : *v + "x";
  }
  // A file path must exist: the one declared path (the model) keeps its value, and the walk
  // still compares it.
  void Path(const char* k, std::string*, const char*) { Mine(k); }
  template <typename E>
  void Enum(const char* k, E* v, const char*, const std::vector<std::pair<std::string, E>>& c,
            const char*) {
    if (!Mine(k)) return;
    for (std::size_t i = 0; i < c.size(); ++i) {
      if (c[i].second == *v) {
        *v = c[(i + 1) % c.size()].second;
        return;
      }
    }
  }
  template <int N>
  void Vector(const char* k, Eigen::Matrix<double, N, 1>* v, const VectorSpec& s) {
    if (!Mine(k)) return;
    const NumberSpec each{s.range, s.unit, s.doc};
    for (int i = 0; i < N; ++i) (*v)[i] = OtherNumber((*v)[i], each);
  }
  void Arm(const char* k, RobotStart* r, const char*) {
    if (!Mine(k)) return;
    r->arm[0] += 0.125;
    r->arm_name.clear();
  }
  template <typename F>
  void Section(const char* k, const char*, F fields) {
    const std::string saved = path_;
    path_ += std::string(k) + ".";
    fields(*this);
    path_ = saved;
  }
  // The items' fields, one by one (the base scenario has one item in every list).
  template <typename T, typename F>
  void List(const char* k, std::vector<T>* items, const ListSpec&, F item_fields) {
    const std::string saved = path_;
    for (std::size_t i = 0; i < items->size(); ++i) {
      path_ = saved + k + "[" + std::to_string(i) + "].";
      item_fields(*this, (*items)[i]);
    }
    path_ = saved;
  }
  template <int N>
  void VectorList(const char* k, std::vector<Eigen::Matrix<double, N, 1>>* items, const ListSpec&,
                  const VectorSpec& s) {
    if (!Mine(k)) return;
    const NumberSpec each{s.range, s.unit, s.doc};
    for (auto& v : *items) {
      for (int i = 0; i < N; ++i) v[i] = OtherNumber(v[i], each);
    }
  }
  template <typename F>
  void Rule(const char*, F) {}

 private:
  bool Mine(const char* k) {
    const bool mine = next_++ == target_;
    if (mine) name_ = path_ + k;
    return mine;
  }

  int target_;
  int next_ = 0;
  std::string path_;
  std::string name_;
};

template <typename T>
struct IsVariant : std::false_type {};
template <typename... T>
struct IsVariant<std::variant<T...>> : std::true_type {};

// Every declared value as text, in walk order.
class Values {
 public:
  std::vector<std::string> out;

  void Number(const char* k, double* v, const NumberSpec&) { Put(k, detail::FormatNumber(*v)); }
  void Integer(const char* k, int* v, const IntSpec&) { Put(k, std::to_string(*v)); }
  void Seed(const char* k, std::uint64_t* v, const char*) { Put(k, std::to_string(*v)); }
  void Bool(const char* k, bool* v, const char*) { Put(k, *v ? "true" : "false"); }
  void OptionalBool(const char* k, std::optional<bool>* v, bool, const char*, const char*) {
    Put(k, !v->has_value() ? "null" : (**v ? "true" : "false"));
  }
  void String(const char* k, std::string* v, const char*) { Put(k, *v); }
  void Path(const char* k, std::string* v, const char*) { Put(k, *v); }
  template <typename E>
  void Enum(const char* k, E* v, const char*, const std::vector<std::pair<std::string, E>>&,
            const char*) {
    if constexpr (IsVariant<E>::value) {
      Put(k, std::to_string(v->index()));  // a fault's type is the alternative its params hold
    } else {
      Put(k, std::to_string(static_cast<int>(*v)));
    }
  }
  template <int N>
  void Vector(const char* k, Eigen::Matrix<double, N, 1>* v, const VectorSpec&) {
    Put(k, detail::FormatList<N>(*v));
  }
  void Arm(const char* k, RobotStart* r, const char*) {
    Put(k, detail::FormatList<6>(r->arm) + " " + r->arm_name);
  }
  template <typename F>
  void Section(const char*, const char*, F fields) {
    fields(*this);
  }
  template <typename T, typename F>
  void List(const char* k, std::vector<T>* items, const ListSpec&, F item_fields) {
    Put(k, std::to_string(items->size()) + " items");
    for (T& item : *items) item_fields(*this, item);
  }
  template <int N>
  void VectorList(const char* k, std::vector<Eigen::Matrix<double, N, 1>>* items, const ListSpec&,
                  const VectorSpec&) {
    for (auto& v : *items) Put(k, detail::FormatList<N>(v));
  }
  template <typename F>
  void Rule(const char*, F) {}

 private:
  void Put(const char* k, const std::string& v) { out.push_back(std::string(k) + ": " + v); }
};

std::vector<std::string> ValuesOf(Scenario s) {
  Values v;
  detail::ScenarioFields(v, s);
  return v.out;
}

// One item in every list, so that the items' fields are walked too; the parts the rules tie
// to them (the perturbation's barrel, the circles footprint's circles) are on.
constexpr const char* kBase = R"(
name: fields
controller:
  obstacles:
    circles: [{centre_m: [0.1, 0], radius_m: 0.4}]
task:
  wrench_schedule: [{t_s: 0, wrench: [0, 0, -5, 0, 0, 0]}]
environment:
  barrel: {enabled: true}
  obstacles:
    - {position_m: [2, 0], radius_m: 0.2, height_m: 1}
    - {radius_m: 0.2, height_m: 1, path: [{t_s: 0, position_m: [3, 1]}]}
human:
  path_m: [[0.1, 0, 0]]
faults: [{type: ft_spike, t_s: 0.5, duration_s: 0.1}]
)";

// A post with a path takes its position and velocity from the path (sim::ValidateSceneConfig):
// those two keys keep their values on the second post; the first post, static, covers them.
bool FixedByThePath(const std::string& name) {
  return name == "environment.obstacles[1].position_m" ||
         name == "environment.obstacles[1].velocity_mps";
}

TEST(ScenarioFields, EveryDeclaredFieldRoundTrips) {
  const Scenario base = LoadScenarioString(kBase, "base.yaml");
  const std::vector<std::string> base_values = ValuesOf(base);
  Perturber counter(-1);
  Scenario walk = base;
  detail::ScenarioFields(counter, walk);
  ASSERT_GT(counter.count(), 150);  // every config's fields, not a part of them
  int changed = 0, skipped = 0;
  for (int k = 0; k < counter.count(); ++k) {
    Scenario a = base;
    Perturber p(k);
    detail::ScenarioFields(p, a);
    if (FixedByThePath(p.name())) {
      ++skipped;
      continue;
    }
    const std::vector<std::string> a_values = ValuesOf(a);
    if (a_values == base_values) {
      // Only the model's path keeps its value (it must name an existing file).
      EXPECT_EQ(p.name(), "sim.model_path") << "no other valid value found";
      continue;
    }
    ++changed;
    std::string written;
    try {
      written = ToYaml(a);
      const Scenario b = LoadScenarioString(written, "effective.yaml");
      EXPECT_EQ(ValuesOf(b), a_values) << p.name() << " did not round-trip:\n" << written;
    } catch (const std::exception& e) {
      ADD_FAILURE() << p.name() << ": " << e.what() << "\n" << written;
    }
  }
  EXPECT_EQ(skipped, 2);
  EXPECT_EQ(changed, counter.count() - 1 - skipped);
}

}  // namespace
}  // namespace mm::scenario
