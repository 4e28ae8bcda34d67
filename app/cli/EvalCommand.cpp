// trestle-cli eval --truth A --pred B [--truth C --pred D ...] --report OUT.json|.csv|.html:
// confusion matrix, per-class IoU (Eq. 5), mIoU, accuracy, per cloud and over all clouds.
// --bridge-codes / --background-codes score against an agency's classification (bridge or
// not, TruthCodes.h); --truth-class scores a scan of one component.

#include "CliCommand.h"
#include "TerminalProgress.h"

#include "core/cloud/ClassSchema.h"
#include "core/eval/EvaluationReport.h"
#include "core/eval/Reliability.h"
#include "core/eval/ReportWriters.h"
#include "core/eval/TruthCodes.h"
#include "core/io/CloudIO.h"
#include "core/util/Error.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>

namespace trestle::cli
{
namespace
{

std::string percent(const std::optional<double>& v)
{
  if (!v)
    return "n/a";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3f", *v * 100.0);
  return buf;
}

void printMetrics(const std::string& title, const SegmentationMetrics& m)
{
  std::printf("%s\n", title.c_str());
  std::printf("  %-20s %9s %11s %9s %14s\n", "class", "IoU %", "precision", "recall", "truth points");
  for (const ClassMetrics& c : m.classes)
    std::printf("  %-20s %9s %11s %9s %14llu\n", c.name.c_str(), percent(c.iou).c_str(),
      percent(c.precision).c_str(), percent(c.recall).c_str(),
      static_cast<unsigned long long>(c.truthPoints));
  std::printf("  mIoU %s %% (%zu classes), overall accuracy %s %%, %llu points evaluated, "
              "%llu ignored",
    percent(m.meanIou).c_str(), m.classesInMean, percent(m.overallAccuracy).c_str(),
    static_cast<unsigned long long>(m.evaluatedPoints),
    static_cast<unsigned long long>(m.ignoredPoints));
  if (m.invalidPredictions)
    std::printf(", %llu predicted outside the schema",
      static_cast<unsigned long long>(m.invalidPredictions));
  std::printf("\n");
}

class EvalCommand final : public CliCommand
{
public:
  void setup(CLI::App& app) override
  {
    app.add_option("--truth", truth_, "Cloud whose class column is the truth (repeatable)")
      ->required();
    app.add_option("--pred", pred_,
         "Cloud whose prediction column (or class column, when it has no prediction) is "
         "evaluated; pairs with the --truth of the same position")
      ->required();
    app.add_option("--report", reports_, "Report file(s): .json, .csv or .html (repeatable)");
    app.add_option("--schema", schemaFile_, "Class schema JSON (default: bridge-4class)");
    app.add_option("--bridge-codes", bridgeCodes_,
      "Truth is an agency's classification: these codes are the bridge (e.g. 17,26); every "
      "predicted class but background counts as bridge");
    app.add_option("--background-codes", backgroundCodes_,
      "With --bridge-codes: truth codes that are background (e.g. 1,2,3,4,5,6,9); other codes "
      "are left out");
    app.add_option("--truth-class", truthClass_,
      "Every truth point is this class (a scan of one component, e.g. substructure); --truth "
      "then needs no class column");
    app.add_flag("--quiet,-q", quiet_, "No progress output");
  }

  int run() override
  {
    if (truth_.size() != pred_.size())
      throw Error("eval: " + std::to_string(truth_.size()) + " --truth but " +
        std::to_string(pred_.size()) + " --pred; give them in pairs");
    for (const std::string& r : reports_)
      reportFormatFor(r); // refuse a bad extension before reading any cloud
    const ClassSchema predictedSchema =
      schemaFile_.empty() ? ClassSchema::bridge4() : ClassSchema::fromFile(schemaFile_);
    const bool byCodes = !bridgeCodes_.empty();
    if (byCodes == backgroundCodes_.empty())
      throw Error("eval: --bridge-codes and --background-codes go together");
    if (byCodes && !truthClass_.empty())
      throw Error("eval: --truth-class and --bridge-codes are two different truths; give one");
    TruthCodeMapping mapping;
    if (byCodes)
      mapping = { parseCodeList(bridgeCodes_, "--bridge-codes"),
        parseCodeList(backgroundCodes_, "--background-codes") };
    std::uint8_t truthClass = 255;
    if (!truthClass_.empty())
    {
      const ClassInfo* c = predictedSchema.findByName(truthClass_);
      if (!c)
        throw Error("eval: --truth-class '" + truthClass_ + "' is not a class of " +
          predictedSchema.name());
      truthClass = c->id;
    }
    const ClassSchema& schema = byCodes ? bridgeOrBackgroundSchema() : predictedSchema;
    EvaluationReport report(schema);
    Reliability pooled;
    for (std::size_t i = 0; i < truth_.size(); ++i)
    {
      PointCloud truth, pred;
      {
        TerminalProgress progress(quiet_);
        truth = readCloud(truth_[i], {}, &progress);
      }
      if (truthClass != 255)
      {
        truth.allocateLabels();
        std::fill_n(truth.labels(), truth.size(), truthClass);
      }
      if (!truth.hasLabels())
        throw FileError(truth_[i], "has no class column (class, label, classification, ...) "
                                   "to use as the truth");
      {
        TerminalProgress progress(quiet_);
        pred = readCloud(pred_[i], {}, &progress);
      }
      const std::uint8_t* predicted = pred.hasPrediction() ? pred.prediction()
        : pred.hasLabels()                                 ? pred.labels()
                                                           : nullptr;
      if (!predicted)
        throw FileError(pred_[i], "has neither a prediction column (pred, prediction, ...) "
                                  "nor a class column to evaluate");
      if (truth.size() != pred.size())
        throw Error("eval: truth '" + truth_[i] + "' has " + std::to_string(truth.size()) +
          " points but prediction '" + pred_[i] + "' has " + std::to_string(pred.size()) +
          "; they must be the same cloud in the same point order");
      const std::string field = pred.hasPrediction() ? pred.predictionOrigin().name
                                                     : pred.labelOrigin().name;
      // Name clouds by the truth file; a truth file evaluated twice gets its pair number.
      std::string name = std::filesystem::path(truth_[i]).stem().string();
      for (const CloudEvaluation& done : report.clouds())
        if (done.name == name)
          name += " #" + std::to_string(i + 1);
      if (byCodes)
      {
        const std::vector<std::uint8_t> t = mapTruthCodes(truth.labels(), truth.size(), mapping);
        const std::vector<std::uint8_t> p =
          mergeBridgeClasses(predicted, pred.size(), predictedSchema);
        report.addCloud(name, truth_[i], pred_[i] + " (" + field + ", bridge classes merged)",
          t.data(), t.size(), p.data(), p.size());
      }
      else
        report.addCloud(name, truth_[i],
          pred_[i] + " (" + field + ")", truth.labels(), truth.size(), predicted, pred.size());
      printMetrics(report.clouds().back().name, report.clouds().back().metrics);
      if (!byCodes && pred.hasPrediction())
        if (const Column* confidence = pred.findColumn("confidence"))
        {
          Reliability cloud;
          for (std::size_t k = 0; k < truth.size(); ++k)
            if (schema.find(truth.labels()[k]))
            {
              const double c = confidence->get(k);
              const double right = truth.labels()[k] == predicted[k] ? 1.0 : 0.0;
              cloud.add(c, 1.0, right);
              pooled.add(c, 1.0, right);
            }
          std::printf("  confidence: expected calibration error %.2f %% (%d bins)\n",
            100.0 * cloud.expectedCalibrationError(), cloud.bins());
        }
    }
    if (report.clouds().size() > 1)
    {
      printMetrics("all clouds", report.totalMetrics());
      if (pooled.totalWeight() > 0)
        std::printf("  confidence: expected calibration error %.2f %% (%d bins)\n",
          100.0 * pooled.expectedCalibrationError(), pooled.bins());
    }
    for (const std::string& r : reports_)
    {
      writeReport(report, r);
      std::printf("report: %s\n", r.c_str());
    }
    return 0;
  }

private:
  std::vector<std::string> truth_;
  std::vector<std::string> pred_;
  std::vector<std::string> reports_;
  std::string schemaFile_;
  std::string bridgeCodes_, backgroundCodes_, truthClass_;
  bool quiet_ = false;
};

} // namespace

TRESTLE_REGISTER_COMMAND(EvalCommand, "eval");

} // namespace trestle::cli
