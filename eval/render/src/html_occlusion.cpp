#include "html_occlusion.hpp"

#include <cstdio>

namespace crowdsight::eval {

namespace {

std::string fmt(std::optional<double> v, int digits) {
  if (!v) return "&ndash;";
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.*f", digits, *v);
  return buf;
}

std::string ci(const data::Json& s, const std::string& key, int digits) {
  const data::Json* c = s.get("ci95");
  const data::Json* v = c ? c->get(key) : nullptr;
  if (!v || v->type != data::Json::Type::Array || v->arr.size() != 2) return "";
  const auto& a = v->arr;
  if (a[0].type != data::Json::Type::Number || a[1].type != data::Json::Type::Number) return "";
  return " <span class=\"ci\">[" + fmt(a[0].n, digits) + "&ndash;" + fmt(a[1].n, digits) + "]</span>";
}

std::string text(const std::string& s) {
  std::string o;
  for (char c : s) o += c == '<' ? "&lt;" : c == '>' ? "&gt;" : c == '&' ? "&amp;" : std::string(1, c);
  return o;
}

std::string paper_table(const data::Json& t) {
  const data::Json* bands = t.get("bands");
  if (!bands || bands->type != data::Json::Type::Array) return "";
  std::string h =
      "<div class=\"scroll\"><table><thead><tr><th>Distance (m)</th><th>n</th><th>Agent %</th><th>Obstacle "
      "%</th><th>Incorrect %</th><th>Unseen %</th><th>Self (excluded)</th><th>Unseen, strict "
      "%</th></tr></thead>"
      "<tbody>\n";
  for (const auto& b : bands->arr) {
    h += "<tr><td>" + fmt(b.number("min_m"), 1) + "&ndash;" + fmt(b.number("max_m"), 1) + "</td><td>" +
         fmt(b.number("count"), 0) + "</td>";
    for (const char* k : {"agent_pct", "obstacle_pct", "incorrect_pct", "unseen_pct"})
      h += "<td>" + fmt(b.number(k), 1) + "</td>";
    h += "<td>" + fmt(b.number("self"), 0) + "</td><td>" + fmt(b.number("unseen_strict_pct"), 1) +
         "</td></tr>\n";
  }
  h += "<tr class=\"total\"><td>all</td><td>" + fmt(t.number("predictions"), 0) +
       "</td><td></td><td></td><td>" + fmt(t.number("incorrect_pct"), 1) + "</td><td>" +
       fmt(t.number("unseen_pct"), 1) + "</td><td>" + fmt(t.number("self"), 0) + "</td><td>" +
       fmt(t.number("unseen_strict_pct"), 1) + "</td></tr>\n";
  return h + "</tbody></table></div>\n";
}

}  // namespace

std::string occlusion_html(const data::Json& s) {
  const data::Json* first = s.get("paper_table");
  const data::Json* frame = s.get("per_frame");
  const data::Json* occ = s.get("occupancy");
  if (!first || !frame || !occ || !occ->is_object()) return "";
  std::string h;
  h += "<h2>Protocol v2: what the LiDAR cannot see</h2>\n"
       "<p>Self (a prediction on the very person whose swerve produced it) is excluded from the percentages; "
       "Unseen is the <em>location</em> reading (the prediction lies where the LiDAR cannot see), the strict "
       "reading beside it. Brackets: 95 % bootstrap intervals over seeds (eval/README.md sections 3, "
       "10&ndash;14)."
       "</p>\n";
  h += "<h3>Once per fused obstacle, at first confirmation</h3>\n<p>How often the predictor's decisions are "
       "right "
       "when it makes them. Incorrect " +
       fmt(first->number("incorrect_pct"), 1) + " %" + ci(s, "incorrect_pct", 1) + ", Unseen " +
       fmt(first->number("unseen_pct"), 1) + " %" + ci(s, "unseen_pct", 1) + ".</p>\n" + paper_table(*first);
  h +=
      "<h3>Every frame: what a planner sees at any moment</h3>\n<p>A wrong obstacle that lives 5 s counts 50 "
      "times. Incorrect " +
      fmt(frame->number("incorrect_pct"), 1) + " %" + ci(s, "per_frame_incorrect_pct", 1) + ", Unseen " +
      fmt(frame->number("unseen_pct"), 1) + " %" + ci(s, "per_frame_unseen_pct", 1) + ".</p>\n" +
      paper_table(*frame);
  const data::Json* def = s.get("occupancy_def");
  h += "<h3>Occupancy of the hidden space (the fair comparison)</h3>\n<p>Cells the LiDAR cannot see within "
       "range "
       "(inside visible entities left out), scored by the costmap a planner gets; a hidden person's cells "
       "without that person's own evidence (the marks their own swerve drew, the memory's cells their own "
       "returns left). Threshold cost &ge; " +
       fmt(def ? def->number("threshold_cost") : std::nullopt, 0) + "; the LiDAR memory forgets after " +
       fmt(def ? def->number("lidar_only_forget_s") : std::nullopt, 0) +
       " s; matched budget = the full predictor's false-alarm area, " +
       fmt(def ? def->number("budget_m2") : std::nullopt, 4) +
       " m&sup2; per frame. The prior's AP is the base rate. <code>reaction_oracle</code> is the ceiling of "
       "people-as-sensors (every entity a tracked person swerved from, drawn exactly, from the simulator's "
       "reaction labels; <code>_window</code>: static obstacles forgotten a window after the last swerve): "
       "not a method, a bound (eval/README.md section 10).</p>\n";
  h += "<div class=\"scroll\"><table><thead><tr><th>variant</th><th>AP</th><th>AUROC</th><th>Brier</th>"
       "<th>precision</th><th>recall</th><th>false alarm (m&sup2;/frame)</th><th>AP static</th><th>AP "
       "people</th>"
       "<th>recall at matched budget</th><th>never-seen obstacles, matched</th></tr></thead><tbody>\n";
  const data::Json* rm = s.get("hidden_recall_matched");
  const data::Json* rmo = s.get("hidden_recall_matched_obstacles");
  for (const auto& [name, o] : occ->obj) {
    const data::Json* st = o.get("static");
    const data::Json* pe = o.get("people");
    h += "<tr><td>" + text(name) + "</td><td>" + fmt(o.number("ap"), 4) + ci(s, "ap_" + name, 4) +
         "</td><td>" + fmt(o.number("auroc"), 3) + "</td><td>" + fmt(o.number("brier"), 4) + "</td><td>" +
         fmt(o.number("precision"), 3) + "</td><td>" + fmt(o.number("recall"), 3) + "</td><td>" +
         fmt(o.number("false_alarm_m2"), 4) + "</td><td>" + fmt(st ? st->number("ap") : std::nullopt, 4) +
         "</td><td>" + fmt(pe ? pe->number("ap") : std::nullopt, 4) + "</td><td>" +
         fmt(rm ? rm->number(name) : std::nullopt, 3) + ci(s, "hidden_recall_matched_" + name, 3) +
         "</td><td>" + fmt(rmo ? rmo->number(name) : std::nullopt, 3) + "</td></tr>\n";
  }
  h += "</tbody></table></div>\n";
  if (const data::Json* lead = s.get("lead_time_v2")) {
    const data::Json* iv = lead->get("interval_s");
    const data::Json* lv = lead->get("lead_vs_lidar_only_s");
    const data::Json* lf = lv ? lv->get("full") : nullptr;
    h += "<p>Hidden intervals last median " + fmt(iv ? iv->number("median") : std::nullopt, 2) + " s (p90 " +
         fmt(iv ? iv->number("p90") : std::nullopt, 2) +
         " s): the lead time over the LiDAR is mostly the interval's length. Against the LiDAR's own memory "
         "the "
         "full predictor knew earlier by a mean of " +
         fmt(lf ? lf->number("mean") : std::nullopt, 3) + " s (median " +
         fmt(lf ? lf->number("median") : std::nullopt, 3) + " s)";
    // Intervals the LiDAR never sighted and the memory never covered run to their last hidden frame: the
    // episode's length, not a lead (eval/README.md section 12).
    const data::Json* open = lead->get("lead_vs_lidar_only_open");
    const auto n_open = open ? open->number("full") : std::nullopt;
    if (n_open && *n_open > 0)
      h += "; " + fmt(n_open, 0) + " of its " + fmt(lf ? lf->number("count") : std::nullopt, 0) +
           " intervals were never sighted and never in the memory, and theirs runs to the episode's end: a "
           "count of what the memory missed, not a lead";
    h += ".</p>\n";
  }
  return h;
}

}  // namespace crowdsight::eval
