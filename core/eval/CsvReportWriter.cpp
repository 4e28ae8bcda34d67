// reportToCsv: the spreadsheet evaluation report — three tables separated by blank lines:
// per-class figures, per-scope summary, confusion matrices. Scope "all" pools every cloud.

#include "core/eval/EvaluationReport.h"
#include "core/eval/ReportWriters.h"

#include <cstdio>

namespace trestle
{

std::string csvField(const std::string& s)
{
  if (s.find_first_of(",\"\n\r") == std::string::npos)
    return s;
  std::string out = "\"";
  for (char c : s)
  {
    if (c == '"')
      out += '"';
    out += c;
  }
  return out + "\"";
}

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

struct Scope
{
  std::string name, truth, prediction;
  const ConfusionMatrix* matrix;
  const SegmentationMetrics* metrics;
};

} // namespace

std::string reportToCsv(const EvaluationReport& report)
{
  std::vector<Scope> scopes;
  for (const CloudEvaluation& c : report.clouds())
    scopes.push_back({ c.name, c.truthSource, c.predictionSource, &c.matrix, &c.metrics });
  scopes.push_back({ "all", "", "", &report.totalMatrix(), &report.totalMetrics() });

  std::string out = "scope,class_id,class,iou_pct,precision_pct,recall_pct,truth_points,"
                    "predicted_points,true_positives,false_positives,false_negatives\n";
  for (const Scope& s : scopes)
    for (const ClassMetrics& c : s.metrics->classes)
      out += csvField(s.name) + "," + std::to_string(c.id) + "," + csvField(c.name) + "," +
        percent(c.iou) + "," + percent(c.precision) + "," + percent(c.recall) + "," +
        std::to_string(c.truthPoints) + "," + std::to_string(c.predictedPoints) + "," +
        std::to_string(c.truePositives) + "," + std::to_string(c.falsePositives) + "," +
        std::to_string(c.falseNegatives) + "\n";

  out += "\nscope,truth,prediction,miou_pct,classes_in_miou,overall_accuracy_pct,"
         "evaluated_points,ignored_points,predicted_outside_schema\n";
  for (const Scope& s : scopes)
    out += csvField(s.name) + "," + csvField(s.truth) + "," + csvField(s.prediction) + "," +
      percent(s.metrics->meanIou) + "," + std::to_string(s.metrics->classesInMean) + "," +
      percent(s.metrics->overallAccuracy) + "," + std::to_string(s.metrics->evaluatedPoints) +
      "," + std::to_string(s.metrics->ignoredPoints) + "," +
      std::to_string(s.metrics->invalidPredictions) + "\n";

  out += "\nscope,truth_class";
  for (const ClassInfo& info : report.schema().classes())
    out += ",pred_" + csvField(info.name);
  out += ",pred_outside_schema\n";
  for (const Scope& s : scopes)
    for (std::size_t t = 0; t < s.matrix->classCount(); ++t)
    {
      out += csvField(s.name) + "," + csvField(report.schema().classes()[t].name);
      for (std::size_t p = 0; p < s.matrix->classCount(); ++p)
        out += "," + std::to_string(s.matrix->count(t, p));
      out += "," + std::to_string(s.matrix->invalidPredictions(t)) + "\n";
    }
  return out;
}

} // namespace trestle
