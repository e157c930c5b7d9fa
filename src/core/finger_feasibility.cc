#include "iglic/core/finger_feasibility.h"

#include <Eigen/LU>
#include <algorithm>
#include <cassert>
#include <functional>

#include "iglic/core/angles.h"
#include "iglic/core/tolerance.h"
#include "iglic/core/wrench.h"

namespace iglic {
namespace {

using Columns = Eigen::Matrix<double, 3, Eigen::Dynamic>;

// Calls `visit` with every set of `size` column indices out of `count`, in lexicographic
// order.
void for_each_column_set(std::size_t count, std::size_t size,
                         const std::function<void(const std::vector<Eigen::Index>&)>& visit) {
  if (size > count) return;
  std::vector<Eigen::Index> set(size);
  for (std::size_t i = 0; i < size; ++i) set[i] = static_cast<Eigen::Index>(i);
  const auto last = static_cast<Eigen::Index>(count);
  while (true) {
    visit(set);
    std::size_t i = size;
    while (i > 0 && set[i - 1] == last - static_cast<Eigen::Index>(size - i + 1)) --i;
    if (i == 0) return;
    ++set[i - 1];
    for (std::size_t j = i; j < size; ++j) set[j] = set[j - 1] + 1;
  }
}

Eigen::Index rank_of(const Eigen::MatrixXd& columns) {
  Eigen::FullPivLU<Eigen::MatrixXd> lu(columns);
  lu.setThreshold(kBoundaryTolerance);
  return lu.rank();
}

// A force counts as zero within kBoundaryTolerance of the solution's size, at least mg
// (the weight, the right-hand side's size).
double zero_band(const Eigen::VectorXd& forces) {
  return kBoundaryTolerance * std::max(1.0, forces.cwiseAbs().maxCoeff());
}

// The vertices of {x >= 0 : A x = b}: on each independent set of rank(A) columns, the
// solution, where it holds A x = b and is >= 0 within the zero band (entries within the
// band then set to zero).
std::vector<Eigen::VectorXd> feasible_vertices(const Columns& a, const Eigen::Vector3d& b) {
  std::vector<Eigen::VectorXd> vertices;
  const Eigen::Index rank = rank_of(a);
  for_each_column_set(static_cast<std::size_t>(a.cols()), static_cast<std::size_t>(rank),
                      [&](const std::vector<Eigen::Index>& set) {
    const Eigen::MatrixXd basis = a(Eigen::all, set);
    Eigen::FullPivLU<Eigen::MatrixXd> lu(basis);
    lu.setThreshold(kBoundaryTolerance);
    if (lu.rank() < rank) return;
    const Eigen::VectorXd part = lu.solve(b);
    const double terms = (basis.cwiseAbs() * part.cwiseAbs()).maxCoeff() + b.cwiseAbs().maxCoeff();
    if ((basis * part - b).cwiseAbs().maxCoeff() > kBoundaryTolerance * terms) return;
    if (part.minCoeff() < -zero_band(part)) return;
    Eigen::VectorXd x = Eigen::VectorXd::Zero(a.cols());
    // A force within the zero band is zero: a degenerate vertex's basic entry comes out
    // of the solve as 4e-16 rather than 0, which a reader of the witness would take for a
    // push.
    const double band = zero_band(part);
    x(set) = part.unaryExpr([band](double force) { return force <= band ? 0.0 : force; });
    vertices.push_back(std::move(x));
  });
  return vertices;
}

// The extreme rays of {d >= 0 : A d = 0}: a set of columns with a one-dimensional null
// space spanned by a vector with every entry of one sign, each normalised to unit length.
std::vector<Eigen::VectorXd> extreme_rays(const Columns& a) {
  std::vector<Eigen::VectorXd> rays;
  const auto count = static_cast<std::size_t>(a.cols());
  const auto largest = static_cast<std::size_t>(rank_of(a)) + 1;
  for (std::size_t size = 2; size <= largest; ++size) {
    for_each_column_set(count, size, [&](const std::vector<Eigen::Index>& set) {
      const Eigen::MatrixXd null = null_space_basis(a(Eigen::all, set));
      if (null.cols() != 1) return;
      Eigen::VectorXd direction = null.col(0);
      if (direction.sum() < 0.0) direction = -direction;
      if (direction.minCoeff() <= kBoundaryTolerance * direction.cwiseAbs().maxCoeff()) return;
      Eigen::VectorXd d = Eigen::VectorXd::Zero(a.cols());
      d(set) = direction;
      rays.push_back(std::move(d));
    });
  }
  return rays;
}

// The vertex with the least total force on the first `fingers` entries, among those that
// `accept`; the first such in enumeration order where several tie.
const Eigen::VectorXd* least_finger_force(const std::vector<Eigen::VectorXd>& vertices,
                                          Eigen::Index fingers,
                                          const std::function<bool(const Eigen::VectorXd&)>& accept) {
  const Eigen::VectorXd* best = nullptr;
  for (const Eigen::VectorXd& x : vertices) {
    if (!accept(x)) continue;
    if (!best || x.head(fingers).sum() < best->head(fingers).sum()) best = &x;
  }
  return best;
}

// A solution of {x >= 0 : A x = b} whose entry `positive` is > 0: a vertex, or a vertex
// plus a ray that raises that entry to mg (1) where no vertex has it positive.
std::optional<Eigen::VectorXd> with_positive_entry(const Columns& a, const Eigen::Vector3d& b,
                                                   Eigen::Index positive, Eigen::Index fingers) {
  const std::vector<Eigen::VectorXd> vertices = feasible_vertices(a, b);
  if (vertices.empty()) return std::nullopt;
  const auto is_positive = [positive](const Eigen::VectorXd& x) {
    return x(positive) > zero_band(x);
  };
  if (const auto* vertex = least_finger_force(vertices, fingers, is_positive)) return *vertex;
  for (const Eigen::VectorXd& ray : extreme_rays(a)) {
    if (!is_positive(ray)) continue;
    const auto* start = least_finger_force(vertices, fingers, [](const auto&) { return true; });
    return Eigen::VectorXd(*start + ray / ray(positive));
  }
  return std::nullopt;
}

ForceWitness witness_of(const Eigen::VectorXd& x, Eigen::Index fingers, double contact_3,
                        double contact_4) {
  ForceWitness witness;
  witness.finger_forces.assign(x.data(), x.data() + fingers);
  witness.contact_3 = contact_3;
  witness.contact_4 = contact_4;
  return witness;
}

}  // namespace

FingerFeasibility finger_feasibility(const PlacedObject& object) {
  // Moments about contact 4, in units of the object's size so that W's rows have like sizes.
  const double size = bounding_size(object.polygon);
  const PlanarPoint o = object.contact_4;
  std::vector<PlanarContact> contacts;
  for (const PlacedFinger& finger : object.fingers) {
    contacts.push_back({finger.normal_angle, moment_arm(finger.point, finger.normal_angle, o) / size});
  }
  const auto fingers = static_cast<Eigen::Index>(object.fingers.size());
  const Columns w = wrench_matrix(contacts);
  const Eigen::Vector3d support_3{0.0, 1.0, moment_arm(object.contact_3, kHalfPi, o) / size};
  const Eigen::Vector3d support_4{0.0, 1.0, 0.0};
  // Eq. (1): W c = -w.
  const Eigen::Vector3d b =
      -gravity_wrench(moment_arm(object.centre_of_gravity, -kHalfPi, o) / size);

  FingerFeasibility result;
  Columns with_support(3, fingers + 1);
  with_support << w, support_4;
  if (const auto x = with_positive_entry(with_support, b, fingers, fingers)) {
    result.can_break3 = witness_of(*x, fingers, 0.0, (*x)(fingers));
  }
  with_support << w, support_3;
  if (const auto x = with_positive_entry(with_support, b, fingers, fingers)) {
    result.can_break4 = witness_of(*x, fingers, (*x)(fingers), 0.0);
  }
  const std::vector<Eigen::VectorXd> held = feasible_vertices(w, b);
  if (const auto* x = least_finger_force(held, fingers, [](const auto&) { return true; })) {
    result.can_lift_clear = witness_of(*x, fingers, 0.0, 0.0);
  }
  return result;
}

PaperRule paper_rule(const PlacedObject& object) {
  PaperRule rule;
  for (std::size_t i = 0; i < object.fingers.size(); ++i) {
    for (std::size_t j = i + 1; j < object.fingers.size(); ++j) {
      FingerPair pair{i, j, analyze_two_fingers(object, i, j)};
      const Outcome outcome = outcome_of(pair.analysis);
      rule.breaks3 = rule.breaks3 || outcome == Outcome::break3;
      rule.breaks4 = rule.breaks4 || outcome == Outcome::break4;
      rule.lifts_clear = rule.lifts_clear || outcome == Outcome::break34;
      rule.pairs.push_back(std::move(pair));
    }
  }
  // Section III: a pair in B3 and another in B4 break both support contacts together.
  rule.lifts_clear = rule.lifts_clear || (rule.breaks3 && rule.breaks4);
  return rule;
}

MultiFingerAnalysis analyze_fingers(const PlacedObject& object) {
  MultiFingerAnalysis analysis{finger_feasibility(object), paper_rule(object)};
  analysis.rule_agrees_on_break3 = analysis.rule.breaks3 == analysis.exact.can_break3.has_value();
  analysis.rule_agrees_on_break4 = analysis.rule.breaks4 == analysis.exact.can_break4.has_value();
  analysis.rule_agrees_on_lift_clear =
      analysis.rule.lifts_clear == analysis.exact.can_lift_clear.has_value();
  return analysis;
}

}  // namespace iglic
