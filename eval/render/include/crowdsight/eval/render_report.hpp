// Batch figures and the self-contained HTML report, drawn from a batch directory's files
// (summary.json, predictions.csv, scatter.csv, cost_bins.csv; CSVs read by header name).
// `crowdsight batch` calls write_report() at the end; `crowdsight report DIR` redraws.
#pragma once

#include <crowdsight/sim/scenario_loader.hpp>

#include <string>
#include <vector>

namespace crowdsight::eval {

struct PlotDef {
  int width = 1600;                  ///< px, every plot
  int height = 1000;                 ///< px
  double scatter_max_error_m = 0.0;  ///< m, y range of the scatter (larger errors drawn at the top edge);
                                     ///< 0 = fit the data: 10 % above the largest error, at least 1.5 x
                                     ///< the correct radius
  double correct_radius_m = 0.4;     ///< m, the correct/incorrect line
};

/// Write DIR/plots/{scatter,cost_bins,bands,lead_time,ablations}.png from whatever inputs exist.
/// Returns the paths written, in that order. Throws std::runtime_error if DIR has no batch outputs.
std::vector<std::string> write_batch_plots(const std::string& dir, const PlotDef& def = {});

struct ReportDef {
  std::string scenario_path;   ///< scenario of the sample frames; "" = summary.json's "scenario"
  sim::Overrides overrides;    ///< `--set` values the batch applied to that scenario
  bool sample_frames = true;   ///< simulate one seed again to draw frames t-dt, t, t+dt
  double sample_dt_s = 1.0;    ///< s, the dt of that sequence
  double sample_view_m = 3.6;  ///< m, half side of the sample frames' view around the robot (0 = whole world)
  std::string command;         ///< command that reproduces the batch; "" = summary.json's run.command
  PlotDef plots;
};

/// Throws sim::InputError (exit 2 in the CLI) naming the file unless DIR holds what a report is drawn from,
/// written by this version: summary.json (valid JSON with `seeds` and `paper_table`), scatter.csv,
/// cost_bins.csv, navigation_paths.csv when summary.json has `navigation`, and manifest.json (when present)
/// of this seed-file format. Nothing is written. `crowdsight report` calls it before drawing anything.
void check_report_inputs(const std::string& dir);

/// Write DIR/plots/*.png, DIR/frames_sample/*.png and DIR/report.html (one file, images embedded
/// as base64 data URIs). Returns the path of report.html. Sample frames are skipped with a note in
/// the report when the scenario file cannot be found. Draws what it finds (older summaries too); call
/// check_report_inputs first to refuse an incomplete or older directory.
std::string write_report(const std::string& dir, const ReportDef& def = {});

/// Paper Table 1 (reaction-based simulator, 80 setups): percentages per 0.5 m band from 0 to 3 m,
/// columns agent, obstacle, incorrect, unseen.
struct PaperBand {
  double min_m, max_m, agent, obstacle, incorrect, unseen;
};
const std::vector<PaperBand>& paper_table1();

/// Whether a batch's scenario is the paper's setup, so that its table and plots show the paper's columns:
/// summary.json's "scenario_name" is "paper", or its "scenario" file is named paper.yaml / paper.yml.
/// (eval::is_paper_scenario in table.hpp applies the same rule to table.md.)
bool is_paper_scenario(const std::string& scenario_name, const std::string& scenario_path);

}  // namespace crowdsight::eval
