#pragma once
/// @file
/// Deriving a sole from a foot's shapes when the model file names none: the lowest box of the
/// foot link (in the link frame at the zero configuration) gives the contact rectangle.

#include <optional>
#include <span>
#include <string>

#include "zmpkit/model/robot_model.h"

namespace zmpkit {

/// The sole from the box among `shapes` whose bottom face is lowest along the link's -z. The
/// sole frame's origin is the centre of that bottom face, its axes those of the link frame
/// (z up), and the polygon the face's rectangle. Only boxes whose axes are aligned with the link
/// frame's (up to sign) qualify. nullopt when no box qualifies.
std::optional<Sole> SoleFromLowestBox(int link, std::span<const VisualShape> shapes,
                                      const std::string& sole_name);

/// Sorts a polygon's vertices counter-clockwise about their centroid (seen from +z).
void SortCounterClockwise(std::vector<Eigen::Vector2d>& polygon);

}  // namespace zmpkit
