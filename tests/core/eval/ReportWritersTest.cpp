#include "core/eval/EvaluationReport.h"
#include "core/eval/ReportWriters.h"
#include "core/util/Error.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace trestle
{
namespace
{

EvaluationReport makeReport()
{
  // truth: 4 background (1 predicted substructure), 2 substructure, 1 unlabelled, 1 id 9.
  std::vector<std::uint8_t> truth{ 0, 0, 0, 0, 1, 1, 255, 9 };
  std::vector<std::uint8_t> pred{ 0, 0, 0, 1, 1, 1, 0, 0 };
  EvaluationReport report(ClassSchema::bridge4());
  report.addCloud("bridge <1>", "truth.ply", "pred.ply", truth.data(), truth.size(), pred.data(),
    pred.size());
  return report;
}

TEST(ReportWriters, JsonHoldsTheFiguresAndNullForUndefinedIou)
{
  const auto j = nlohmann::json::parse(reportToJson(makeReport()));
  const auto& all = j.at("all");
  EXPECT_DOUBLE_EQ(all.at("classes")[0].at("iou").get<double>(), 3.0 / 4.0);
  EXPECT_DOUBLE_EQ(all.at("classes")[1].at("iou").get<double>(), 2.0 / 3.0);
  EXPECT_TRUE(all.at("classes")[2].at("iou").is_null());
  EXPECT_TRUE(all.at("classes")[3].at("iou").is_null());
  EXPECT_DOUBLE_EQ(all.at("miou").get<double>(), (0.75 + 2.0 / 3.0) / 2.0);
  EXPECT_EQ(all.at("classes_in_miou").get<int>(), 2);
  EXPECT_EQ(all.at("ignored_points").get<int>(), 2);
  EXPECT_EQ(all.at("confusion_matrix").at("ignored_truth_ids").at("255").get<int>(), 1);
  EXPECT_EQ(all.at("confusion_matrix").at("ignored_truth_ids").at("9").get<int>(), 1);
  EXPECT_EQ(all.at("confusion_matrix").at("rows_truth_columns_prediction")[0][1].get<int>(), 1);
  ASSERT_EQ(j.at("clouds").size(), 1u);
  EXPECT_EQ(j.at("clouds")[0].at("name").get<std::string>(), "bridge <1>");
}

TEST(ReportWriters, CsvHasPercentagesAndNaForUndefined)
{
  const std::string csv = reportToCsv(makeReport());
  EXPECT_NE(csv.find("all,0,background,75.000,"), std::string::npos) << csv;
  EXPECT_NE(csv.find("all,2,superstructure,n/a,n/a,n/a,0,0,0,0,0"), std::string::npos) << csv;
  EXPECT_NE(csv.find("all,,,70.833,2,83.333,6,2,0"), std::string::npos) << csv;
  EXPECT_NE(csv.find("all,background,3,1,0,0,0"), std::string::npos) << csv;
}

TEST(ReportWriters, HtmlIsSelfContainedAndEscapesNames)
{
  const std::string html = reportToHtml(makeReport());
  EXPECT_EQ(html.rfind("<!DOCTYPE html>", 0), 0u);
  EXPECT_NE(html.find("<svg"), std::string::npos);
  EXPECT_NE(html.find("bridge &lt;1&gt;"), std::string::npos);
  EXPECT_EQ(html.find("bridge <1>"), std::string::npos);
  EXPECT_EQ(html.find("<script"), std::string::npos);
  EXPECT_EQ(html.find("src="), std::string::npos);
  EXPECT_EQ(html.find("<link"), std::string::npos);
  EXPECT_NE(html.find("75.000"), std::string::npos);
  EXPECT_NE(html.find("n/a"), std::string::npos);
}

TEST(ReportWriters, WriteReportPicksTheFormatFromTheExtension)
{
  const auto dir = std::filesystem::temp_directory_path() / "trestle-eval-test";
  std::filesystem::create_directories(dir);
  const EvaluationReport report = makeReport();
  writeReport(report, dir / "r.json");
  writeReport(report, dir / "r.CSV");
  writeReport(report, dir / "r.html");
  auto read = [](const std::filesystem::path& p)
  {
    std::ifstream in(p);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  };
  EXPECT_EQ(read(dir / "r.json"), reportToJson(report));
  EXPECT_EQ(read(dir / "r.CSV"), reportToCsv(report));
  EXPECT_EQ(read(dir / "r.html"), reportToHtml(report));
  EXPECT_FALSE(std::filesystem::exists(dir / "r.json.tmp"));
  EXPECT_THROW(writeReport(report, dir / "r.txt"), FileError);
  EXPECT_THROW(writeReport(report, dir / "no-such-dir" / "r.json"), FileError);
  std::filesystem::remove_all(dir);
}

} // namespace
} // namespace trestle
