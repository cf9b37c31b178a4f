// The area of a region's share of space (setup/regions.hpp, owned_area): its shape, inside the
// domain, less what later regions claim. Each particle's first mass is density x its first
// Voronoi cell; the materials' totals are checked against density x this area
// (docs/method.md, "Initial masses").
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "tessera/setup/regions.hpp"

namespace tessera {
namespace {

RegionGeometry region(Shape shape) {
  RegionGeometry g;
  g.shape = std::move(shape);
  g.spacing = 0.1;
  return g;
}

// The midpoint rule on kAreaSamples cells: a region's relative error is at most about
// 2 / sqrt(kAreaSamples) = 1.4e-3, well within the 0.5 % the warning allows.
const double kTolerance = 2.0 / std::sqrt(kAreaSamples);

TEST(OwnedArea, ARectangleInsideTheDomainIsItsArea) {
  const Domain domain{0.0, 10.0, 0.0, 10.0};
  const std::vector<RegionGeometry> regions{region(Rectangle{1.0, 3.5, 2.0, 6.3})};
  EXPECT_NEAR(owned_area(regions, 0, domain), 2.5 * 4.3, kTolerance * 2.5 * 4.3);
}

TEST(OwnedArea, ACircleIsPiRSquared) {
  const Domain domain{0.0, 10.0, 0.0, 10.0};
  const std::vector<RegionGeometry> regions{region(Circle{5.0, 5.0, 2.0})};
  const double exact = std::numbers::pi * 4.0;
  EXPECT_NEAR(owned_area(regions, 0, domain), exact, kTolerance * exact);
}

// A background rectangle with a later disc inside it, reaching past the domain's side: the
// background's share is its part inside the domain less the disc's; the disc's, its own part
// inside the domain (a half disc here).
TEST(OwnedArea, LaterRegionsAndTheDomainsSidesTakeTheirParts) {
  const Domain domain{0.0, 10.0, 0.0, 10.0};
  const std::vector<RegionGeometry> regions{region(Rectangle{-5.0, 20.0, -5.0, 20.0}),
                                            region(Circle{0.0, 5.0, 2.0})};
  const double half_disc = 0.5 * std::numbers::pi * 4.0;
  EXPECT_NEAR(owned_area(regions, 0, domain), 100.0 - half_disc, kTolerance * 100.0);
  EXPECT_NEAR(owned_area(regions, 1, domain), half_disc, kTolerance * half_disc);
}

TEST(OwnedArea, ARegionOutsideTheDomainHasNone) {
  const Domain domain{0.0, 10.0, 0.0, 10.0};
  const std::vector<RegionGeometry> regions{region(Rectangle{11.0, 12.0, 0.0, 1.0})};
  EXPECT_EQ(owned_area(regions, 0, domain), 0.0);
}

}  // namespace
}  // namespace tessera
