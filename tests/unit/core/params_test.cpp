// core/params.hpp on a table made here: defaults read from the struct, value text both ways,
// range and type checks that name the key.
#include <gtest/gtest.h>

#include "tessera/core/params.hpp"
#include "tessera/core/status.hpp"

using namespace tessera;

namespace {

enum class Shape { round, square, odd };
const char* to_string(Shape s) { return s == Shape::round ? "round" : s == Shape::square ? "square" : "odd"; }

struct Sample {
  bool on = true;
  int count = 3;
  std::size_t frame = 7;
  float scale = 1.4f;
  double angle_deg = 15.0;
  std::string label = "all";
  Shape shape = Shape::square;
  Rgba tint = pack_rgba(200, 100, 50);
  std::optional<double> limit;
  std::vector<std::int64_t> ids{4, 5};
};

const FieldTable<Sample> sample_fields{"sample", "A table for the test", {
    field<&Sample::on>("on", "", "a flag"),
    field<&Sample::count>("count", range(1, 10), "", "an int"),
    field<&Sample::frame>("frame", "", "an unsigned"),
    field<&Sample::scale>("scale", range(0.1, 10.0), "", "a float"),
    field<&Sample::angle_deg>("angle_deg", range(0.0, 90.0), "deg", "a double"),
    field<&Sample::label>("label", "", "text"),
    choice_field<&Sample::shape>("shape", choices<Shape, 3, to_string>(), "an enum"),
    color_field<&Sample::tint>("tint", "a colour"),
    field<&Sample::limit>("limit", at_least(0.0), "", "optional"),
    field<&Sample::ids>("ids", "", "a list"),
}};

std::string error_of(const FieldInfo& f, std::string_view text) {
  try {
    check_value(f, parse_value(f, text));
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(Params, DefaultsAreTheStructsInitialisers) {
  const FieldInfo& f = *sample_fields.find("angle_deg");
  EXPECT_EQ(std::get<double>(sample_fields.default_value(f)), 15.0);
  EXPECT_EQ(format_value(*sample_fields.find("scale"), sample_fields.default_value(*sample_fields.find("scale"))), "1.4");
  EXPECT_EQ(format_value(*sample_fields.find("tint"), sample_fields.default_value(*sample_fields.find("tint"))), "#c86432ff");
  EXPECT_EQ(format_value(*sample_fields.find("shape"), sample_fields.default_value(*sample_fields.find("shape"))), "square");
  EXPECT_EQ(format_value(*sample_fields.find("limit"), sample_fields.default_value(*sample_fields.find("limit"))), "none");
  EXPECT_EQ(format_value(*sample_fields.find("ids"), sample_fields.default_value(*sample_fields.find("ids"))), "4,5");
}

TEST(Params, TextRoundTripsForEveryKind) {
  Sample s;
  const char* texts[][2] = {{"on", "false"},  {"count", "9"},    {"frame", "123456789012"}, {"scale", "0.3"},
                            {"angle_deg", "42.5"}, {"label", "protein and name CA"}, {"shape", "odd"},
                            {"tint", "#0a0b0c0d"}, {"limit", "2.5"}, {"ids", "1,-2,3"}};
  for (auto& [key, text] : texts) {
    const FieldInfo& f = *sample_fields.find(key);
    FieldValue v = parse_value(f, text);
    check_value(f, v);
    f.set(&s, v);
    EXPECT_EQ(format_value(f, f.get(&s)), text) << key;
  }
  EXPECT_FALSE(s.on);
  EXPECT_EQ(s.frame, 123456789012u);
  EXPECT_EQ(s.scale, 0.3f);
  EXPECT_EQ(s.shape, Shape::odd);
  EXPECT_EQ(s.tint, pack_rgba(10, 11, 12, 13));
  EXPECT_EQ(s.limit, 2.5);
  EXPECT_EQ(s.ids, (std::vector<std::int64_t>{1, -2, 3}));
  EXPECT_EQ(std::get<std::int64_t>(parse_value(*sample_fields.find("tint"), "1,2,3")), std::int64_t(pack_rgba(1, 2, 3)));
}

TEST(Params, BadValues_NameTheKeyAndWhatWasExpected) {
  EXPECT_EQ(error_of(*sample_fields.find("count"), "11"), "\"count\": must be 1 .. 10, got 11");
  EXPECT_EQ(error_of(*sample_fields.find("count"), "2.5"), "\"count\": expected an integer, got \"2.5\"");
  EXPECT_EQ(error_of(*sample_fields.find("frame"), "-1"), "\"frame\": must be >= 0, got -1");
  EXPECT_EQ(error_of(*sample_fields.find("angle_deg"), "nan"), "\"angle_deg\": must be 0 .. 90, got nan");
  EXPECT_EQ(error_of(*sample_fields.find("shape"), "oval"), "\"shape\": expected one of round | square | odd, got \"oval\"");
  EXPECT_EQ(error_of(*sample_fields.find("on"), "maybe"), "\"on\": expected true or false, got \"maybe\"");
  EXPECT_NE(error_of(*sample_fields.find("tint"), "1,2,256"), "");
  EXPECT_NE(error_of(*sample_fields.find("limit"), "-3"), "");
  EXPECT_EQ(error_of(*sample_fields.find("limit"), "none"), "");
}

TEST(Params, MarkdownTable_ListsEveryFieldWithDefaultRangeAndUnit) {
  const std::string md = markdown_table(sample_fields);
  EXPECT_NE(md.find("| `angle_deg` | number | `15` | `0 .. 90` | deg | a double |"), std::string::npos) << md;
  EXPECT_NE(md.find("| `shape` | choice | `square` | `round \\| square \\| odd` |"), std::string::npos) << md;
  int rows = 0;
  for (std::size_t p = md.find("\n| `"); p != std::string::npos; p = md.find("\n| `", p + 1)) ++rows;
  EXPECT_EQ(rows, 10);
}
