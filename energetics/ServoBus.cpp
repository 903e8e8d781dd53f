#include "energetics/ServoBus.h"

#include "energetics/ExactWinding.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_band.h>
#include <sunmatrix/sunmatrix_band.h>

namespace amos::energetics {

PeriodInput periodInputFrom(const ServoSample& s) {
  PeriodInput in;
  in.duty = s.duty;
  in.omega_rad_s = s.omega_rad_s;
  in.torque_nm = s.torque_nm;
  in.has_torque = true;
  return in;
}

PeriodInput periodInputFromTorque(const ElectricalParams& p,
                                  const std::array<double, kMotors>& torque_nm,
                                  const std::array<double, kMotors>& omega_rad_s) {
  const ServoElectricalModel leg(p.legServo(), p.quiescent_current_a);
  const ServoElectricalModel bj(p.backboneServo(), p.quiescent_current_a);
  PeriodInput in;
  for (int m = 0; m < kMotors; ++m) {
    const ServoElectricalModel& s = m == 18 ? bj : leg;
    in.duty[m] = s.dutyFromTorque(torque_nm[m], omega_rad_s[m]);
    in.omega_rad_s[m] = omega_rad_s[m];
    in.torque_nm[m] = torque_nm[m];
  }
  in.has_torque = true;
  return in;
}

const char* busIntegratorName(BusIntegrator b) { return b == BusIntegrator::Exact ? "exact" : "cvode"; }

BusIntegrator busIntegratorFromName(const std::string& name) {
  if (name == "exact") return BusIntegrator::Exact;
  if (name == "cvode") return BusIntegrator::Cvode;
  throw std::invalid_argument("bus integrator must be exact or cvode, got '" + name + "'");
}

namespace {

constexpr int kPerMotor = 4;  // i, integral i, integral max(0, d i), integral R i^2
constexpr int kBusIndex = kMotors * kPerMotor;
constexpr int kStates = kBusIndex + 1;

}  // namespace

struct ServoBus::Impl {
  ElectricalParams params;
  IntegratorOptions opts;
  std::array<ServoElectricalModel, kMotors> servos;
  CurrentSensor sensor;
  std::mt19937_64 rng;

  // Per-period inputs, read by the right-hand side.
  std::array<double, kMotors> duty{}, omega{};
  double bus_quiescent = 0;
  // The winding time constant L/R shared by all 19 servos (one datasheet), or NaN when
  // they differ: then the clamped bus integral of SharedBus has no closed form here.
  double common_tau = 0;
  WindingDecay decay;  // of the last step length (physics steps repeat it)

  double t = 0;
  std::array<double, kMotors> current{};

  SUNContext ctx = nullptr;
  N_Vector y = nullptr, abstol = nullptr;
  SUNMatrix A = nullptr;
  SUNLinearSolver LS = nullptr;
  void* cvode = nullptr;
  std::string last_error;

  Impl(const ElectricalParams& p, const IntegratorOptions& o)
      : params(p), opts(o), sensor(p.sensor), rng(o.noise_seed) {
    for (int m = 0; m < kMotors; ++m)
      servos[m] = ServoElectricalModel(p.servoFor(m), p.quiescent_current_a);
    bus_quiescent = kMotors * p.quiescent_current_a;
    common_tau = tauOf(0);
    for (int m = 1; m < kMotors; ++m)
      if (std::abs(tauOf(m) - common_tau) > 1e-12 * common_tau) common_tau = std::nan("");
    setup();
  }

  ~Impl() {
    if (cvode) CVodeFree(&cvode);
    if (LS) SUNLinSolFree(LS);
    if (A) SUNMatDestroy(A);
    if (abstol) N_VDestroy(abstol);
    if (y) N_VDestroy(y);
    if (ctx) SUNContext_Free(&ctx);
  }

  BusIntegrator used() const {
    return opts.integrator == BusIntegrator::Exact && (params.regen != RegenPolicy::SharedBus || std::isfinite(common_tau))
               ? BusIntegrator::Exact
               : BusIntegrator::Cvode;
  }

  double tauOf(int m) const {
    const ServoConstants& c = servos[m].constants();
    return c.inductance_h / c.resistance_ohm;
  }

  // Closed form over [0, dt] (ExactWinding.h), into y in the CVODE layout.
  void integrateExact(double dt) {
    sunrealtype* x = N_VGetArrayPointer(y);
    double bus_a = bus_quiescent, bus_b = 0;  // bus total = bus_a + bus_b e^{-t/tau}
    if (!(decay.dt == dt && decay.tau == tauOf(0))) decay = WindingDecay::of(tauOf(0), dt);
    for (int k = 0; k < kMotors; ++k) {
      const ServoElectricalModel& s = servos[k];
      const double i_ss = s.steadyCurrent(duty[k], omega[k]);
      const WindingStep w = std::isfinite(common_tau) ? integrateWinding(current[k], i_ss, duty[k], decay)
                                                      : integrateWinding(current[k], i_ss, tauOf(k), duty[k], dt);
      x[kPerMotor * k + 0] = w.i_end;
      x[kPerMotor * k + 1] = w.charge;
      x[kPerMotor * k + 2] = w.bridge_positive;
      x[kPerMotor * k + 3] = s.constants().resistance_ohm * w.i_squared;
      bus_a += duty[k] * i_ss;
      bus_b += duty[k] * (current[k] - i_ss);
    }
    x[kBusIndex] = std::isfinite(common_tau) ? positivePartIntegral(bus_a, bus_b, decay) : 0.0;
  }

  long integrateCvode(double dt) {
    // Inputs jump at the boundary: restart the BDF history; integrals from zero.
    sunrealtype* x = N_VGetArrayPointer(y);
    for (int k = 0; k < kMotors; ++k) {
      x[kPerMotor * k + 0] = current[k];
      x[kPerMotor * k + 1] = x[kPerMotor * k + 2] = x[kPerMotor * k + 3] = 0.0;
    }
    x[kBusIndex] = 0.0;
    last_error.clear();
    check(CVodeReInit(cvode, 0.0, y), "ReInit");
    check(CVodeSetStopTime(cvode, dt), "SetStopTime");
    sunrealtype tret = 0;
    check(CVode(cvode, dt, y, &tret, CV_NORMAL), "integration");
    long nst = 0;
    CVodeGetNumSteps(cvode, &nst);
    return nst;
  }

  void check(int flag, const char* what) const {
    if (flag < 0)
      throw std::runtime_error(std::string("ServoBus: CVODE ") + what + " failed (flag " +
                               std::to_string(flag) + ")" +
                               (last_error.empty() ? "" : ": " + last_error));
  }

  static int rhs(sunrealtype, N_Vector yv, N_Vector ydot, void* user) {
    const Impl& self = *static_cast<const Impl*>(user);
    const sunrealtype* x = N_VGetArrayPointer(yv);
    sunrealtype* dx = N_VGetArrayPointer(ydot);
    double bus = self.bus_quiescent;
    for (int k = 0; k < kMotors; ++k) {
      const ServoElectricalModel& s = self.servos[k];
      const double i = x[kPerMotor * k];
      const double d = self.duty[k];
      const double ib = d * i;
      dx[kPerMotor * k + 0] = s.currentRate(i, d, self.omega[k]);
      dx[kPerMotor * k + 1] = i;
      dx[kPerMotor * k + 2] = ib > 0 ? ib : 0.0;
      dx[kPerMotor * k + 3] = s.constants().resistance_ohm * i * i;
      bus += ib;
    }
    dx[kBusIndex] = bus > 0 ? bus : 0.0;
    return 0;
  }

  // Banded Jacobian (upper bandwidth 0, lower 3): each motor's block [i, Qi, Qpos, Ecu]
  // depends only on its own current. The bus integral's dependence on all currents lies
  // outside the band and is left out: that state is a pure quadrature (nothing depends on
  // it), so the Newton iteration still converges, one iteration behind the currents.
  static int jac(sunrealtype, N_Vector yv, N_Vector, SUNMatrix J, void* user, N_Vector,
                 N_Vector, N_Vector) {
    const Impl& self = *static_cast<const Impl*>(user);
    const sunrealtype* x = N_VGetArrayPointer(yv);
    SUNMatZero(J);
    for (int k = 0; k < kMotors; ++k) {
      const ServoConstants& c = self.servos[k].constants();
      const int col = kPerMotor * k;
      const double i = x[col];
      const double d = self.duty[k];
      SM_ELEMENT_B(J, col + 0, col) = -c.resistance_ohm / c.inductance_h;
      SM_ELEMENT_B(J, col + 1, col) = 1.0;
      SM_ELEMENT_B(J, col + 2, col) = d * i > 0 ? d : 0.0;
      SM_ELEMENT_B(J, col + 3, col) = 2.0 * c.resistance_ohm * i;
    }
    return 0;
  }

  static void errHandler(int, const char*, const char* function, char* msg, void* user) {
    auto* self = static_cast<Impl*>(user);
    self->last_error = std::string(function) + ": " + msg;
  }

  void setup() {
    if (SUNContext_Create(nullptr, &ctx) != 0) throw std::runtime_error("ServoBus: SUNContext");
    y = N_VNew_Serial(kStates, ctx);
    abstol = N_VNew_Serial(kStates, ctx);
    if (!y || !abstol) throw std::runtime_error("ServoBus: cannot allocate N_Vector");
    sunrealtype* a = N_VGetArrayPointer(abstol);
    for (int k = 0; k < kMotors; ++k) {
      a[kPerMotor * k + 0] = opts.abs_tol_current_a;
      a[kPerMotor * k + 1] = opts.abs_tol_charge_as;
      a[kPerMotor * k + 2] = opts.abs_tol_charge_as;
      a[kPerMotor * k + 3] = opts.abs_tol_energy_ws;
    }
    a[kBusIndex] = opts.abs_tol_charge_as;
    N_VConst(0.0, y);
    cvode = CVodeCreate(CV_BDF, ctx);
    if (!cvode) throw std::runtime_error("ServoBus: CVodeCreate failed");
    check(CVodeSetErrHandlerFn(cvode, &Impl::errHandler, this), "SetErrHandlerFn");
    check(CVodeInit(cvode, &Impl::rhs, 0.0, y), "Init");
    check(CVodeSVtolerances(cvode, opts.rel_tol, abstol), "SVtolerances");
    check(CVodeSetUserData(cvode, this), "SetUserData");
    A = SUNBandMatrix(kStates, /*mu=*/0, /*ml=*/kPerMotor - 1, ctx);
    LS = SUNLinSol_Band(y, A, ctx);
    if (!A || !LS) throw std::runtime_error("ServoBus: cannot allocate band linear solver");
    check(CVodeSetLinearSolver(cvode, LS, A), "SetLinearSolver");
    check(CVodeSetJacFn(cvode, &Impl::jac), "SetJacFn");
    check(CVodeSetMaxNumSteps(cvode, opts.max_steps_per_period), "SetMaxNumSteps");
  }

  StepRecord step(const PeriodInput& in, double dt) {
    if (!(dt > 0) || !std::isfinite(dt))
      throw std::runtime_error("ServoBus::step: period must be finite and > 0, got " +
                               std::to_string(dt));
    StepRecord r;
    r.t_start_s = t;
    r.dt_s = dt;
    for (int m = 0; m < kMotors; ++m) {
      if (!std::isfinite(in.duty[m]) || !std::isfinite(in.omega_rad_s[m]))
        throw std::runtime_error("ServoBus::step: non-finite duty or speed for motor " +
                                 motorName(m));
      duty[m] = ServoElectricalModel::clampDuty(in.duty[m]);
      omega[m] = in.omega_rad_s[m];
      if (in.has_torque) {
        const double res = std::abs(in.torque_nm[m] - servos[m].lineTorque(duty[m], omega[m]));
        if (std::isfinite(res) && res > r.max_line_residual_nm) r.max_line_residual_nm = res;
      }
    }

    if (used() == BusIntegrator::Exact) integrateExact(dt);
    else r.solver_steps = integrateCvode(dt);

    sunrealtype* x = N_VGetArrayPointer(y);

    const RegenPolicy policy = params.regen;
    const double u = params.supply_voltage_v;
    double sum_attributed = 0, bus_end = bus_quiescent;
    for (int k = 0; k < kMotors; ++k) {
      const ServoConstants& c = servos[k].constants();
      const double i_end = x[kPerMotor * k + 0];
      const double q_i = x[kPerMotor * k + 1];
      const double q_pos = x[kPerMotor * k + 2];
      const double e_cu = x[kPerMotor * k + 3];
      current[k] = i_end;
      r.motor_current_a[k] = i_end;
      const double signed_bridge = duty[k] * q_i / dt;  // mean d*i
      const double pos_bridge = q_pos / dt;             // mean max(0, d*i)
      const double bridge = policy == RegenPolicy::Dissipate ? pos_bridge : signed_bridge;
      r.supply_current_a[k] = params.quiescent_current_a + bridge;
      r.copper_loss_w[k] = e_cu / dt;
      r.mech_power_w[k] = c.emf_constant_joint * omega[k] * q_i / dt;
      sum_attributed += r.supply_current_a[k];
      if (policy == RegenPolicy::Dissipate) r.regen_discarded_a += pos_bridge - signed_bridge;
      const double ib_end = duty[k] * i_end;
      bus_end += policy == RegenPolicy::Dissipate ? std::max(0.0, ib_end) : ib_end;
    }
    if (policy == RegenPolicy::SharedBus) {
      r.bus_current_a = x[kBusIndex] / dt;
      r.regen_discarded_a = r.bus_current_a - sum_attributed;  // what the clamp threw away
      bus_end = std::max(0.0, bus_end);
    } else {
      r.bus_current_a = sum_attributed;
    }
    r.bus_current_end_a = bus_end;
    r.quiescent_current_a = bus_quiescent;
    r.power_w = u * r.bus_current_a;
    r.energy_ws = r.power_w * dt;

    const double sampled =
        opts.sensor_sampling == IntegratorOptions::SensorSampling::PeriodEnd ? r.bus_current_end_a
                                                                             : r.bus_current_a;
    r.sensor_count = sensor.encode(sampled, rng);
    r.sensor_current_a = sensor.decode(r.sensor_count);
    t += dt;
    return r;
  }
};

ServoBus::ServoBus(const ElectricalParams& p, const IntegratorOptions& o)
    : impl_(std::make_unique<Impl>(p, o)) {
  // The CVODE memory keeps a pointer to the Impl, which does not move with ServoBus.
}
ServoBus::~ServoBus() = default;
ServoBus::ServoBus(ServoBus&&) noexcept = default;
ServoBus& ServoBus::operator=(ServoBus&&) noexcept = default;

StepRecord ServoBus::step(const PeriodInput& in, double dt_s) { return impl_->step(in, dt_s); }

void ServoBus::reset(double t0_s) {
  impl_->t = t0_s;
  impl_->current.fill(0.0);
}

void ServoBus::setMotorCurrents(const std::array<double, kMotors>& i_a) { impl_->current = i_a; }
double ServoBus::time() const { return impl_->t; }
std::array<double, kMotors> ServoBus::motorCurrents() const { return impl_->current; }
const ElectricalParams& ServoBus::params() const { return impl_->params; }
BusIntegrator ServoBus::integratorUsed() const { return impl_->used(); }
const ServoElectricalModel& ServoBus::servo(int motor) const { return impl_->servos.at(motor); }
const CurrentSensor& ServoBus::sensor() const { return impl_->sensor; }

}  // namespace amos::energetics
