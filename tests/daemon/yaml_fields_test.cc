#include "daemon/yaml_fields.h"

#include <numbers>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace wsdf {
namespace {

using ::testing::ElementsAre;
using ::testing::IsEmpty;

TEST(YamlFields, ReadsPresentKeysAndKeepsDefaults) {
  const YAML::Node node = YAML::Load("a: 1.5\nb: 3\nc: true\nd: text\nangle_deg: 90\nchild: {x: 2}");
  std::vector<std::string> errors;
  YamlFields fields(node, "root", &errors);
  double a = 0, missing = 7;
  int b = 0;
  bool c = false;
  std::string d;
  double angle = 0;
  fields.Read("a", &a);
  fields.Read("b", &b);
  fields.Read("c", &c);
  fields.Read("d", &d);
  fields.Read("missing", &missing);
  fields.ReadDegrees("angle_deg", &angle);
  YamlFields child = fields.Child("child");
  double x = 0;
  child.Read("x", &x);
  child.Finish();
  fields.Finish();
  EXPECT_THAT(errors, IsEmpty());
  EXPECT_DOUBLE_EQ(a, 1.5);
  EXPECT_EQ(b, 3);
  EXPECT_TRUE(c);
  EXPECT_EQ(d, "text");
  EXPECT_DOUBLE_EQ(missing, 7);
  EXPECT_DOUBLE_EQ(angle, std::numbers::pi / 2);
  EXPECT_DOUBLE_EQ(x, 2);
}

TEST(YamlFields, ReportsWrongTypesAndUnknownKeysWithTheirPath) {
  const YAML::Node node = YAML::Load("a: [1, 2]\nb: 2.5\nc: maybe\ntypo: 1\nchild: {y: 1}\nnan: .nan");
  std::vector<std::string> errors;
  YamlFields fields(node, "root", &errors);
  double a = 0, nan_value = 0;
  int b = 0;
  bool c = false;
  fields.Read("a", &a);
  fields.Read("b", &b);
  fields.Read("c", &c);
  fields.Read("nan", &nan_value);
  YamlFields child = fields.Child("child");
  child.Finish();
  fields.Finish();
  EXPECT_THAT(errors, ElementsAre("root.a: expected a finite number", "root.b: expected an integer",
                                  "root.c: expected true or false", "root.nan: expected a finite number",
                                  "root.child.y: unknown key", "root.typo: unknown key"));
}

TEST(YamlFields, AKeyGivenTwiceIsAnError) {
  // yaml-cpp keeps both entries and a lookup finds the first: the second must not be silently ignored.
  const YAML::Node node = YAML::Load("{priority: 0, other: 1, priority: 50}");
  std::vector<std::string> errors;
  YamlFields fields(node, "runtime", &errors);
  int priority = -1, other = 0;
  fields.Read("priority", &priority);
  fields.Read("other", &other);
  fields.Finish();
  EXPECT_THAT(errors, ElementsAre("runtime.priority: given more than once"));
}

TEST(YamlFields, ReadsCountsWithAMinimum) {
  const YAML::Node node = YAML::Load("{scans: 12, zero: 0, below: -1}");
  std::vector<std::string> errors;
  YamlFields fields(node, "q", &errors);
  std::size_t scans = 3, zero = 5, below = 7, absent = 9;
  fields.ReadCount("scans", 1, &scans);
  fields.ReadCount("zero", 0, &zero);
  fields.ReadCount("below", 0, &below);
  fields.ReadCount("absent", 1, &absent);
  fields.Finish();
  EXPECT_EQ(scans, 12u);
  EXPECT_EQ(zero, 0u);
  EXPECT_EQ(below, 7u);  // refused: the default stays
  EXPECT_EQ(absent, 9u);
  EXPECT_THAT(errors, ElementsAre("q.below: must be >= 0"));
}

TEST(YamlFields, ANonMappingIsAnError) {
  std::vector<std::string> errors;
  YamlFields fields(YAML::Load("[1, 2]"), "root", &errors);
  double a = 1;
  fields.Read("a", &a);
  fields.Finish();
  EXPECT_THAT(errors, ElementsAre("root: expected a mapping"));
  EXPECT_DOUBLE_EQ(a, 1);
}

}  // namespace
}  // namespace wsdf
