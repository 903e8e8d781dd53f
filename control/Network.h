// Neural-network core: discrete-time additive neurons
//   a_i(t+1) = sum_j w_ij * o_j(t) + Theta_i + I_i,   o_i = sigma_i(a_i)
// A Network<N> is plain data (weights, biases, inputs, activities, outputs) plus
// one synchronous step: every activity is computed from the outputs of the
// previous step, then every output is updated (as the original ANN framework did).
#pragma once

#include <Eigen/Core>
#include <array>
#include <cmath>

namespace amos::control {

enum class Transfer { Linear, Tanh, Sigmoid, Threshold };

// theta is used by Threshold only: 1 if a > theta, else 0.
inline double transfer(Transfer f, double a, double theta = 0.9) {
  switch (f) {
    case Transfer::Linear: return a;
    case Transfer::Tanh: return std::tanh(a);
    case Transfer::Sigmoid: return 1.0 / (1.0 + std::exp(-a));
    case Transfer::Threshold: return a > theta ? 1.0 : 0.0;
  }
  return a;
}

template <int N>
struct Network {
  using Vec = Eigen::Matrix<double, N, 1>;
  Eigen::Matrix<double, N, N> w = Eigen::Matrix<double, N, N>::Zero();  // w(post, pre)
  Vec bias = Vec::Zero();
  Vec input = Vec::Zero();  // external drive, set before step()
  Vec act = Vec::Zero();
  Vec out = Vec::Zero();
  std::array<Transfer, N> f = filled(Transfer::Tanh);
  double theta = 0.9;

  static std::array<Transfer, N> filled(Transfer t) {
    std::array<Transfer, N> a;
    a.fill(t);
    return a;
  }

  // Why an explicit loop and not w*out: the sum runs (bias + input) first and then
  // over presynaptic neurons in index order, skipping absent synapses, which is the
  // summation order of the original code; the reference vectors then match bit for bit.
  void step() {
    Vec next;
    for (int i = 0; i < N; ++i) {
      double a = bias(i) + input(i);
      for (int j = 0; j < N; ++j)
        if (w(i, j) != 0.0) a += w(i, j) * out(j);
      next(i) = a;
    }
    act = next;
    for (int i = 0; i < N; ++i) out(i) = transfer(f[i], act(i), theta);
  }
};

}  // namespace amos::control
