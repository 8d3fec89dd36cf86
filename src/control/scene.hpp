#pragma once
// The scene API of the simulated Panda, free of Simbody types: tasks add rigid bodies with
// contact shapes, contact surfaces fixed in the world, contact shapes on the hand, and custom
// forces written as callbacks (a plug held in a socket by a detent, a box on a table, a board to
// wipe). Contact is Simbody's compliant Hunt–Crossley contact with Stribeck friction; the pairs
// it handles among these shapes: half-space with sphere, ellipsoid or brick, and sphere with
// sphere. Other pairs (brick–brick, sphere–brick) produce no force: write a custom force.
#include <functional>
#include <string>
#include <vector>

#include "control/types.hpp"

namespace ilosa::control {

/// A body added to the scene; kHand names the robot's hand (link 7 with the hand).
using BodyId = int;
inline constexpr BodyId kGround = -1;
inline constexpr BodyId kHand = -2;

struct ContactMaterialSpec {
  /// Hunt–Crossley plane-strain modulus (Pa; Simbody combines the two surfaces'). A brick's
  /// vertex contacts are stiff: 1e5 keeps a 1 kg box on a table stable at one 1 ms step (0.05 mm
  /// sinking), 1e6 needs 2 substeps, 1e7 needs 4. A 1 cm sphere pressed with 18 N sinks 15 mm
  /// at 1e5 and about 1 mm at 1e7 (stable at one step on the arm): choose it per shape.
  double stiffness_pa = 1e5;
  double dissipation_s_per_m = 0.5;  ///< Hunt–Crossley dissipation (s/m)
  double static_friction = 0.5;
  double dynamic_friction = 0.4;
  double viscous_friction = 0.0;  ///< s/m
  void validate() const;
};

enum class ShapeKind { kSphere, kEllipsoid, kBrick };

struct ContactShape {
  ShapeKind kind = ShapeKind::kSphere;
  /// Sphere: radius in x; ellipsoid: the three radii; brick: the three half-lengths (m).
  Eigen::Vector3d size_m = Eigen::Vector3d::Constant(0.01);
  /// Pose of the shape in its body's frame.
  Eigen::Isometry3d X_BS = Eigen::Isometry3d::Identity();
  ContactMaterialSpec material;
  void validate() const;
};

struct BodySpec {
  std::string name;
  double mass_kg = 1.0;
  Eigen::Vector3d p_com_m = Eigen::Vector3d::Zero();                ///< in the body frame
  Eigen::Matrix3d I_com_kgm2 = Eigen::Matrix3d::Identity() * 1e-3;  ///< about the centre of mass
  Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();           ///< initial pose in W
  bool fixed = false;  ///< welded to the ground (a table, a socket) instead of free
  std::vector<ContactShape> shapes;
  void validate() const;
};

/// A half-space fixed in W (a table, a board): the solid is on the side opposite `n_W`.
struct HalfSpaceSpec {
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();
  Eigen::Vector3d n_W = Eigen::Vector3d::UnitZ();  ///< outward unit normal
};

/// What a scene was built from, for those who draw it (the bodies' ids are their indices).
struct SceneContents {
  std::vector<BodySpec> bodies;
  std::vector<HalfSpaceSpec> half_spaces;
  std::vector<ContactShape> hand_shapes;  ///< poses in the TCP frame E
};

/// Pose and spatial velocity of a body: V_WB = [v of the body origin; ω], in W.
struct BodyKinematics {
  Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();
  Vector6d V_WB = Vector6d::Zero();
};

/// What a custom force sees and writes during one force evaluation.
class ForceContext {
 public:
  virtual ~ForceContext() = default;
  virtual double time_s() const = 0;
  /// A scene body, kHand or kGround.
  virtual BodyKinematics body(BodyId id) const = 0;
  /// Adds force f_W (N, in W) at the point p_W (m, in W) of a body (not kGround).
  virtual void apply_force(BodyId id, const Eigen::Vector3d& p_W, const Eigen::Vector3d& f_W) = 0;
  /// Adds a pure moment (Nm, in W) to a body.
  virtual void apply_torque(BodyId id, const Eigen::Vector3d& m_W) = 0;

 protected:
  ForceContext() = default;
};

/// Evaluated whenever the dynamics are (every substep); must be a deterministic function of the
/// scene's state and time. Potential energy is not tracked for custom forces.
using SceneForce = std::function<void(ForceContext& context)>;

}  // namespace ilosa::control
