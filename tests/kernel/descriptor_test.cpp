// Descriptors, parameters and the JSON writer: the static data everything else reads.
#include <basinmesh/data/basin_model.hpp>
#include <basinmesh/data/quality_report.hpp>
#include <basinmesh/json_writer.hpp>
#include <basinmesh/stage_descriptor.hpp>

#include <gtest/gtest.h>

namespace basinmesh {
namespace {

TEST(StageDescriptor, BuildsTypedPortsAndParameters) {
  const auto d = StageDescriptor("smoothers.laplacian", "Harmonic smoothing")
                     .input<BasinModel>("model", "in")
                     .output<BasinModel>("model", "out")
                     .param<std::string>("weights", "cotangent", "edge weights")
                     .choices({"uniform", "cotangent"})
                     .param<double>("tolerance", 1e-8, "residual")
                     .range(1e-14, 0.1)
                     .param<std::vector<int>>("cells", std::vector<int>{120, 80}, "cells")
                     .items(2, 2)
                     .required_param<int>("sweeps", "how many");
  EXPECT_EQ(d.kind(), "smoothers");
  EXPECT_EQ(d.input("model")->type_name, "basinmesh.BasinModel@1");
  EXPECT_EQ(d.param("weights")->type, ParamType::choice);
  EXPECT_EQ(d.param("cells")->type, ParamType::integer_list);
  EXPECT_EQ(format_value(*d.param("cells")->default_value), "[120, 80]");
  EXPECT_EQ(format_value(*d.param("tolerance")->default_value), "1e-08");
  EXPECT_TRUE(d.param("sweeps")->required());
  EXPECT_EQ(d.param("missing"), nullptr);
}

TEST(StageDescriptor, RejectsDeclaringANameTwice) {
  auto d = StageDescriptor("a.b", "x").param<int>("n", 1, "n");
  EXPECT_THROW(d.param<int>("n", 2, "again"), std::logic_error);
  EXPECT_THROW(StageDescriptor("a.b", "x").choices({"u"}), std::logic_error);
}

TEST(JsonWriter, EscapesAndKeepsNumbersExact) {
  JsonWriter w(0);
  w.begin_object().key("s").value("a\"b\n").key("x").value(0.1).key("n").value(std::int64_t{-3});
  w.key("nan").value(std::nan("")).key("list").begin_array().value(true).null().end_array().end_object();
  EXPECT_EQ(w.str(), R"({"s":"a\"b\n","x":0.1,"n":-3,"nan":null,"list":[true,null]})");
}

TEST(QualityReport, SummarizesWithNearestRankPercentilesAndFixedBins) {
  std::vector<double> v;
  for (int i = 100; i >= 1; --i) v.push_back(i / 100.0);  // 0.01 .. 1.00, unsorted
  const auto s = QualityReport::summarize(v, 0, 1, 10);
  EXPECT_DOUBLE_EQ(s.min, 0.01);
  EXPECT_DOUBLE_EQ(s.max, 1.0);
  EXPECT_DOUBLE_EQ(s.p1, 0.01);
  EXPECT_DOUBLE_EQ(s.p5, 0.05);
  EXPECT_DOUBLE_EQ(s.median, 0.50);
  EXPECT_DOUBLE_EQ(s.p95, 0.95);
  EXPECT_NEAR(s.mean, 0.505, 1e-12);
  ASSERT_EQ(s.histogram.size(), 10U);
  EXPECT_EQ(s.histogram.front(), 9U);  // 0.01 .. 0.09
  EXPECT_EQ(s.histogram.back(), 11U);  // 0.90 .. 1.00 (the top edge falls in the last bin)
}

}  // namespace
}  // namespace basinmesh
