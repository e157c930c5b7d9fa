#include "grasp_record_reader.h"

#include <gtest/gtest.h>

#include <numbers>
#include <string>

namespace iglic::io {
namespace {

const RecordField& field(std::string_view name) { return *record_field_named(name); }

// Places as a reader would build them, only when a message needs one.
std::string record_place() { return "in:7"; }
std::string field_place(const RecordField& field) {
  return "in:7: column " + std::string(field.name);
}

// A complete record becomes the grasp it describes, angles read with angle syntax.
TEST(GraspRecord, MakesTheGraspOfACompleteRecord) {
  GraspRecord record;
  record.clear();
  const auto where = [] { return std::string("in:7"); };
  record.parse_and_store(field("psi1"), "pi", where);
  record.parse_and_store(field("psi2"), "-45deg", where);
  record.store_number(field("ratio"), -0.75, "-0.75", where);
  record.store_text(field("name"), "P1");
  const GraspInput* input = record.finish(record_place, field_place);
  ASSERT_NE(input, nullptr);
  EXPECT_EQ(input->grasp.psi1, std::numbers::pi);
  EXPECT_EQ(input->grasp.psi2, -std::numbers::pi / 4);
  EXPECT_EQ(input->grasp.ratio, -0.75);
  EXPECT_FALSE(input->grasp.tg_ratio);
  EXPECT_EQ(*input->name, "P1");
}

// A missing required field is named, the first in table order; a plain number field does
// not take angle syntax.
TEST(GraspRecord, NamesTheFirstMissingFieldAndRefusesAnglesForNumbers) {
  GraspRecord record;
  record.clear();
  const auto where = [] { return std::string("in:7: column ratio"); };
  record.store_number(field("psi2"), 0.0, "0", where);
  EXPECT_EQ(record.finish(record_place, field_place), nullptr);
  EXPECT_EQ(record.error().message, "in:7: missing psi1");
  record.clear();
  record.parse_and_store(field("ratio"), "pi", where);
  EXPECT_EQ(record.error().message, "in:7: column ratio: \"pi\" is not a number");
}

// The first error wins, and a name read is kept with it, so that the error row of a bad
// record still names it.
TEST(GraspRecord, KeepsTheFirstErrorAndTheName) {
  GraspRecord record;
  record.clear();
  record.fail("in:7: first");
  record.store_text(field("name"), "P2");
  record.fail("in:7: second");
  EXPECT_EQ(record.finish(record_place, field_place), nullptr);
  EXPECT_EQ(record.error().message, "in:7: first");
  EXPECT_EQ(*record.error().name, "P2");
  record.clear();
  EXPECT_FALSE(record.failed());
  EXPECT_FALSE(record.error().name);
}

// A value the model refuses, tg_ratio outside (-1, 0) (Eq. 7), is named by its field's
// place and quoted as a number.
TEST(GraspRecord, AValueTheModelRefusesIsNamedByItsField) {
  GraspRecord record;
  record.clear();
  const auto where = [] { return std::string("in:7"); };
  record.store_number(field("psi1"), 3.0, "3", where);
  record.store_number(field("psi2"), 0.0, "0", where);
  record.store_number(field("ratio"), 0.5, "0.5", where);
  record.store_number(field("tg_ratio"), -1.5, "-1.5", where);
  EXPECT_EQ(record.finish(record_place, field_place), nullptr);
  EXPECT_EQ(record.error().message.rfind("in:7: column tg_ratio: -1.5 must lie", 0), 0u)
      << record.error().message;
}

}  // namespace
}  // namespace iglic::io
