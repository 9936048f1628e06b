// crowdsight-diag-incorrect: where do the `full` predictor's wrong predictions come from? (issue 11)
//
//   crowdsight-diag-incorrect SCENARIO [--seeds N] [--first-seed S] [--set KEY=VALUE ...]
//
// Runs the scenario's predictor (v2 defaults unless its predictor: section or --set says otherwise) on
// seeds S..S+N-1 and scores every output prediction as `crowdsight batch` does (eval/README.md section 3:
// in range, Self excluded, location reading), in both samplings (first confirmation, every frame). Each
// prediction is attributed, at its first output, to what the simulator says each supporting person was
// swerving from during the last window_s (the latest reacting step): the robot, a person (tracked or not,
// standing or walking), an obstacle (seen or not) — or nothing (no reaction in the window: a goal turn or
// a turn after the reaction ended). A supporter whose reaction had ended by the frame is also counted as
// `ended`. Prints, per cause, the predictions and the incorrect share, then the incorrect ones by band,
// kind, nearest entity, age, the distance to the nearest supporter the robot tracks (what a predictor could
// know) and whether they were right at their first output. A measurement tool, not part of the protocol.
#include <crowdsight/eval/classify.hpp>
#include <crowdsight/eval/experiment.hpp>
#include <crowdsight/predictor/predictor.hpp>
#include <crowdsight/sim/episode.hpp>

#include "diag_options.hpp"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <deque>
#include <map>
#include <optional>
#include <string>
#include <unordered_map>
#include <variant>
#include <vector>

namespace ce = crowdsight::eval;
namespace cp = crowdsight::predictor;
namespace cs = crowdsight::sim;

namespace {

enum Cause {
  Robot,
  PersonTrackedWalking,
  PersonTrackedStanding,
  PersonHiddenWalking,
  PersonHiddenStanding,
  ObstacleSeen,
  ObstacleHidden,
  Wall,
  None,
  kCauses
};
const char* kCauseNames[kCauses] = {"robot",
                                    "person tracked walking",
                                    "person tracked standing",
                                    "person hidden walking",
                                    "person hidden standing",
                                    "obstacle seen",
                                    "obstacle hidden",
                                    "wall",
                                    "nothing (no reaction)"};

struct Reaction {
  double time = -1e300;
  Cause cause = None;
  int person = -1;
  cs::Vec2 person_pos = cs::Vec2::Zero();  // the cause person's position at the reaction
};

struct Counter {
  double n = 0, bad = 0;
  void add(bool incorrect, double w = 1.0) {
    n += w;
    if (incorrect) bad += w;
  }
};

struct Born {
  double w[kCauses] = {};  // share of the prediction per cause (1/supporters each)
  bool ended = false;      // some supporter's reaction had ended by the frame of the first output
  bool correct_at_birth = false;
  bool in_range_at_birth = false;
  double birth_time = 0.0;
  std::vector<std::pair<int, cs::Vec2>> cause_people;  // cause person ids and their positions then
};

struct Tally {
  Counter by_cause[kCauses];
  Counter ended, not_ended;
  std::map<std::string, Counter> rows;  // free-form rows
  Counter total;
  Counter band[6];
};

void add_row(Tally& t, const std::string& key, bool bad) {
  t.rows[key].add(bad);
}

void print(const char* title, const Tally& t) {
  std::printf("## %s: %.0f predictions, %.1f %% incorrect\n", title, t.total.n,
              t.total.n > 0 ? 100.0 * t.total.bad / t.total.n : 0.0);
  std::printf("bands 0.0-3.0 (n / incorrect %%):");
  for (const auto& b : t.band) std::printf("  %.0f / %.1f", b.n, b.n > 0 ? 100.0 * b.bad / b.n : 0.0);
  std::printf(
      "\n| cause of the source swerve | predictions | incorrect | incorrect %% | share of all incorrect %% "
      "|\n"
      "|---|---:|---:|---:|---:|\n");
  for (int c = 0; c < kCauses; ++c) {
    const Counter& k = t.by_cause[c];
    if (k.n <= 0) continue;
    std::printf("| %s | %.1f | %.1f | %.1f | %.1f |\n", kCauseNames[c], k.n, k.bad, 100.0 * k.bad / k.n,
                t.total.bad > 0 ? 100.0 * k.bad / t.total.bad : 0.0);
  }
  std::printf("| (a supporter's reaction had ended) | %.0f | %.0f | %.1f | %.1f |\n", t.ended.n, t.ended.bad,
              t.ended.n > 0 ? 100.0 * t.ended.bad / t.ended.n : 0.0,
              t.total.bad > 0 ? 100.0 * t.ended.bad / t.total.bad : 0.0);
  std::printf(
      "| row | predictions | incorrect | incorrect %% | share of all incorrect %% "
      "|\n|---|---:|---:|---:|---:|\n");
  for (const auto& [key, k] : t.rows)
    std::printf("| %s | %.0f | %.0f | %.1f | %.1f |\n", key.c_str(), k.n, k.bad,
                k.n > 0 ? 100.0 * k.bad / k.n : 0.0, t.total.bad > 0 ? 100.0 * k.bad / t.total.bad : 0.0);
  std::printf("\n");
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Where do the full predictor's wrong predictions come from? (a measurement tool, issue 11)"};
  crowdsight::diag::ScenarioOptions opt;
  crowdsight::diag::add_scenario_options(app, opt, "scenario YAML", "number of seeds");
  const auto loaded = crowdsight::diag::start(app, argc, argv, opt);
  if (const int* rc = std::get_if<int>(&loaded)) return *rc;
  const ce::Experiment& ex = std::get<ce::Experiment>(loaded);
  const ce::EvalDef& edef = ex.eval;
  Tally first, frame;
  for (int k = 0; k < opt.seeds; ++k) {
    const std::uint64_t seed = opt.seed(k);
    cs::Episode episode(ex.scenario, seed);
    const auto& obstacles = episode.world().obstacles();
    cp::Predictor predictor(ex.predictor);
    std::unordered_map<int, std::deque<Reaction>> history;  // per person, reactions in the last window
    std::unordered_map<std::uint64_t, Born> born;
    cs::Frame f;
    while (episode.next(f)) {
      // Ground truth: what each person is swerving from at this frame.
      for (const auto& p : f.people) {
        if (!p.reacting) continue;
        Reaction r;
        r.time = f.time;
        if (p.reacting_to_person >= 0) {
          const auto& q = f.people[static_cast<std::size_t>(p.reacting_to_person)];
          const bool tracked = f.person_visible[static_cast<std::size_t>(q.id)];
          r.cause = q.stationary ? (tracked ? PersonTrackedStanding : PersonHiddenStanding)
                                 : (tracked ? PersonTrackedWalking : PersonHiddenWalking);
          r.person = q.id;
          r.person_pos = q.position;
        } else if (p.reacting_to_obstacle >= 0) {
          const auto& o = obstacles[static_cast<std::size_t>(p.reacting_to_obstacle)];
          r.cause = o.boundary
                        ? Wall
                        : (f.obstacle_seen[static_cast<std::size_t>(o.id)] ? ObstacleSeen : ObstacleHidden);
        } else {
          r.cause = Robot;
        }
        auto& h = history[p.id];
        h.push_back(r);
        while (!h.empty() && h.front().time < f.time - ex.predictor.window_s - 1e-9) h.pop_front();
      }
      const auto& preds = predictor.update(f.time, f.robot, f.tracks, f.lidar.scan);
      for (const auto& pr : preds) {
        const ce::Score s = ce::score_prediction(f, obstacles, pr, edef);
        const bool is_first = born.find(pr.id) == born.end();
        if (is_first) {
          Born b;
          b.birth_time = f.time;
          const double w =
              pr.supporting_tracks.empty() ? 0.0 : 1.0 / static_cast<double>(pr.supporting_tracks.size());
          for (int id : pr.supporting_tracks) {
            auto it = history.find(id);
            Cause c = None;
            if (it != history.end()) {
              while (!it->second.empty() && it->second.front().time < f.time - ex.predictor.window_s - 1e-9)
                it->second.pop_front();
              if (!it->second.empty()) {
                const Reaction& r = it->second.back();
                c = r.cause;
                if (r.time < f.time - 1e-9) b.ended = true;
                if (r.person >= 0) b.cause_people.push_back({r.person, r.person_pos});
              }
            }
            b.w[c] += w;
          }
          b.in_range_at_birth = s.band < ce::band_count(edef);
          b.correct_at_birth = s.cls_location != ce::PredClass::Incorrect;
          born.emplace(pr.id, std::move(b));
        }
        if (s.band >= ce::band_count(edef) || s.cls_location == ce::PredClass::Self) continue;
        const Born& b = born.at(pr.id);
        const bool bad = s.cls_location == ce::PredClass::Incorrect;
        if (is_first && bad && s.band == 2 && std::getenv("DIAG_EXAMPLES") && k < 6) {
          std::printf("EX seed %d t %.1f %s mean (%.2f,%.2f) |mean| %.2f sup", k, f.time,
                      pr.kind == cp::EstimateKind::Front ? "front" : "side", pr.mean.x(), pr.mean.y(),
                      pr.mean.norm());
          for (int id : pr.supporting_tracks) {
            const auto& q = f.people[static_cast<std::size_t>(id)];
            std::printf(" p%d pos (%.2f,%.2f) v (%.2f,%.2f) react %d/%d/%d", id, q.position.x(),
                        q.position.y(), q.velocity.x(), q.velocity.y(), q.reacting, q.reacting_to_person,
                        q.reacting_to_obstacle);
          }
          std::printf(" frames %d fused %d err %.2f\n", pr.support_frames, pr.fused_count, s.error);
        }
        for (Tally* t : {is_first ? &first : nullptr, &frame}) {
          if (t == nullptr) continue;
          t->total.add(bad);
          if (s.band < 6) t->band[s.band].add(bad);
          for (int c = 0; c < kCauses; ++c)
            if (b.w[c] > 0) t->by_cause[c].add(bad, b.w[c]);
          (b.ended ? t->ended : t->not_ended).add(bad);
          {
            int best = None;
            for (int c = 0; c < kCauses; ++c)
              if (b.w[c] > b.w[best] + 1e-12) best = c;
            add_row(*t,
                    std::string("band ") + ce::band_label(s.band, edef) + " cause " + kCauseNames[best] +
                        (pr.supporting_tracks.size() > 1 ? ", >1 supporters" : ", 1 supporter"),
                    bad);
          }
          add_row(*t, std::string("kind ") + (pr.kind == cp::EstimateKind::Front ? "front" : "side"), bad);
          if (t == &frame) {
            const double age = f.time - b.birth_time;
            const double since = f.time - pr.last_support;
            add_row(*t,
                    age < 0.5   ? "age since output < 0.5 s"
                    : age < 1.5 ? "age since output 0.5-1.5 s"
                                : "age since output >= 1.5 s",
                    bad);
            add_row(*t,
                    since < 0.5   ? "since last support < 0.5 s"
                    : since < 1.5 ? "since last support 0.5-1.5 s"
                                  : "since last support >= 1.5 s",
                    bad);
            add_row(*t, b.correct_at_birth ? "was correct at first output" : "was incorrect at first output",
                    bad);
          }
          // Predictions near a cause person's position at the reaction (the cause moved on?).
          bool near_then = false, near_now = false;
          for (const auto& [id, pos] : b.cause_people) {
            if ((pr.mean - pos).norm() <= 0.6) near_then = true;
            if ((pr.mean - f.people[static_cast<std::size_t>(id)].position).norm() <= 0.6) near_now = true;
          }
          if (!b.cause_people.empty())
            add_row(*t,
                    std::string("cause person: mean within 0.6 m of them at the reaction ") +
                        (near_then ? "yes" : "no") + ", now " + (near_now ? "yes" : "no"),
                    bad);
          // How far the mean is from its nearest supporter the robot tracks now (what a predictor knows).
          {
            double dmin = 1e300;
            for (int id : pr.supporting_tracks)
              if (f.person_visible[static_cast<std::size_t>(id)])
                dmin = std::min(dmin, (pr.mean - f.people[static_cast<std::size_t>(id)].position).norm());
            add_row(*t,
                    dmin > 1e299 ? "nearest tracked supporter: none tracked"
                    : dmin < 0.6 ? "nearest tracked supporter < 0.6 m"
                    : dmin < 0.8 ? "nearest tracked supporter 0.6-0.8 m"
                    : dmin < 1.0 ? "nearest tracked supporter 0.8-1.0 m"
                    : dmin < 1.5 ? "nearest tracked supporter 1.0-1.5 m"
                                 : "nearest tracked supporter >= 1.5 m",
                    bad);
          }
          // Nearest entity of the prediction (what the truth offers there).
          std::string ent = "nearest: none";
          if (s.entity.kind == ce::EntityKind::Obstacle) {
            ent = f.obstacle_seen[static_cast<std::size_t>(s.entity.id)] ? "nearest: obstacle seen"
                                                                         : "nearest: obstacle hidden";
          } else if (s.entity.kind == ce::EntityKind::Person) {
            const auto& q = f.people[static_cast<std::size_t>(s.entity.id)];
            ent = std::string("nearest: person ") + (q.stationary ? "standing " : "walking ") +
                  (f.person_visible[static_cast<std::size_t>(q.id)] ? "tracked" : "hidden");
            if (std::find(pr.supporting_tracks.begin(), pr.supporting_tracks.end(), q.id) !=
                pr.supporting_tracks.end())
              ent += " (a supporter)";
          }
          add_row(*t, ent, bad);
          // What hides the mean from the LiDAR (the ray through it, ground truth of its first hit).
          {
            const auto& sc = f.lidar.scan;
            const cs::Vec2 rel = pr.mean - cs::Vec2(f.robot.x, f.robot.y);
            const double d = rel.norm();
            const int n = static_cast<int>(sc.ranges.size());
            int ray = static_cast<int>(std::lround(
                (std::atan2(rel.y(), rel.x()) - f.robot.yaw - sc.angle_min) / sc.angle_increment));
            ray = ((ray % n) + n) % n;
            std::string occ;
            if (!(d > sc.ranges[static_cast<std::size_t>(ray)])) {
              occ = "occluder: none (mean visible)";
            } else {
              const auto& h = f.lidar.hits[static_cast<std::size_t>(ray)];
              if (h.kind == cs::HitKind::Person) {
                const bool sup = std::find(pr.supporting_tracks.begin(), pr.supporting_tracks.end(), h.id) !=
                                 pr.supporting_tracks.end();
                occ = sup ? "occluder: a supporter"
                          : (f.people[static_cast<std::size_t>(h.id)].stationary
                                 ? "occluder: other person standing"
                                 : "occluder: other person walking");
              } else if (h.kind == cs::HitKind::Obstacle) {
                occ = "occluder: obstacle";
              } else {
                occ = "occluder: none (beyond range)";
              }
            }
            add_row(*t, occ, bad);
            add_row(*t,
                    std::string(pr.supporting_tracks.size() > 1 ? ">1 supporters, " : "1 supporter, ") + occ,
                    bad);
            if (s.entity.kind == ce::EntityKind::Person &&
                std::find(pr.supporting_tracks.begin(), pr.supporting_tracks.end(), s.entity.id) !=
                    pr.supporting_tracks.end()) {
              add_row(*t, "nearest is a supporter, " + occ, bad);
              const auto& q = f.people[static_cast<std::size_t>(s.entity.id)];
              const cs::Vec2 r = pr.mean - q.position;
              const double vn = q.velocity.norm();
              std::string where = "still";
              if (vn > 0.05) {
                const double along = r.dot(q.velocity) / vn;
                const double across = (q.velocity.x() * r.y() - q.velocity.y() * r.x()) / vn;
                where = std::fabs(along) > std::fabs(across) ? (along > 0 ? "ahead" : "behind") : "beside";
              }
              add_row(*t,
                      std::string("nearest is a supporter: ") +
                          (pr.kind == cp::EstimateKind::Front ? "front " : "side ") + where +
                          (pr.supporting_tracks.size() > 1 ? ", >1 supporters" : ", 1 supporter") + ", " +
                          occ,
                      bad);
            }
          }
          if (bad) {
            const char* e = s.error < 0.6 ? "0.4-0.6" : s.error < 1.0 ? "0.6-1.0" : "≥1.0";
            add_row(*t, std::string("incorrect with error ") + e + " m", bad);
          }
          add_row(*t,
                  std::string("band ") + ce::band_label(s.band, edef) +
                      (pr.kind == cp::EstimateKind::Front ? " front" : " side"),
                  bad);
        }
      }
    }
  }
  std::printf("# %s, %s\n\n", opt.path.c_str(), opt.seed_range().c_str());
  print("first confirmation (paper table)", first);
  print("every frame", frame);
  return 0;
}
