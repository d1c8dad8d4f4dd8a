// Summary statistics of evaluation results: mean, median and Spearman's rank correlation.
#pragma once

#include <span>
#include <vector>

namespace animat {

double mean(std::span<const double> v);
double median(std::span<const double> v);
// Ranks 1..n, ties sharing their average rank.
std::vector<double> ranks(std::span<const double> v);
// Spearman's rho: the Pearson correlation of the ranks; NaN when either side is constant.
double spearman(std::span<const double> a, std::span<const double> b);

}  // namespace animat
