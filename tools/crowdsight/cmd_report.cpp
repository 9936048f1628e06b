// crowdsight report DIR: redraw a batch directory's plots and its self-contained report.html from the
// files the batch wrote (summary.json, predictions.csv, scatter.csv, cost_bins.csv).
#include "commands.hpp"

#include <crowdsight/eval/render_report.hpp>
#include <crowdsight/sim/diagnostics.hpp>

#include <filesystem>
#include <iostream>
#include <memory>

namespace crowdsight::cli {

namespace {
struct ReportOptions {
  std::string dir;
  eval::ReportDef def;
  bool no_frames = false;
};
}  // namespace

void add_report(CLI::App& app) {
  auto o = std::make_shared<ReportOptions>();
  auto* cmd = app.add_subcommand("report", "Redraw the plots and DIR/report.html of a batch directory");
  cmd->add_option("DIR", o->dir, "Batch output directory (holds summary.json and the CSVs)")->required();
  cmd->add_option("--scenario", o->def.scenario_path,
                  "Scenario file for the sample frames (default: summary.json's \"scenario\")");
  cmd->add_flag("--no-frames", o->no_frames, "Do not simulate a seed again to draw the sample frames");
  cmd->add_option("--dt", o->def.sample_dt_s, "Seconds between the sample frames t-dt, t, t+dt")
      ->check(positive_number())
      ->capture_default_str();
  cmd->add_option("--view", o->def.sample_view_m,
                  "Half side (m) of the sample frames' view around the robot; 0 = whole world")
      ->check(non_negative_number())
      ->capture_default_str();
  cmd->callback([o] {
    if (!std::filesystem::exists(o->dir))
      throw sim::InputError(sim::Diagnostic{o->dir, 0, "DIR", "no such directory"});
    if (!std::filesystem::is_directory(o->dir))
      throw sim::InputError(sim::Diagnostic{o->dir, 0, "DIR", "not a directory"});
    if (!std::filesystem::exists(std::filesystem::path(o->dir) / "summary.json") &&
        !std::filesystem::exists(std::filesystem::path(o->dir) / "scatter.csv"))
      throw sim::InputError(sim::Diagnostic{
          o->dir, 0, "DIR", "no summary.json or scatter.csv: not a crowdsight batch directory"});
    eval::check_report_inputs(o->dir);  // before anything is drawn: a refused report leaves the old one
    o->def.sample_frames = !o->no_frames;
    const std::string path = eval::write_report(o->dir, o->def);
    std::cerr << "crowdsight report: wrote " << path << " and " << o->dir << "/plots/*.png\n";
  });
}

}  // namespace crowdsight::cli
