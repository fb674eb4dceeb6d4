// mmsim schema prints the scenario layer's JSON Schema, and --reference its Markdown reference,
// exactly as the functions return them.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>

#include "common/mmsim_process.h"
#include "mm/scenario/schema/schema.h"

namespace {

using SchemaCommandTest = ::mm::test::MmsimProcessTest;

TEST_F(SchemaCommandTest, PrintsTheJsonSchema) {
  const auto r = Mmsim("schema");
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.out, mm::scenario::ScenarioJsonSchema());
  EXPECT_EQ(r.err, "");
}

TEST_F(SchemaCommandTest, ReferencePrintsTheMarkdown) {
  const auto r = Mmsim("schema --reference");
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.out, mm::scenario::ScenarioReferenceMarkdown());
}

TEST_F(SchemaCommandTest, UnknownFlagsExit2) { EXPECT_EQ(Mmsim("schema --bogus").code, 2); }

}  // namespace
