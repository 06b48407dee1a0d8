// wsdf-eval: scores a trajectory with the Freiburg relations metric or with ATE against a reference.
//   wsdf-eval relations --relations FILE --trajectory EST.tum [--baseline ODOM.tum] [--long-threshold 20]
//                       [--max-dt 0.01] [--json OUT.json]
//   wsdf-eval ate --reference REF.tum --trajectory EST.tum [--max-dt 0.01] [--align least-squares|first-pose]
//                 [--json OUT.json]
// Exit status: 0 on success, 1 on bad input (unreadable or malformed files, nothing matched), CLI11's
// codes for bad arguments.
#include <cstdio>
#include <exception>
#include <optional>
#include <string>

// GCC 12 at -O2 reports a false "potential null pointer dereference" inside CLI11's own
// CLI::detail::split (libstdc++ string move during vector growth); silence it for that header only.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wnull-dereference"
#include <CLI/CLI.hpp>
#pragma GCC diagnostic pop

#include "core/evaluation/ate_metric.h"
#include "core/evaluation/relations_metric.h"
#include "daemon/atomic_file_writer.h"
#include "daemon/files/evaluation_report.h"
#include "daemon/files/relations_file.h"
#include "daemon/files/tum_trajectory_file.h"
#include "daemon/version/build_info.h"

namespace {

struct Arguments {
  std::string relations, trajectory, baseline, reference, json;
  wsdf::RelationsMetricOptions relations_options;
  wsdf::AteOptions ate_options;
};

void WriteJson(const std::string& path, const nlohmann::json& json) {
  std::string error;
  if (!wsdf::WriteFileAtomically(path, json.dump(2) + "\n", &error)) {
    throw std::runtime_error(path + ": " + error);
  }
}

int RunRelations(const Arguments& args) {
  if (const std::string error = args.relations_options.Validate(); !error.empty()) {
    throw std::runtime_error(error);
  }
  const std::vector<wsdf::Relation> relations = wsdf::ReadRelations(args.relations);
  const wsdf::TrajectoryIndex estimate(wsdf::ReadTumTrajectory(args.trajectory));
  const wsdf::RelationsMetricResult result =
      wsdf::ComputeRelationsMetric(relations, estimate, args.relations_options);
  std::optional<wsdf::RelationsMetricResult> baseline;
  if (!args.baseline.empty()) {
    baseline = wsdf::ComputeRelationsMetric(
        relations, wsdf::TrajectoryIndex(wsdf::ReadTumTrajectory(args.baseline)), args.relations_options);
  }
  std::fputs(wsdf::FormatRelationsReport(result, args.relations_options, baseline).c_str(), stdout);
  if (!args.json.empty())
    WriteJson(args.json, wsdf::RelationsReportToJson(result, args.relations_options, baseline));
  if (result.all.matched == 0) {
    std::fprintf(stderr, "wsdf-eval: no relation has estimated poses at both stamps (within %g s)\n",
                 args.relations_options.max_time_difference_s);
    return 1;
  }
  if (result.all.unmatched > 0) {
    std::fprintf(stderr, "wsdf-eval: warning: %zu of %zu relations unmatched (not scored)\n",
                 result.all.unmatched, relations.size());
  }
  return 0;
}

int RunAte(const Arguments& args) {
  if (const std::string error = args.ate_options.Validate(); !error.empty()) throw std::runtime_error(error);
  const std::vector<wsdf::StampedPose2D> estimate = wsdf::ReadTumTrajectory(args.trajectory);
  const wsdf::TrajectoryIndex reference(wsdf::ReadTumTrajectory(args.reference));
  const wsdf::AteResult result = wsdf::ComputeAte(estimate, reference, args.ate_options);
  if (!result.ok()) throw std::runtime_error(result.error);
  std::fputs(wsdf::FormatAteReport(result, args.ate_options).c_str(), stdout);
  if (!args.json.empty()) WriteJson(args.json, wsdf::AteReportToJson(result, args.ate_options));
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Scores a 2D trajectory (TUM file): Freiburg relations metric or absolute trajectory error."};
  app.set_version_flag("--version", wsdf::VersionLine("wsdf-eval"));
  app.require_subcommand(1);
  Arguments args;

  CLI::App* relations = app.add_subcommand("relations", "Relations metric (Kuemmerle et al. 2009)");
  relations->add_option("--relations", args.relations, "Freiburg relations file")->required();
  relations->add_option("--trajectory", args.trajectory, "Estimated trajectory (TUM)")->required();
  relations->add_option("--baseline", args.baseline,
                        "Baseline trajectory to print beside it, e.g. raw odometry (TUM)");
  relations
      ->add_option("--long-threshold", args.relations_options.long_relation_threshold_s,
                   "Relations longer than this are also reported separately, s")
      ->capture_default_str();
  relations
      ->add_option("--max-dt", args.relations_options.max_time_difference_s,
                   "Largest stamp difference for matching a relation endpoint, s")
      ->capture_default_str();
  relations->add_option("--json", args.json, "Also write the result as JSON");

  CLI::App* ate = app.add_subcommand("ate", "Absolute trajectory error after alignment");
  ate->add_option("--reference", args.reference, "Reference trajectory (TUM)")->required();
  ate->add_option("--trajectory", args.trajectory, "Estimated trajectory (TUM)")->required();
  ate->add_option("--max-dt", args.ate_options.max_time_difference_s,
                  "Largest stamp difference for a match, s")
      ->capture_default_str();
  std::string alignment = "least-squares";
  ate->add_option("--align", alignment, "Alignment: least-squares or first-pose")
      ->check(CLI::IsMember({"least-squares", "first-pose"}))
      ->capture_default_str();
  ate->add_option("--json", args.json, "Also write the result as JSON");

  CLI11_PARSE(app, argc, argv);
  if (alignment == "first-pose") args.ate_options.alignment = wsdf::AteAlignment::kFirstPose;
  try {
    return relations->parsed() ? RunRelations(args) : RunAte(args);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "wsdf-eval: %s\n", e.what());
    return 1;
  }
}
