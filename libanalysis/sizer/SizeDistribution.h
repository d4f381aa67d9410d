// SPDX-License-Identifier: Apache-2.0
#pragma once
// A measured size distribution (one size a particle) summarised as a lab reports it and as a
// DEM needs it: the count, the number-based d10/d50/d90 (the size below which 10, 50, 90 % of
// the particles lie), the volume-based ones (10, 50, 90 % of the volume, i.e. of the mass at one
// density), and a table of classes, each simulated at its mid-point diameter.
//
// Quantiles: number-based by linear interpolation between order statistics (the sorted sizes
// x_0..x_{n-1}, d_p = x at position p (n - 1)); volume-based on the cumulative volume curve
// Q_i = sum_{j <= i} x_j^3 / sum x^3, linear in Q between neighbouring sizes.
// Class fractions: the number fraction is the class's share of the particles; the mass fraction
// follows from it at the class diameter, n_k d_k^3 / sum n_j d_j^3, so that a bed drawn by mass
// fractions (dem::drawClassRadii) holds the measured number fractions.
#include <cstddef>
#include <vector>

#include <nlohmann/json.hpp>

#include "libanalysis/params/ParameterSet.h"

namespace powdertwin::sizer {

struct SizeStatistics {
  std::size_t count = 0;
  double min = 0.0, max = 0.0, mean = 0.0;  // m (number mean)
  double d10 = 0.0, d50 = 0.0, d90 = 0.0;    // m, number-based
  double d10v = 0.0, d50v = 0.0, d90v = 0.0;  // m, volume-based
};

struct SizeClassRow {
  double lower = 0.0, upper = 0.0;  // m; a size x belongs to the class with lower <= x < upper (the last: <= upper)
  double diameter = 0.0;            // m, the mid-point: the class's simulated diameter
  std::size_t count = 0;
  double numberFraction = 0.0, massFraction = 0.0;
};

struct ClassTable {
  std::vector<SizeClassRow> rows;
  std::size_t counted = 0;       // sizes in the table
  std::size_t below = 0, above = 0;  // sizes below the first / above the last edge
  bool endsTakeOutliers = false;     // below/above were counted in the end classes
  double outsideVolumeFraction = 0.0;  // of all the sizes' volume, below the first or above the last edge
};

// Throws std::invalid_argument for no sizes or a size that is not positive.
SizeStatistics sizeStatistics(const std::vector<double>& sizes);
// p in [0, 1]; `sorted` ascending and not empty.
double numberQuantile(const std::vector<double>& sorted, double p);
double volumeQuantile(const std::vector<double>& sorted, double p);

// N classes of equal width between the 1st and the 99th volume percentile: a sizer counts
// fragments and agglomerates too (the MCC file: 7 % of the particles below 1 mm, under 1 % of
// the volume), which would otherwise stretch the classes over sizes that hardly carry mass.
std::vector<double> equalWidthEdges(const std::vector<double>& sizes, int classes);
// The classes between consecutive edges (ascending, at least two). `endsTakeOutliers`: sizes
// beyond the first or last edge are counted in the end classes; else they are left out (and
// counted in below/above). Classes that hold no particle stay in the table with zero fractions.
ClassTable classTable(const std::vector<double>& sizes, const std::vector<double>& edges, bool endsTakeOutliers);

// The table's non-empty classes as a parameter set's size distribution (by number fractions).
params::ParticleParameters withSizeClasses(params::ParticleParameters particles, const ClassTable& table,
                                           double coarseGrainingFactor = 1.0);

nlohmann::json toJson(const SizeStatistics& s);
nlohmann::json toJson(const ClassTable& t);

}  // namespace powdertwin::sizer
