#include "classifier.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>

#include "synth/font/rng.h"

namespace humanlike {
namespace {

// Per-feature mean and standard deviation of the training part (sd 1 for a constant feature).
struct Scaling {
  std::vector<double> mean, sd;
  std::vector<double> apply(const std::vector<double>& x) const {
    std::vector<double> z(x.size());
    for (size_t k = 0; k < x.size(); ++k) z[k] = (x[k] - mean[k]) / sd[k];
    return z;
  }
};

Scaling scaling_of(const std::vector<Sample>& samples) {
  const size_t d = samples.at(0).x.size();
  Scaling s{std::vector<double>(d, 0), std::vector<double>(d, 0)};
  const double n = double(samples.size());
  for (const Sample& p : samples)
    for (size_t k = 0; k < d; ++k) s.mean[k] += p.x[k] / n;
  for (const Sample& p : samples)
    for (size_t k = 0; k < d; ++k) s.sd[k] += (p.x[k] - s.mean[k]) * (p.x[k] - s.mean[k]) / n;
  for (double& v : s.sd) v = v > 1e-24 ? std::sqrt(v) : 1;
  return s;
}

}  // namespace

std::vector<double> fit_logistic(const std::vector<Sample>& samples, double ridge) {
  if (samples.empty()) throw std::invalid_argument("fit_logistic: no samples");
  const Eigen::Index d = Eigen::Index(samples[0].x.size()), n = Eigen::Index(samples.size());
  Eigen::MatrixXd X(n, d + 1);
  Eigen::VectorXd y(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    for (Eigen::Index k = 0; k < d; ++k) X(i, k) = samples[size_t(i)].x[size_t(k)];
    X(i, d) = 1;
    y(i) = samples[size_t(i)].label;
  }
  Eigen::VectorXd w = Eigen::VectorXd::Zero(d + 1),
                  penalty = Eigen::VectorXd::Constant(d + 1, ridge);
  penalty(d) = 0;
  // Newton's method on the mean log-loss plus ridge / 2 |w|^2: convex, a few steps suffice.
  for (int it = 0; it < 50; ++it) {
    const Eigen::VectorXd p = (1.0 / (1.0 + (-(X * w).array()).exp())).matrix();
    const Eigen::VectorXd grad = X.transpose() * (p - y) / double(n) + penalty.cwiseProduct(w);
    const Eigen::VectorXd s = (p.array() * (1 - p.array())).matrix();
    Eigen::MatrixXd H = X.transpose() * s.asDiagonal() * X / double(n);
    H.diagonal() += penalty + Eigen::VectorXd::Constant(d + 1, 1e-9);
    const Eigen::VectorXd delta = H.ldlt().solve(grad);
    w -= delta;
    if (delta.norm() < 1e-10) break;
  }
  return std::vector<double>(w.data(), w.data() + w.size());
}

double predict(const std::vector<double>& w, const std::vector<double>& x) {
  double z = w.back();
  for (size_t k = 0; k < x.size(); ++k) z += w[k] * x[k];
  return 1 / (1 + std::exp(-z));
}

double cross_validated_accuracy(const std::vector<Sample>& samples, size_t folds, uint64_t seed) {
  std::vector<int> groups;
  for (const Sample& s : samples) groups.push_back(s.group);
  std::sort(groups.begin(), groups.end());
  groups.erase(std::unique(groups.begin(), groups.end()), groups.end());
  if (groups.size() < 2) throw std::invalid_argument("cross-validation needs two groups");
  folds = std::clamp<size_t>(folds, 2, groups.size());
  synth::font::Rng rng(seed);
  for (size_t i = groups.size(); i > 1; --i) std::swap(groups[i - 1], groups[rng.index(i)]);
  std::map<int, size_t> fold_of;
  for (size_t i = 0; i < groups.size(); ++i) fold_of[groups[i]] = i % folds;

  double right[2] = {0, 0}, total[2] = {0, 0};
  for (size_t f = 0; f < folds; ++f) {
    std::vector<Sample> train, test;
    for (const Sample& s : samples) (fold_of[s.group] == f ? test : train).push_back(s);
    if (train.empty() || test.empty()) continue;
    const Scaling scale = scaling_of(train);
    for (Sample& s : train) s.x = scale.apply(s.x);
    const std::vector<double> w = fit_logistic(train);
    for (const Sample& s : test) {
      const int guess = predict(w, scale.apply(s.x)) >= 0.5;
      right[s.label] += guess == s.label;
      total[s.label] += 1;
    }
  }
  const double r0 = total[0] ? right[0] / total[0] : 0.5, r1 = total[1] ? right[1] / total[1] : 0.5;
  return 0.5 * (r0 + r1);
}

}  // namespace humanlike
