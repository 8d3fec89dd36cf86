// The scene API of SimbodyPanda: bodies, contact surfaces, hand shapes and custom forces.
#include <cmath>
#include <utility>

#include "common/errors.hpp"
#include "control/detail/simbody_panda_impl.hpp"

namespace ilosa::control {

void ContactMaterialSpec::validate() const {
  require(stiffness_pa > 0.0 && std::isfinite(stiffness_pa),
          "contact material: stiffness_pa must be > 0, got ", stiffness_pa);
  require(dissipation_s_per_m >= 0.0, "contact material: dissipation_s_per_m must be >= 0, got ",
          dissipation_s_per_m);
  require(static_friction >= dynamic_friction && dynamic_friction >= 0.0,
          "contact material: need static_friction >= dynamic_friction >= 0, got ", static_friction,
          " and ", dynamic_friction);
  require(viscous_friction >= 0.0, "contact material: viscous_friction must be >= 0, got ",
          viscous_friction);
}

void ContactShape::validate() const {
  require(size_m.allFinite() && (size_m.array() > 0.0).all(),
          "contact shape: sizes must be > 0, got (", size_m[0], ", ", size_m[1], ", ", size_m[2],
          ")");
  require(X_BS.matrix().allFinite(), "contact shape: pose X_BS must be finite");
  material.validate();
}

void BodySpec::validate() const {
  require(mass_kg > 0.0 && std::isfinite(mass_kg), "body '", name, "': mass_kg must be > 0, got ",
          mass_kg);
  require(p_com_m.allFinite(), "body '", name, "': p_com_m must be finite");
  const Eigen::Matrix3d I = I_com_kgm2;
  require(I.allFinite() && (I - I.transpose()).norm() <= 1e-12 * (1.0 + I.norm()), "body '", name,
          "': I_com_kgm2 must be symmetric");
  const Eigen::Vector3d d = I.diagonal();
  require(I.llt().info() == Eigen::Success && d[0] + d[1] >= d[2] && d[1] + d[2] >= d[0] &&
              d[0] + d[2] >= d[1],
          "body '", name,
          "': I_com_kgm2 must be positive definite and satisfy the triangle "
          "inequality, got diagonal (",
          d[0], ", ", d[1], ", ", d[2], ")");
  require(X_WB.matrix().allFinite(), "body '", name, "': X_WB must be finite");
  for (const ContactShape& shape : shapes) shape.validate();
}

namespace detail {
namespace {

SimTK::ContactSurface make_surface(const ContactShape& shape) {
  const SimTK::ContactMaterial material(
      shape.material.stiffness_pa, shape.material.dissipation_s_per_m,
      shape.material.static_friction, shape.material.dynamic_friction,
      shape.material.viscous_friction);
  switch (shape.kind) {
    case ShapeKind::kSphere:
      return SimTK::ContactSurface(SimTK::ContactGeometry::Sphere(shape.size_m[0]), material);
    case ShapeKind::kEllipsoid:
      return SimTK::ContactSurface(SimTK::ContactGeometry::Ellipsoid(to_simtk(shape.size_m)),
                                   material);
    case ShapeKind::kBrick:
      return SimTK::ContactSurface(SimTK::ContactGeometry::Brick(to_simtk(shape.size_m)), material);
  }
  ILOSA_DEMAND(false);
  return SimTK::ContactSurface();
}

/// ForceContext over a Simbody state and the body-force array of one force evaluation.
class SimbodyForceContext final : public ForceContext {
 public:
  SimbodyForceContext(const SimTK::State& state, const SceneBodies& bodies,
                      SimTK::Vector_<SimTK::SpatialVec>& body_forces)
      : state_(state), bodies_(bodies), body_forces_(body_forces) {}
  double time_s() const override { return state_.getTime(); }
  BodyKinematics body(BodyId id) const override { return bodies_.kinematics(state_, id); }
  void apply_force(BodyId id, const Eigen::Vector3d& p_W, const Eigen::Vector3d& f_W) override {
    require(id != kGround, "scene force: cannot apply a force to the ground");
    require(p_W.allFinite() && f_W.allFinite(),
            "scene force: non-finite force or point at t = ", state_.getTime());
    const SimTK::MobilizedBody& mobod = bodies_.mobod(id);
    const SimTK::Vec3 p_B = mobod.getBodyTransform(state_).shiftBaseStationToFrame(to_simtk(p_W));
    mobod.applyForceToBodyPoint(state_, p_B, to_simtk(f_W), body_forces_);
  }
  void apply_torque(BodyId id, const Eigen::Vector3d& m_W) override {
    require(id != kGround, "scene force: cannot apply a torque to the ground");
    require(m_W.allFinite(), "scene force: non-finite torque at t = ", state_.getTime());
    bodies_.mobod(id).applyBodyTorque(state_, to_simtk(m_W), body_forces_);
  }

 private:
  const SimTK::State& state_;
  const SceneBodies& bodies_;
  SimTK::Vector_<SimTK::SpatialVec>& body_forces_;
};

}  // namespace

const SimTK::MobilizedBody& SceneBodies::mobod(BodyId id) const {
  if (id == kHand) return hand;
  require(id >= 0 && static_cast<std::size_t>(id) < bodies.size(), "scene: unknown body id ", id,
          " (", bodies.size(), " bodies)");
  return bodies[static_cast<std::size_t>(id)];
}

BodyKinematics SceneBodies::kinematics(const SimTK::State& state, BodyId id) const {
  BodyKinematics out;
  if (id == kGround) return out;
  const SimTK::MobilizedBody& m = mobod(id);
  SimTK::Transform X_WB = m.getBodyTransform(state);
  SimTK::SpatialVec V = m.getBodyVelocity(state);  // [ω; v of the origin]
  if (id == kHand) {
    const SimTK::Vec3 r = X_WB.R() * X_7E.p();
    V[1] += V[0] % r;
    X_WB = X_WB * X_7E;
  }
  out.X_WB = to_eigen(X_WB);
  out.V_WB.head<3>() = to_eigen(V[1]);
  out.V_WB.tail<3>() = to_eigen(V[0]);
  return out;
}

void SceneForceElement::calcForce(const SimTK::State& state,
                                  SimTK::Vector_<SimTK::SpatialVec>& body_forces,
                                  SimTK::Vector_<SimTK::Vec3>& /*particle_forces*/,
                                  SimTK::Vector& /*mobility_forces*/) const {
  SimbodyForceContext context(state, bodies_, body_forces);
  force_(context);
}

}  // namespace detail

void SimbodyPanda::Impl::ensure_contact() {
  if (contact) return;
  tracker = std::make_unique<SimTK::ContactTrackerSubsystem>(system);
  contact = std::make_unique<SimTK::CompliantContactSubsystem>(system, *tracker);
}

const SceneContents& SimbodyPanda::scene_contents() const { return impl_->contents; }

BodyId SimbodyPanda::add_body(const BodySpec& spec) {
  Impl& m = *impl_;
  m.require_scene_open("scene bodies");
  spec.validate();
  BodyInertia inertia;
  inertia.mass_kg = spec.mass_kg;
  inertia.p_com_m = spec.p_com_m;
  inertia.I_com_kgm2 = spec.I_com_kgm2;
  SimTK::Body::Rigid body(detail::to_simtk(inertia));
  if (!spec.shapes.empty()) m.ensure_contact();
  for (const ContactShape& shape : spec.shapes) {
    SimTK::ContactSurface surface = detail::make_surface(shape);
    if (spec.fixed) surface.joinClique(m.fixed_clique);
    body.addContactSurface(detail::to_simtk(shape.X_BS), surface);
  }
  SimTK::MobilizedBody mobod;
  if (spec.fixed) {
    mobod = SimTK::MobilizedBody::Weld(m.matter.updGround(), detail::to_simtk(spec.X_WB), body,
                                       SimTK::Transform());
  } else {
    mobod = SimTK::MobilizedBody::Free(m.matter.updGround(), SimTK::Transform(), body,
                                       SimTK::Transform());
  }
  m.scene.bodies.push_back(mobod);
  m.scene.free.push_back(!spec.fixed);
  BodyKinematics initial;
  initial.X_WB = spec.X_WB;
  m.scene_initial.push_back(initial);
  m.contents.bodies.push_back(spec);
  return static_cast<BodyId>(m.scene.bodies.size() - 1);
}

void SimbodyPanda::add_half_space(const Eigen::Vector3d& p_W, const Eigen::Vector3d& n_W,
                                  const ContactMaterialSpec& material) {
  Impl& m = *impl_;
  m.require_scene_open("half-spaces");
  require(p_W.allFinite() && n_W.allFinite() && n_W.norm() > 1e-9,
          "half-space: needs a finite point and a non-zero normal");
  material.validate();
  m.ensure_contact();
  // Simbody's half-space fills x > 0 of its frame: its frame's x axis must point along −n.
  const SimTK::Rotation R_WS(SimTK::UnitVec3(detail::to_simtk(Eigen::Vector3d(-n_W.normalized()))),
                             SimTK::XAxis);
  const SimTK::ContactMaterial mat(material.stiffness_pa, material.dissipation_s_per_m,
                                   material.static_friction, material.dynamic_friction,
                                   material.viscous_friction);
  SimTK::ContactSurface surface(SimTK::ContactGeometry::HalfSpace(), mat);
  surface.joinClique(m.fixed_clique);
  m.matter.updGround().updBody().addContactSurface(SimTK::Transform(R_WS, detail::to_simtk(p_W)),
                                                   surface);
  m.contents.half_spaces.push_back({p_W, n_W.normalized()});
}

void SimbodyPanda::add_hand_shape(const ContactShape& shape_E) {
  Impl& m = *impl_;
  m.require_scene_open("hand shapes");
  shape_E.validate();
  m.ensure_contact();
  const SimTK::Transform X_7S = m.scene.X_7E * detail::to_simtk(shape_E.X_BS);
  m.joints[kNumJoints - 1].updBody().addContactSurface(X_7S, detail::make_surface(shape_E));
  m.contents.hand_shapes.push_back(shape_E);
}

void SimbodyPanda::add_scene_force(SceneForce force) {
  Impl& m = *impl_;
  m.require_scene_open("scene forces");
  require(static_cast<bool>(force), "scene force: the callback is empty");
  SimTK::Force::Custom(m.forces, new detail::SceneForceElement(std::move(force), m.scene));
}

BodyKinematics SimbodyPanda::body(BodyId id) const {
  Impl& m = *impl_;
  m.ensure_initialized();
  m.system.realize(m.state, SimTK::Stage::Velocity);
  return m.scene.kinematics(m.state, id);
}

void SimbodyPanda::set_body(BodyId id, const BodyKinematics& kinematics) {
  Impl& m = *impl_;
  require(id >= 0 && static_cast<std::size_t>(id) < m.scene.bodies.size() &&
              m.scene.free[static_cast<std::size_t>(id)],
          "scene: set_body needs a free scene body, got id ", id);
  require(kinematics.X_WB.matrix().allFinite() && kinematics.V_WB.allFinite(),
          "scene: set_body needs a finite pose and velocity");
  if (!m.initialized) {
    m.scene_initial[static_cast<std::size_t>(id)] = kinematics;
    return;
  }
  const SimTK::MobilizedBody& mobod = m.scene.bodies[static_cast<std::size_t>(id)];
  mobod.setQToFitTransform(m.state, detail::to_simtk(kinematics.X_WB));
  const Vector6d& V = kinematics.V_WB;
  mobod.setUToFitVelocity(m.state,
                          SimTK::SpatialVec(detail::to_simtk(Eigen::Vector3d(V.tail<3>())),
                                            detail::to_simtk(Eigen::Vector3d(V.head<3>()))));
}

}  // namespace ilosa::control
