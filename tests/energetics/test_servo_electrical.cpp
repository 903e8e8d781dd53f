#include <gtest/gtest.h>

#include <cmath>

#include "energetics/ServoElectrical.h"

using namespace amos::energetics;

namespace {
ElectricalParams fileParams() { return loadElectricalParams(AMOS_ENERGETICS_PARAMS_FILE); }
}  // namespace

TEST(ServoElectrical, StalledServoDrawsStallCurrent) {
  const ElectricalParams p = fileParams();
  const ServoElectricalModel s(p.legServo(), p.quiescent_current_a);
  EXPECT_NEAR(s.steadyCurrent(1.0, 0.0), p.servo.stall_current_a, 1e-12);
  // Supply side: d = 1 passes the whole motor current, plus the board's own draw.
  EXPECT_NEAR(s.steadySupplyCurrent(1.0, 0.0), p.servo.stall_current_a + p.quiescent_current_a,
              1e-12);
  // And it produces the stall torque of the Simbody servo line.
  EXPECT_NEAR(s.jointTorqueFromCurrent(s.steadyCurrent(1.0, 0.0), 0.0), 2.9, 1e-9);
}

TEST(ServoElectrical, FreeRunningServoDrawsNoLoadCurrent) {
  const ElectricalParams p = fileParams();
  // The datasheet's no-load running current includes the datasheet's idle draw, so with
  // quiescent = idle current the servo total is exactly the no-load current ...
  const ServoElectricalModel s(p.legServo(), p.servo.idle_current_a);
  const double w0 = s.constants().no_load_speed_rad_s;
  EXPECT_NEAR(w0, 6.16, 1e-12);
  // No load on the Simbody line at d = 1 means omega = omega0.
  EXPECT_NEAR(s.lineTorque(1.0, w0), 0.0, 1e-12);
  EXPECT_NEAR(s.steadySupplyCurrent(1.0, w0), p.servo.no_load_current_a, 1e-12);
  EXPECT_NEAR(s.jointTorqueFromCurrent(s.steadyCurrent(1.0, w0), w0), 0.0, 1e-9);
  // ... and with the fitted board current it is that plus the fit's excess over idle.
  const ServoElectricalModel fitted(p.legServo(), p.quiescent_current_a);
  EXPECT_NEAR(fitted.steadySupplyCurrent(1.0, w0),
              p.servo.no_load_current_a + p.quiescent_current_a - p.servo.idle_current_a, 1e-12);
}

TEST(ServoElectrical, BackboneServoIsTripledAndSlower) {
  const ElectricalParams p = fileParams();
  const ServoElectricalModel bj(p.backboneServo(), p.quiescent_current_a);
  EXPECT_NEAR(bj.constants().stall_torque_nm, 8.7, 1e-12);
  EXPECT_NEAR(bj.constants().no_load_speed_rad_s, 6.16 / 3.0, 1e-12);
  EXPECT_NEAR(bj.steadyCurrent(1.0, 0.0), p.servo.stall_current_a, 1e-12);
  EXPECT_NEAR(bj.steadyCurrent(1.0, 6.16 / 3.0), p.servo.no_load_current_a - p.servo.idle_current_a,
              1e-12);
  EXPECT_NEAR(bj.jointTorqueFromCurrent(p.servo.stall_current_a, 0.0), 8.7, 1e-9);
}

TEST(ServoElectrical, SteadyCurrentMatchesSimbodyLineAtFullDuty) {
  // At d = 1 the torque from the circuit's steady current equals tau_stall*(1 - w/w0)
  // over the whole driving range; for |d| < 1 the gap is at most eta*K*i0*(1-d).
  const ElectricalParams p = fileParams();
  const ServoElectricalModel s(p.legServo(), 0.0);
  const ServoConstants& c = s.constants();
  for (double w = 0.01; w < c.no_load_speed_rad_s; w += 0.5)
    EXPECT_NEAR(s.jointTorqueFromCurrent(s.steadyCurrent(1.0, w), w), s.lineTorque(1.0, w), 1e-9)
        << "omega " << w;
  for (double d : {0.3, 0.6, 0.9}) {
    const double w = 0.1;
    const double gap = s.jointTorqueFromCurrent(s.steadyCurrent(d, w), w) - s.lineTorque(d, w);
    EXPECT_NEAR(gap, -c.gear_efficiency * c.emf_constant_joint * c.friction_current_a * (1 - d), 1e-9);
  }
}

TEST(ServoElectrical, DutyFromTorqueInvertsTheLine) {
  const ElectricalParams p = fileParams();
  const ServoElectricalModel s(p.legServo(), 0.0);
  for (double d : {-0.8, -0.1, 0.0, 0.4, 0.95})
    for (double w : {-3.0, 0.0, 2.0})
      EXPECT_NEAR(s.dutyFromTorque(s.lineTorque(d, w), w), d, 1e-12);
}

TEST(ServoElectrical, SupplyCurrentIsDutyTimesMotorCurrent) {
  // Sign-magnitude PWM: at half duty and stall, the motor sees U/2, draws I_stall/2, and
  // the bus supplies it only half of the time: I_stall/4 (power conserved: U*I = d*U*i).
  const ElectricalParams p = fileParams();
  const ServoElectricalModel s(p.legServo(), 0.0);
  EXPECT_NEAR(s.steadyCurrent(0.5, 0.0), 3.0, 1e-12);
  EXPECT_NEAR(s.steadySupplyCurrent(0.5, 0.0), 1.5, 1e-12);
  EXPECT_NEAR(s.steadySupplyCurrent(-0.5, 0.0), 1.5, 1e-12);  // either direction draws
}

TEST(ServoElectrical, RegenerativeQuadrantIsNotCredited) {
  // Overrunning: the joint turns faster than the duty would drive it (back-EMF > d*U);
  // the motor current reverses and d*i < 0.
  const ElectricalParams p = fileParams();
  const ServoElectricalModel s(p.legServo(), p.quiescent_current_a);
  const double w = 0.9 * s.constants().no_load_speed_rad_s;
  ASSERT_LT(s.bridgeCurrent(0.3, s.steadyCurrent(0.3, w)), 0.0);
  EXPECT_NEAR(s.steadySupplyCurrent(0.3, w, RegenPolicy::Dissipate), p.quiescent_current_a, 1e-12);
  EXPECT_LT(s.steadySupplyCurrent(0.3, w, RegenPolicy::Recover), 0.0);
  // Plugging (duty against the motion) is not regeneration: it draws a lot.
  EXPECT_GT(s.steadySupplyCurrent(-0.3, w), 2.0);
}

TEST(ServoElectrical, InconsistentDatasheetIsRejected) {
  ServoDatasheet ds;
  ds.stall_current_a = 3.0;  // too little for 2.9 N m at 6.16 rad/s from 5 V
  try {
    deriveServoConstants(ds, 5.0);
    FAIL() << "expected std::runtime_error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("efficiency"), std::string::npos) << e.what();
  }
}
