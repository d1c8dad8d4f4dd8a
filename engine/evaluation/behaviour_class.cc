#include "engine/evaluation/behaviour_class.h"

#include <algorithm>
#include <cmath>

namespace animat {
namespace {

constexpr double kStill = 1e-3;        // activation range below which a cell does not actuate
constexpr double kSynchrony = 0.9;     // pulsation: cells swing with the body's mean
constexpr double kConcentrated = 2.0;  // tail or fins: that part swings this much more

double correlation(std::span<const double> a, std::span<const double> b) {
  const double n = static_cast<double>(a.size());
  double ma = 0, mb = 0;
  for (std::size_t k = 0; k < a.size(); ++k) ma += a[k], mb += b[k];
  ma /= n, mb /= n;
  double sab = 0, saa = 0, sbb = 0;
  for (std::size_t k = 0; k < a.size(); ++k) {
    sab += (a[k] - ma) * (b[k] - mb);
    saa += (a[k] - ma) * (a[k] - ma);
    sbb += (b[k] - mb) * (b[k] - mb);
  }
  return saa > 0 && sbb > 0 ? sab / std::sqrt(saa * sbb) : 0.0;
}

double stddev(std::span<const double> a) {
  double m = 0;
  for (const double v : a) m += v;
  m /= static_cast<double>(a.size());
  double s = 0;
  for (const double v : a) s += (v - m) * (v - m);
  return std::sqrt(s / static_cast<double>(a.size()));
}

// Mean swing of the cells selected by `in` over that of the others (0 when either is empty).
double swing_ratio(const std::vector<double>& swing, const std::vector<bool>& in) {
  double a = 0, b = 0;
  int na = 0, nb = 0;
  for (std::size_t i = 0; i < swing.size(); ++i) {
    if (in[i])
      a += swing[i], ++na;
    else
      b += swing[i], ++nb;
  }
  if (na == 0 || nb == 0) return 0.0;
  return b > 0 ? (a / na) / (b / nb) : 1e9;
}

}  // namespace

BehaviourClass classify_behaviour(const ActivationTrace& t) {
  BehaviourClass out;
  const int n = t.cells;
  const int steps = n > 0 ? static_cast<int>(t.activation.size()) / n : 0;
  if (n == 0 || steps < 2) {
    out.name = "still";
    return out;
  }
  std::vector<std::vector<double>> cell(n, std::vector<double>(steps));
  std::vector<double> mean(steps, 0.0);
  double range = 0.0;
  for (int i = 0; i < n; ++i) {
    for (int s = 0; s < steps; ++s) {
      cell[i][s] = t.activation[static_cast<std::size_t>(s) * n + i];
      mean[s] += cell[i][s] / n;
    }
    const auto [lo, hi] = std::minmax_element(cell[i].begin(), cell[i].end());
    range = std::max(range, *hi - *lo);
  }
  if (range <= kStill) {
    out.name = "still";
    return out;
  }
  for (int i = 0; i < n; ++i) out.synchrony += correlation(cell[i], mean) / n;
  int rising = 0, moving = 0;
  for (int s = 1; s < steps; ++s) {
    const double d = mean[s] - mean[s - 1];
    if (std::abs(d) < 1e-9) continue;
    ++moving;
    rising += d > 0;
  }
  out.rise_fraction = moving ? static_cast<double>(rising) / moving : 0.5;
  if (out.synchrony >= kSynchrony) {
    out.name = "pulsation";
    out.detail = out.rise_fraction < 0.5 ? "fast expansion, slow contraction"
                                         : "slow expansion, fast contraction";
    return out;
  }
  std::vector<double> swing(n);
  for (int i = 0; i < n; ++i) swing[i] = stddev(cell[i]);
  std::vector<bool> rear(n), outer(n);
  for (int i = 0; i < n; ++i) {
    rear[i] = t.along[i] < 1.0 / 3.0;
    outer[i] = t.across[i] > 2.0 / 3.0;
  }
  if (swing_ratio(swing, rear) >= kConcentrated) {
    out.name = "tail";
  } else if (swing_ratio(swing, outer) >= kConcentrated) {
    out.name = "fins";
  } else {
    out.name = "undulation";
  }
  return out;
}

}  // namespace animat
