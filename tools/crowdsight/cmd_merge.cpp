// crowdsight merge DIR... --out DIR: combine `batch --shard` outputs into the result of one run.
#include "commands.hpp"

#include <crowdsight/eval/batch.hpp>
#include <crowdsight/eval/render_report.hpp>

#include <iostream>
#include <memory>

namespace crowdsight::cli {

void add_merge(CLI::App& app, int argc, char** argv) {
  auto dirs = std::make_shared<std::vector<std::string>>();
  auto out = std::make_shared<std::string>();
  auto* cmd =
      app.add_subcommand("merge", "Combine shard directories of `crowdsight batch --shard` into one result");
  cmd->add_option("DIR", *dirs, "Shard output directories")->required();
  cmd->add_option("--out,-o", *out, "Output directory")->required();
  std::string command;
  for (int i = 0; i < argc; ++i) command += (i ? " " : "") + std::string(argv[i]);
  cmd->callback([dirs, out, command] {
    check_out_dir(*out);
    const auto done = eval::merge_batches(*dirs, *out, command, std::cerr);
    // plots + report.html, as batch draws them (the scenario and --set values from the manifest)
    std::cerr << "[merge] report " << eval::write_report(done.out_dir, eval::ReportDef{}) << "\n";
  });
}

}  // namespace crowdsight::cli
