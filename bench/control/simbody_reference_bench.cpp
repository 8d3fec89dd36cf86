// Reference points for the tick cost: a bare 7-pin Panda chain in Simbody, stepped with
// Simbody's SemiExplicitEuler2Integrator at 1 ms (torques through Force::DiscreteForces, as
// Simbody's TaskSpaceControl example does), and a plain realize-to-acceleration loop.
#include <Simbody.h>
#include <benchmark/benchmark.h>

#include "control/panda_model.hpp"

namespace ilosa::control {
namespace {

struct BareChain {
  SimTK::MultibodySystem system;
  SimTK::SimbodyMatterSubsystem matter{system};
  SimTK::GeneralForceSubsystem forces{system};
  SimTK::Force::DiscreteForces torques{forces, matter};
  std::array<SimTK::MobilizedBody, kNumJoints> joints;

  BareChain() {
    forces.setNumberOfThreads(1);
    const PandaParameters& p = panda_parameters();
    SimTK::Force::Gravity(forces, matter, -SimTK::ZAxis, p.gravity_m_per_s2);
    const PandaModel model;
    SimTK::MobilizedBody parent = matter.updGround();
    for (int i = 0; i < kNumJoints; ++i) {
      const BodyInertia& b = i + 1 < kNumJoints ? p.links[i] : model.link7_with_hand();
      const Eigen::Vector3d& c = b.p_com_m;
      const Eigen::Matrix3d I =
          b.I_com_kgm2 +
          b.mass_kg * (c.squaredNorm() * Eigen::Matrix3d::Identity() - c * c.transpose());
      SimTK::Body::Rigid body(
          SimTK::MassProperties(b.mass_kg, SimTK::Vec3(c[0], c[1], c[2]),
                                SimTK::Inertia(SimTK::Vec3(I(0, 0), I(1, 1), I(2, 2)),
                                               SimTK::Vec3(I(0, 1), I(0, 2), I(1, 2)))));
      const Eigen::Vector3d& xyz = p.joint_xyz_m[i];
      SimTK::MobilizedBody::Pin pin(
          parent,
          SimTK::Transform(SimTK::Rotation(p.joint_roll_rad[i], SimTK::XAxis),
                           SimTK::Vec3(xyz[0], xyz[1], xyz[2])),
          body, SimTK::Transform());
      SimTK::Force::MobilityLinearStop(forces, pin, SimTK::MobilizerQIndex(0), 1e4, 0.2,
                                       p.q_min_rad[i], p.q_max_rad[i]);
      joints[i] = pin;
      parent = pin;
    }
    system.realizeTopology();
  }
  SimTK::State start_state() const {
    SimTK::State s = system.getDefaultState();
    for (int i = 0; i < kNumJoints; ++i) {
      joints[i].setOneQ(s, SimTK::MobilizerQIndex(0), panda_parameters().q_start_rad[i]);
    }
    return s;
  }
};

// Joint damping as a stand-in controller: a torque that changes every tick.
void set_damping_torques(const BareChain& chain, SimTK::State& s) {
  SimTK::Vector tau(kNumJoints);
  for (int i = 0; i < kNumJoints; ++i) tau[i] = -2.0 * s.getU()[i];
  chain.torques.setAllMobilityForces(s, tau);
}

void BM_SimbodySemiExplicitEuler2Integrator(benchmark::State& state) {
  BareChain chain;
  SimTK::SemiExplicitEuler2Integrator integ(chain.system);
  integ.setAccuracy(1e-3);
  integ.setAllowInterpolation(false);
  integ.setMaximumStepSize(1e-3);
  integ.initialize(chain.start_state());
  long ticks = 0;
  for (auto _ : state) {
    for (int k = 0; k < 1000; ++k) {
      set_damping_torques(chain, integ.updAdvancedState());
      integ.stepTo(integ.getTime() + 1e-3);
    }
    ticks += 1000;
  }
  state.counters["us_per_tick"] = benchmark::Counter(
      static_cast<double>(ticks) * 1e-6, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["real_time_factor"] =
      benchmark::Counter(static_cast<double>(ticks) * 1e-3, benchmark::Counter::kIsRate);
}
BENCHMARK(BM_SimbodySemiExplicitEuler2Integrator)->Unit(benchmark::kMillisecond);

void BM_SimbodyPlainRealizeLoop(benchmark::State& state) {
  BareChain chain;
  SimTK::State s = chain.start_state();
  SimTK::Vector udot;
  long ticks = 0;
  for (auto _ : state) {
    for (int k = 0; k < 1000; ++k) {
      set_damping_torques(chain, s);
      chain.system.realize(s, SimTK::Stage::Acceleration);
      udot = s.getUDot();
      s.updU() += 1e-3 * udot;
      s.updQ() += 1e-3 * s.getU();
      s.updTime() += 1e-3;
    }
    ticks += 1000;
  }
  state.counters["us_per_tick"] = benchmark::Counter(
      static_cast<double>(ticks) * 1e-6, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["real_time_factor"] =
      benchmark::Counter(static_cast<double>(ticks) * 1e-3, benchmark::Counter::kIsRate);
}
BENCHMARK(BM_SimbodyPlainRealizeLoop)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace ilosa::control
