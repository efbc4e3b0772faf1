#pragma once
// Circles fitted to the plane track of a curve (section 3.3, Figure 3.10): the curve map
// draws the circle the estimator's r̄_c stands for beside the one the track itself describes.

#include <optional>
#include <span>

namespace ridescope::road {

struct Circle {
  double east_m = 0.0;
  double north_m = 0.0;
  double radius_m = 0.0;
  double rms_m = 0.0;  // root mean square of the points' distances from the circle
};

// The circle through the points in the least-squares sense of their geometric distance:
// the algebraic (Kåsa) fit as the start, then Gauss–Newton on the distances. nullopt for
// fewer than three points or points on a line.
std::optional<Circle> fitCircle(std::span<const double> east_m, std::span<const double> north_m);

// The centre of the circle of the given radius nearest the points (geometric least
// squares), started from the centre `start`.
std::optional<Circle> fitCircleOfRadius(std::span<const double> east_m, std::span<const double> north_m,
                                        double radius_m, const Circle& start);

}  // namespace ridescope::road
