#include "iglic/core/grasp_plan.h"

#include <algorithm>
#include <atomic>
#include <cassert>
#include <chrono>
#include <functional>
#include <cmath>
#include <limits>
#include <thread>

#include "iglic/core/arc_margin.h"
#include "iglic/core/contact_warnings.h"
#include "iglic/core/tolerance.h"
#include "iglic/core/two_finger_grasp.h"

namespace iglic {
namespace {

PlacedFinger finger_at(const SweepPosition& position) {
  PlacedFinger finger;
  finger.point = position.where.point;
  finger.normal_angle = position.where.normal_angle;
  finger.edge = position.where.edge;
  finger.at = position.where.at;
  return finger;
}

// A combination with the wanted outcome, and what ranks it.
struct Candidate {
  double score{};
  bool warned{};
  std::array<std::uint32_t, 3> positions{};
};

// Best first: for margins the warned after the unwarned, then the larger margin (three
// fingers: the larger least finger force); for forces the smaller c2* (three fingers: the
// smaller total finger force); ties by position,
// so that the order is the same however the work was split.
bool ranks_before(const Candidate& a, const Candidate& b, PlanRanking rank) {
  if (rank == PlanRanking::margin && a.warned != b.warned) return !a.warned;
  if (a.score != b.score) {
    const bool larger_first = rank == PlanRanking::margin;
    return larger_first ? a.score > b.score : a.score < b.score;
  }
  return a.positions < b.positions;
}

// Runs work(row) for every row in [0, rows) on `threads` threads, reporting progress from
// the calling thread by rows done (weighted by `weight(row)`).
template <class Work, class Weight>
void run_rows(std::size_t rows, std::size_t threads, const Work& work, const Weight& weight,
              void (*progress)(double, void*), void* progress_context) {
  std::atomic<std::size_t> next{0};
  std::atomic<double> done{0.0};
  double total = 0.0;
  for (std::size_t row = 0; row < rows; ++row) total += weight(row);
  const auto worker = [&](std::size_t thread) {
    while (true) {
      const std::size_t row = next.fetch_add(1);
      if (row >= rows) return;
      work(thread, row);
      done.fetch_add(weight(row));
    }
  };
  std::vector<std::thread> pool;
  for (std::size_t t = 1; t < threads; ++t) pool.emplace_back(worker, t);
  if (progress == nullptr || threads == 1) {
    if (progress != nullptr) {
      // One thread: report between rows.
      for (std::size_t row = next.fetch_add(1); row < rows; row = next.fetch_add(1)) {
        work(0, row);
        done.fetch_add(weight(row));
        progress(total > 0 ? done.load() / total : 1.0, progress_context);
      }
    } else {
      worker(0);
    }
  } else {
    // The calling thread reports while the others work.
    std::thread reporter_work(worker, 0);
    while (next.load() < rows) {
      progress(total > 0 ? done.load() / total : 1.0, progress_context);
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    reporter_work.join();
  }
  for (std::thread& thread : pool) thread.join();
  if (progress != nullptr) progress(1.0, progress_context);
}

// The outcomes in the order in which they serve as "best available" for the boundary's
// colours: what lifts first, then what does not.
constexpr std::array kPreference{Outcome::break3, Outcome::break4, Outcome::break34,
                                 Outcome::break3or4, Outcome::jam, Outcome::slide};

// The object with these fingers, as analyze would read it from {edge, at}.
ObjectDescription with_fingers(const ObjectDescription& description,
                               const std::vector<SweepPosition>& positions,
                               const std::vector<std::size_t>& chosen) {
  ObjectDescription object = description;
  object.fingers.clear();
  for (const std::size_t index : chosen) {
    const BoundaryLocation& where = positions[index].where;
    object.fingers.push_back({EdgePosition{where.edge, where.at}, "", std::nullopt});
  }
  return object;
}

// The forces of three fingers holding the object alone (c3 = c4 = 0): the three
// equations of (1) about G, where the weight has no moment, fix them. Their least and
// their sum; empty where W is singular or some force is not positive.
struct LiftingForces {
  double least{};
  double total{};
};

std::optional<LiftingForces> lifting_forces(const std::array<FingerContact, 3>& fingers,
                                          PlanarPoint cg) {
  // Columns (n_x, n_y, (p - G) x n); right-hand side the weight's reaction (0, 1, 0).
  double w[3][3];
  double scale = 0.0;
  for (std::size_t k = 0; k < 3; ++k) {
    const double nx = std::cos(fingers[k].normal_angle);
    const double ny = std::sin(fingers[k].normal_angle);
    w[0][k] = nx;
    w[1][k] = ny;
    w[2][k] = (fingers[k].point.x - cg.x) * ny - (fingers[k].point.y - cg.y) * nx;
    scale = std::max(scale, std::abs(w[2][k]));
  }
  const auto det3 = [](const double m[3][3]) {
    return m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) -
           m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
           m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
  };
  const double det = det3(w);
  if (std::abs(det) <= kBoundaryTolerance * std::max(1.0, scale)) return std::nullopt;
  LiftingForces forces{std::numeric_limits<double>::infinity(), 0.0};
  for (std::size_t k = 0; k < 3; ++k) {
    double m[3][3];
    for (std::size_t r = 0; r < 3; ++r) {
      for (std::size_t c = 0; c < 3; ++c) m[r][c] = c == k ? (r == 1 ? 1.0 : 0.0) : w[r][c];
    }
    const double force = det3(m) / det;
    forces.least = std::min(forces.least, force);
    forces.total += force;
  }
  if (!(forces.least > kBoundaryTolerance)) return std::nullopt;
  return forces;
}

// The distance from each cell of the map to the nearest cell of its row with another
// outcome, along the reachable boundary, or to the end of its stretch (beyond which the
// finger would reach the support): nearest[r * n + c] for the finger at position c with
// the other at r. The diagonal, both fingers at one point, is passed over. A finger at c
// that slides that far meets a different outcome there, so the distance bounds its
// margin_arc from above: the map prunes the exact search.
std::vector<double> nearest_change_in_rows(const LiftabilityMap& map,
                                           const std::vector<double>& stretch_start,
                                           const std::vector<double>& stretch_end) {
  const std::size_t n = map.size();
  const std::vector<SweepPosition>& p = map.positions;
  std::vector<double> nearest(n * n, std::numeric_limits<double>::infinity());
  for (std::size_t r = 0; r < n; ++r) {
    const Outcome* row = &map.outcomes[r * n];
    double* out = &nearest[r * n];
    // Ahead: from the last cell back, each cell's nearest change is the next cell where
    // that differs from it, else the next cell's own nearest change ahead.
    std::optional<std::size_t> next;
    double change_ahead = 0.0;
    for (std::size_t c = n; c-- > 0;) {
      if (c == r) continue;
      if (next && p[*next].stretch != p[c].stretch) next.reset();
      if (!next) {
        change_ahead = stretch_end[p[c].stretch];
      } else if (row[*next] != row[c]) {
        change_ahead = p[*next].along;
      }
      out[c] = change_ahead - p[c].along;
      next = c;
    }
    // Behind: the same from the first cell on.
    std::optional<std::size_t> previous;
    double change_behind = 0.0;
    for (std::size_t c = 0; c < n; ++c) {
      if (c == r) continue;
      if (previous && p[*previous].stretch != p[c].stretch) previous.reset();
      if (!previous) {
        change_behind = stretch_start[p[c].stretch];
      } else if (row[*previous] != row[c]) {
        change_behind = p[*previous].along;
      }
      out[c] = std::min(out[c], p[c].along - change_behind);
      previous = c;
    }
  }
  return nearest;
}

// Ranks the candidates by margin_arc, computing it exactly only where it may rank among
// the first `keep`: in the order of the map's bound from above (nearest_change_in_rows),
// each candidate's exact margin, until the bound of the next falls below the keep-th
// margin found. Unwarned candidates rank before warned ones whatever their margins, so
// each group is searched in turn. Leaves the first `keep` in order, with their margins.
void rank_by_margin(const LiftabilityMap& map, const BoundaryPath& path,
                    const SupportedWeight& support, const std::vector<PlacedFinger>& fingers,
                    std::size_t keep, std::vector<Candidate>& candidates) {
  const std::size_t n = map.size();
  std::vector<double> stretch_start;
  std::vector<double> stretch_end;
  double along = 0.0;
  for (const ReachableStretch& stretch : path.reachable()) {
    stretch_start.push_back(along);
    along += stretch.end - stretch.start;
    stretch_end.push_back(along);
  }
  const std::vector<double> nearest = nearest_change_in_rows(map, stretch_start, stretch_end);
  struct Bounded {
    double bound;
    std::size_t index;
  };
  std::vector<Bounded> order;
  order.reserve(candidates.size());
  for (std::size_t k = 0; k < candidates.size(); ++k) {
    const std::size_t i = candidates[k].positions[0];
    const std::size_t j = candidates[k].positions[1];
    // The finger at i slides along row j, the finger at j along row i. A little slack for
    // the rounding of arc lengths, so that the bound never falls below the exact margin.
    const double bound = std::min(nearest[j * n + i], nearest[i * n + j]);
    order.push_back({bound * (1 + 1e-9) + 1e-12 * path.perimeter(), k});
  }
  std::sort(order.begin(), order.end(), [&](const Bounded& a, const Bounded& b) {
    if (candidates[a.index].warned != candidates[b.index].warned) return !candidates[a.index].warned;
    if (a.bound != b.bound) return a.bound > b.bound;
    return candidates[a.index].positions < candidates[b.index].positions;
  });
  std::vector<Candidate> ranked;
  for (const bool warned : {false, true}) {
    // The margins found in this group, the smallest of the best `wanted` on top.
    const std::size_t wanted = keep - std::min(keep, ranked.size());
    std::vector<Candidate> group;
    std::vector<double> best;  // a min-heap of the largest `wanted` margins
    for (const Bounded& entry : order) {
      Candidate& candidate = candidates[entry.index];
      if (candidate.warned != warned) continue;
      if (wanted == 0) break;
      if (best.size() == wanted && entry.bound < best.front()) break;
      const std::size_t i = candidate.positions[0];
      const std::size_t j = candidate.positions[1];
      const std::optional<ArcMargin> margin =
          arc_margin(path, support, {&fingers[i], &fingers[j]}, map.at(i, j));
      candidate.score = margin ? margin->distance : 0.0;
      group.push_back(candidate);
      best.push_back(candidate.score);
      std::push_heap(best.begin(), best.end(), std::greater<>());
      if (best.size() > wanted) {
        std::pop_heap(best.begin(), best.end(), std::greater<>());
        best.pop_back();
      }
    }
    std::sort(group.begin(), group.end(), [](const Candidate& a, const Candidate& b) {
      return ranks_before(a, b, PlanRanking::margin);
    });
    for (std::size_t k = 0; k < group.size() && ranked.size() < keep; ++k) ranked.push_back(group[k]);
  }
  candidates = std::move(ranked);
}

}  // namespace

bool is_wanted(Outcome outcome, WantedOutcome want) {
  switch (want) {
    case WantedOutcome::break3: return outcome == Outcome::break3;
    case WantedOutcome::break4: return outcome == Outcome::break4;
    case WantedOutcome::lift: return lifts(outcome);
    case WantedOutcome::lift_clear: return outcome == Outcome::break34;
  }
  return false;
}

std::vector<SweepPosition> sweep_positions(const PlacedObject& object, const BoundaryPath& path,
                                           std::size_t resolution, double near_vertex_fraction) {
  double total = 0.0;
  for (const ReachableStretch& stretch : path.reachable()) total += stretch.end - stretch.start;
  std::vector<SweepPosition> positions;
  positions.reserve(resolution);
  std::size_t stretch = 0;
  double before = 0.0;  // arc length of the stretches before `stretch`
  for (std::size_t k = 0; k < resolution; ++k) {
    const double along = (static_cast<double>(k) + 0.5) * total / static_cast<double>(resolution);
    while (stretch + 1 < path.reachable().size() &&
           along >= before + (path.reachable()[stretch].end - path.reachable()[stretch].start)) {
      before += path.reachable()[stretch].end - path.reachable()[stretch].start;
      ++stretch;
    }
    const double s = path.reachable()[stretch].start + (along - before);
    BoundaryLocation where = path.locate(s);
    // Off the vertices, where the boundary has no normal: at least twice the reach in.
    const double length = path.edge_length(where.edge);
    const double inset = std::min(0.25, 2.0 * object.reach / length);
    if (where.at < inset || where.at > 1.0 - inset) {
      where = path.locate_on_edge(where.edge, std::clamp(where.at, inset, 1.0 - inset));
    }
    const double arc = path.arc_length(where.edge, where.at);
    double offset = arc - path.reachable()[stretch].start;
    if (offset < 0.0) offset += path.perimeter();
    positions.push_back({arc, before + offset, stretch, where, false, false});
  }
  // The warnings analyze would give a finger at each position, in one pass.
  PlacedObject probe = object;
  probe.fingers.clear();
  for (const SweepPosition& position : positions) probe.fingers.push_back(finger_at(position));
  for (const ContactWarning& warning : contact_warnings(probe, near_vertex_fraction)) {
    if (const auto* concavity = std::get_if<ContactInConcavity>(&warning)) {
      positions[concavity->finger].in_concavity = true;
    } else {
      positions[std::get<ContactNearVertex>(warning).finger].near_vertex = true;
    }
  }
  return positions;
}

GraspPlan plan_grasps(const ObjectDescription& description, const PlanRequest& request,
                      std::size_t threads, void (*progress)(double, void*),
                      void* progress_context) {
  assert(request.fingers == 2 || (request.fingers == 3 && request.want == WantedOutcome::lift_clear));
  threads = std::max<std::size_t>(1, threads);
  const PlacedObject object =
      std::get<PlacedObject>(place_object(description, FingerPlacement::ignore));
  const BoundaryPath path(object);
  GraspPlan plan;
  plan.positions = sweep_positions(object, path, request.resolution, request.near_vertex_fraction);
  const std::vector<SweepPosition>& positions = plan.positions;
  const std::size_t n = positions.size();
  const SupportedWeight support{object.contact_3, object.contact_4, object.centre_of_gravity};
  std::vector<FingerContact> contacts;
  std::vector<PlacedFinger> fingers;
  for (const SweepPosition& position : positions) {
    contacts.push_back({position.where.point, position.where.normal_angle});
    fingers.push_back(finger_at(position));
  }
  const auto warned = [&](std::size_t i) {
    return positions[i].in_concavity || positions[i].near_vertex;
  };
  std::vector<std::vector<Candidate>> found(threads);

  if (request.fingers == 2) {
    LiftabilityMap map;
    map.positions = positions;
    map.outcomes.assign(n * n, Outcome::slide);
    // Row j holds the pairs (i, j), i < j, and writes both halves of the symmetric map.
    run_rows(
        n, threads,
        [&](std::size_t thread, std::size_t j) {
          for (std::size_t i = 0; i < j; ++i) {
            const std::optional<ChartLabelling> labelling =
                label_for_chart({contacts[i], contacts[j]}, support);
            Outcome outcome = Outcome::slide;
            LiftabilityResult result;
            if (labelling) {
              result = classify(labelling->configuration);
              outcome = result.outcome;
            }
            map.outcomes[j * n + i] = outcome;
            map.outcomes[i * n + j] = outcome;
            if (!is_wanted(outcome, request.want)) continue;
            Candidate candidate;
            candidate.warned = warned(i) || warned(j);
            candidate.positions = {static_cast<std::uint32_t>(i), static_cast<std::uint32_t>(j), 0};
            // Margins are found after the sweep, for the pairs that may rank (below).
            if (request.rank == PlanRanking::force) {
              candidate.score = result.c2_star.value_or(std::numeric_limits<double>::infinity());
            }
            found[thread].push_back(candidate);
          }
        },
        [](std::size_t j) { return static_cast<double>(j); }, progress, progress_context);
    plan.combinations = n * (n - 1) / 2;
    // The best outcome through each position, for the boundary's colours.
    map.best_from.assign(n, Outcome::slide);
    for (std::size_t i = 0; i < n; ++i) {
      PerOutcome<bool> present{};
      for (std::size_t j = 0; j < n; ++j) {
        if (j != i) present[outcome_index(map.at(i, j))] = true;
      }
      std::optional<Outcome> best;
      for (const Outcome outcome : kPreference) {
        if (present[outcome_index(outcome)] && is_wanted(outcome, request.want)) {
          best = outcome;
          break;
        }
      }
      if (!best) {
        for (const Outcome outcome : kPreference) {
          if (present[outcome_index(outcome)]) {
            best = outcome;
            break;
          }
        }
      }
      map.best_from[i] = best.value_or(Outcome::slide);
    }
    plan.map = std::move(map);
  } else {
    // Triples i < j < k, row k holding those with k the largest.
    run_rows(
        n, threads,
        [&](std::size_t thread, std::size_t k) {
          for (std::size_t j = 0; j < k; ++j) {
            for (std::size_t i = 0; i < j; ++i) {
              const std::optional<LiftingForces> forces = lifting_forces(
                  {contacts[i], contacts[j], contacts[k]}, support.centre_of_gravity);
              if (!forces) continue;
              Candidate candidate;
              candidate.score = request.rank == PlanRanking::force ? forces->total : forces->least;
              candidate.warned = warned(i) || warned(j) || warned(k);
              candidate.positions = {static_cast<std::uint32_t>(i), static_cast<std::uint32_t>(j),
                                     static_cast<std::uint32_t>(k)};
              found[thread].push_back(candidate);
            }
          }
        },
        [](std::size_t k) { return static_cast<double>(k) * static_cast<double>(k); }, progress,
        progress_context);
    plan.combinations = n < 3 ? 0 : n * (n - 1) * (n - 2) / 6;
  }

  std::vector<Candidate> candidates;
  for (std::vector<Candidate>& part : found) {
    candidates.insert(candidates.end(), part.begin(), part.end());
  }
  plan.candidates = candidates.size();
  if (request.fingers == 2 && request.rank == PlanRanking::margin) {
    rank_by_margin(*plan.map, path, support, fingers, request.top + 16, candidates);
  }
  const auto before = [&](const Candidate& a, const Candidate& b) {
    return ranks_before(a, b, request.rank);
  };
  // The best first; a few more than asked, for any that analyze would not confirm.
  const std::size_t keep = std::min(candidates.size(), request.top + 16);
  std::partial_sort(candidates.begin(), candidates.begin() + static_cast<std::ptrdiff_t>(keep),
                    candidates.end(), before);
  for (std::size_t c = 0; c < keep && plan.best.size() < request.top; ++c) {
    const Candidate& candidate = candidates[c];
    PlannedGrasp grasp;
    grasp.positions.assign(candidate.positions.begin(),
                           candidate.positions.begin() + static_cast<std::ptrdiff_t>(request.fingers));
    grasp.score = candidate.score;
    grasp.warned = candidate.warned;
    auto placed = place_object(with_fingers(description, positions, grasp.positions));
    if (!std::holds_alternative<PlacedObject>(placed)) continue;
    grasp.analysis =
        analyze_object(std::get<PlacedObject>(std::move(placed)), request.near_vertex_fraction);
    // analyze is the judge: a combination it does not confirm is passed over.
    const bool confirmed =
        request.fingers == 2
            ? is_wanted(outcome_of(*grasp.analysis.two_fingers), request.want)
            : grasp.analysis.fingers && grasp.analysis.fingers->exact.can_lift_clear.has_value();
    if (confirmed) plan.best.push_back(std::move(grasp));
  }
  return plan;
}

}  // namespace iglic
