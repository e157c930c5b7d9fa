#include "iglic/io/record_fields.h"

#include <gtest/gtest.h>

#include <numbers>
#include <string>
#include <vector>

namespace iglic::io {
namespace {

// The table holds the contract's fields in the contract's order.
TEST(RecordFields, AreTheContractFieldsInOrder) {
  std::vector<std::string_view> names;
  for (const RecordField& field : kRecordFields) names.push_back(field.name);
  EXPECT_EQ(names, (std::vector<std::string_view>{"name", "psi1", "psi2", "ratio", "tg_ratio",
                                                  "outcome", "n21", "n23", "n24", "c2_star",
                                                  "c1_star", "margin_angle", "margin_ratio"}));
}

// Every input field has the setter of its type and every field a value for result rows.
TEST(RecordFields, EachInputFieldCanBeStoredAndEachFieldWritten) {
  for (const RecordField& field : kRecordFields) {
    EXPECT_NE(field.value, nullptr) << field.name;
    EXPECT_NE(field.error_row_value, nullptr) << field.name;
    if (field.input == FieldInput::none) continue;
    const bool text = field.type == FieldType::text;
    EXPECT_EQ(field.store_text != nullptr, text) << field.name;
    EXPECT_EQ(field.store_number != nullptr, !text) << field.name;
  }
}

// What a reader stores through the table is what the writers take back out of it.
TEST(RecordFields, StoredInputsComeBackAsWrittenValues) {
  GraspInput input;
  record_field_named("name")->store_text(input, "P1");
  record_field_named("psi1")->store_number(input, std::numbers::pi);
  record_field_named("psi2")->store_number(input, -std::numbers::pi / 4);
  record_field_named("ratio")->store_number(input, -0.75);
  record_field_named("tg_ratio")->store_number(input, -0.5);
  const LiftabilityResult result = classify(input.grasp);
  const FieldValue name = record_field_named("name")->value(input, result);
  EXPECT_EQ(name.kind, FieldValue::Kind::text);
  EXPECT_EQ(name.text, "P1");
  EXPECT_EQ(record_field_named("ratio")->value(input, result).number, -0.75);
  EXPECT_EQ(record_field_named("tg_ratio")->value(input, result).number, -0.5);
  EXPECT_EQ(record_field_named("outcome")->value(input, result).text, "break4");
}

// A bad record's row keeps its name and says `error`; every other field is unknown.
TEST(RecordFields, ErrorRowsKeepTheNameAndTheErrorOutcome) {
  const RecordError error{"in:3: bad", "P7"};
  for (const RecordField& field : kRecordFields) {
    const FieldValue value = field.error_row_value(error);
    if (field.name == "name") {
      EXPECT_EQ(value.text, "P7");
    } else if (field.name == "outcome") {
      EXPECT_EQ(value.text, kErrorOutcome);
    } else {
      EXPECT_EQ(value.kind, FieldValue::Kind::unknown) << field.name;
    }
  }
}

// Messages list the fields from the table: optional model fields before descriptive text.
TEST(RecordFields, FieldListsForMessages) {
  using Names = std::vector<std::string_view>;
  EXPECT_EQ(input_field_names(), (Names{"name", "psi1", "psi2", "ratio", "tg_ratio"}));
  EXPECT_EQ(required_field_names(), (Names{"psi1", "psi2", "ratio"}));
  EXPECT_EQ(optional_field_names(), (Names{"tg_ratio", "name"}));
}

// Reading classify's output back passes over its result columns and `error`, not inputs.
TEST(RecordFields, OutputFieldsAreTheResultsAndError) {
  for (const std::string_view name : {"outcome", "n21", "n23", "n24", "c2_star", "c1_star",
                                      "error"}) {
    EXPECT_TRUE(is_output_field(name)) << name;
  }
  for (const std::string_view name : {"name", "psi1", "tg_ratio", "colour"}) {
    EXPECT_FALSE(is_output_field(name)) << name;
  }
  EXPECT_EQ(record_field_named("colour"), nullptr);
  EXPECT_EQ(field_index(*record_field_named("psi2")), 2u);
}

// The compile-time walk visits every field once, in table order.
TEST(RecordFields, ForEachRecordFieldVisitsInTableOrder) {
  std::vector<std::size_t> visited;
  for_each_record_field([&](auto index) { visited.push_back(index); });
  ASSERT_EQ(visited.size(), kRecordFields.size());
  for (std::size_t i = 0; i < visited.size(); ++i) EXPECT_EQ(visited[i], i);
}

}  // namespace
}  // namespace iglic::io
