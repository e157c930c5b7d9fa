#pragma once
// Warnings about where fingers touch, as values (the paper's Section III, Figs. 11 and 12).
// A grasp is judged from each contact's normal, and two kinds of contact have a normal
// that a small error in position changes abruptly: a contact in a concavity (where the
// boundary leaves its convex hull, Fig. 12), whose neighbourhood may hold other surfaces
// the finger meets first, and a contact near a vertex, where a small slip puts the finger
// on the next edge with another normal, or its position sensing on the wrong link
// (Fig. 11). Neither stops the analysis; each names the finger.

#include <cstddef>
#include <string>
#include <variant>
#include <vector>

#include "iglic/core/object.h"

namespace iglic {

/// How close to a vertex a contact may lie, as a fraction of its edge's length, before it
/// is worth a warning: a twentieth of the edge.
inline constexpr double kNearVertexFraction = 0.05;

/// A finger in a concavity: its contact lies inside the convex hull of the boundary.
struct ContactInConcavity {
  std::size_t finger{};
  std::string name{};
  double depth{};  ///< How far inside the hull's boundary, length units.
};

/// A finger within a fraction of its edge from a vertex (or at it, with a given normal).
struct ContactNearVertex {
  std::size_t finger{};
  std::string name{};
  std::size_t vertex{};
  double distance{};  ///< From the vertex, length units.
  double fraction{};  ///< The distance over the edge's length.
};

using ContactWarning = std::variant<ContactInConcavity, ContactNearVertex>;

/// The warnings for every finger of `object`, finger by finger, concavity first. A
/// contact is in a concavity when it lies more than the boundary reach inside the convex
/// hull; it is near a vertex when its distance from the nearer end of its edge is at most
/// `near_vertex_fraction` of the edge's length. Precondition: `object` came from
/// place_object.
std::vector<ContactWarning> contact_warnings(const PlacedObject& object,
                                             double near_vertex_fraction = kNearVertexFraction);

/// The warning in one plain sentence.
std::string describe(const ContactWarning& warning);

}  // namespace iglic
