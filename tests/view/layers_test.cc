// The overlay table: names for scripts, keys, the defaults.
#include "view/layers.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <set>

namespace {

using mm::view::Layer;

TEST(Layers, NamesAndKeysAreUniqueAndFound) {
  std::set<std::string> names;
  std::set<char> keys;
  for (const auto& info : mm::view::AllLayers()) {
    EXPECT_TRUE(names.insert(info.name).second) << info.name;
    EXPECT_TRUE(keys.insert(info.key).second) << info.key;
    EXPECT_EQ(mm::view::LayerNamed(info.name), info.layer);
    Layer on_key = Layer::kPaths;
    ASSERT_TRUE(mm::view::LayerOnKey(static_cast<unsigned char>(info.key), &on_key));
    EXPECT_EQ(on_key, info.layer);
  }
  Layer unused = Layer::kPaths;
  EXPECT_FALSE(mm::view::LayerOnKey('x', &unused));
}

TEST(Layers, UnknownNameListsTheChoices) {
  try {
    mm::view::LayerNamed("rings");
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), ::testing::AllOf(::testing::HasSubstr("'rings'"),
                                           ::testing::HasSubstr("footprint, dampers")));
  }
}

TEST(Layers, ToggleFlipsOneLayer) {
  mm::view::LayerSet set;
  EXPECT_TRUE(set.on(Layer::kPaths));
  EXPECT_FALSE(set.on(Layer::kFootprint));
  set.Toggle(Layer::kFootprint);
  EXPECT_TRUE(set.on(Layer::kFootprint));
  EXPECT_TRUE(set.on(Layer::kPaths));
}

}  // namespace
