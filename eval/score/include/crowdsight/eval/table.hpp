// table.md (the paper's Table 1 layout, ours beside the paper's) and ablations.md.
#pragma once

#include <crowdsight/eval/summary.hpp>

#include <array>
#include <string>

namespace crowdsight::eval {

/// The paper's Table 1 (Agent, Obstacle, Incorrect, Unseen %, bands 0-0.5 ... 2.5-3.0 m).
inline constexpr std::array<std::array<double, kClassCount>, 6> kPaperTable{{
    {0.0, 33.33, 0.0, 66.67},
    {3.03, 83.33, 12.12, 1.52},
    {22.47, 32.58, 0.0, 44.94},
    {18.56, 35.33, 1.20, 44.91},
    {16.46, 17.09, 11.71, 54.75},
    {21.43, 5.0, 10.0, 63.57},
}};
inline constexpr int kPaperPredictions = 1780;

/// "1309 predictions within 3.0 m (first confirmation; 710 more were Self, left out)": the count that
/// the [batch] and [replay] summary lines report, `within` saying where ("3.0 m", "range").
std::string paper_count_phrase(const TableCounts& t, const std::string& within);

/// Markdown table of one variant, sampling mode and reading: every class over all predictions.
std::string band_table_markdown(const TableCounts& t, const EvalDef& def);

/// The paper comparison of one table: Self excluded from the percentages (its count beside), the
/// headline reading `t`, the strict Unseen `strict` beside it.
std::string paper_table_markdown(const TableCounts& t, const TableCounts& strict, const EvalDef& def,
                                 bool paper);
/// Paper columns only for the paper's own scenario with its 6 bands of 0.5 m.
bool paper_comparable(const RunInfo& info);
/// The hidden-space occupancy table (every variant and the prior).
std::string occupancy_markdown(const Aggregate& a, const RunInfo& info);

/// The paper's columns belong only beside the paper's setup: the scenario is named "paper" or its file
/// is paper.yaml / paper.yml (the HTML report applies the same rule, eval::is_paper_scenario there).
bool is_paper_scenario(const RunInfo& info);

/// Percentages printed with one decimal (%.1f of 100 * count / n, rounded once); Δ = exact ours - paper.
std::string table_markdown(const Aggregate& a, const RunInfo& info);
std::string ablations_markdown(const Aggregate& a, const RunInfo& info);

}  // namespace crowdsight::eval
