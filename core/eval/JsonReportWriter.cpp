// reportToJson: the machine-readable evaluation report.

#include "core/eval/EvaluationReport.h"
#include "core/eval/ReportWriters.h"

#include <nlohmann/json.hpp>

namespace trestle
{
namespace
{

using nlohmann::json;

json optionalNumber(const std::optional<double>& v)
{
  return v ? json(*v) : json(nullptr);
}

json matrixJson(const ConfusionMatrix& matrix)
{
  json rows = json::array();
  json invalid = json::array();
  for (std::size_t t = 0; t < matrix.classCount(); ++t)
  {
    json row = json::array();
    for (std::size_t p = 0; p < matrix.classCount(); ++p)
      row.push_back(matrix.count(t, p));
    rows.push_back(std::move(row));
    invalid.push_back(matrix.invalidPredictions(t));
  }
  json ignored = json::object();
  for (int id = 0; id < 256; ++id)
    if (matrix.ignoredByTruthId()[id])
      ignored[std::to_string(id)] = matrix.ignoredByTruthId()[id];
  return json{ { "rows_truth_columns_prediction", std::move(rows) },
    { "predicted_outside_schema", std::move(invalid) },
    { "ignored_truth_ids", std::move(ignored) } };
}

json metricsJson(const SegmentationMetrics& m, const ConfusionMatrix& matrix)
{
  json classes = json::array();
  for (const ClassMetrics& c : m.classes)
    classes.push_back({ { "id", c.id }, { "name", c.name }, { "iou", optionalNumber(c.iou) },
      { "precision", optionalNumber(c.precision) }, { "recall", optionalNumber(c.recall) },
      { "truth_points", c.truthPoints }, { "predicted_points", c.predictedPoints },
      { "true_positives", c.truePositives }, { "false_positives", c.falsePositives },
      { "false_negatives", c.falseNegatives } });
  return json{ { "miou", optionalNumber(m.meanIou) }, { "classes_in_miou", m.classesInMean },
    { "overall_accuracy", optionalNumber(m.overallAccuracy) },
    { "evaluated_points", m.evaluatedPoints }, { "ignored_points", m.ignoredPoints },
    { "predicted_outside_schema", m.invalidPredictions }, { "classes", std::move(classes) },
    { "confusion_matrix", matrixJson(matrix) } };
}

} // namespace

std::string reportToJson(const EvaluationReport& report)
{
  json clouds = json::array();
  for (const CloudEvaluation& c : report.clouds())
  {
    json entry = metricsJson(c.metrics, c.matrix);
    entry["name"] = c.name;
    entry["truth"] = c.truthSource;
    entry["prediction"] = c.predictionSource;
    clouds.push_back(std::move(entry));
  }
  json classIds = json::array();
  for (const ClassInfo& info : report.schema().classes())
    classIds.push_back({ { "id", info.id }, { "name", info.name } });
  json root{ { "trestle_report", 1 },
    { "schema", { { "name", report.schema().name() },
                  { "fingerprint", report.schema().fingerprint() },
                  { "classes", std::move(classIds) } } },
    { "conventions",
      "IoU = TP/(TP+FP+FN) (Eq. 5); null when TP+FP+FN = 0, and then left out of miou. "
      "Truth ids outside the schema are ignored. A prediction outside the schema on a labelled "
      "point is a false negative of its truth class. 'all' pools the points of every cloud." },
    { "clouds", std::move(clouds) },
    { "all", metricsJson(report.totalMetrics(), report.totalMatrix()) } };
  return root.dump(2) + "\n";
}

} // namespace trestle
