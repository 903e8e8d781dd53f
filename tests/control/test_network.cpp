// The neural-network core: transfer functions and the synchronous update.
#include <gtest/gtest.h>

#include "control/Network.h"

using namespace amos::control;

TEST(Network, TransferFunctions) {
  EXPECT_DOUBLE_EQ(transfer(Transfer::Linear, -2.5), -2.5);
  EXPECT_DOUBLE_EQ(transfer(Transfer::Tanh, 0.5), std::tanh(0.5));
  EXPECT_DOUBLE_EQ(transfer(Transfer::Sigmoid, 0.0), 0.5);
  EXPECT_EQ(transfer(Transfer::Threshold, 0.9, 0.9), 0.0);  // strictly above theta
  EXPECT_EQ(transfer(Transfer::Threshold, 0.91, 0.9), 1.0);
}

TEST(Network, AdditiveNeuronWithBiasAndInput) {
  Network<2> n;
  n.f = Network<2>::filled(Transfer::Linear);
  n.w(1, 0) = 2.0;
  n.w(1, 1) = 0.5;
  n.bias(1) = 0.25;
  n.out(0) = 1.0;
  n.out(1) = 4.0;
  n.input(1) = 1.0;
  n.step();
  EXPECT_DOUBLE_EQ(n.act(1), 2.0 * 1.0 + 0.5 * 4.0 + 0.25 + 1.0);
}

TEST(Network, UpdateIsSynchronousSoEachLayerDelaysOneStep) {
  // Chain 0 -> 1 -> 2 of identity neurons: a pulse at neuron 0 reaches 2 two steps later.
  Network<3> n;
  n.f = Network<3>::filled(Transfer::Linear);
  n.w(1, 0) = n.w(2, 1) = 1.0;
  n.input(0) = 1.0;
  n.step();
  EXPECT_EQ(n.out(0), 1.0);
  EXPECT_EQ(n.out(1), 0.0);
  EXPECT_EQ(n.out(2), 0.0);
  n.input(0) = 0.0;
  n.step();
  EXPECT_EQ(n.out(1), 1.0);
  EXPECT_EQ(n.out(2), 0.0);
  n.step();
  EXPECT_EQ(n.out(2), 1.0);
}
