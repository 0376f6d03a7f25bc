#pragma once
// The mass, centre of mass and inertia of each rigid link of a chain at a design: link 0
// is the base (moved by no joint), link j + 1 the part carried by joint j up to the next
// joint, each in its own frame (the chain frame at joint j's motion, which turns with
// it). A link's tube enters as a uniform solid cylinder between its two frames. The URDF
// writes these inertials and the chain's inverse dynamics moves them, so both describe
// one arm.
#include <vector>

#include <Eigen/Core>

#include "modsynth/model/chain.hpp"

namespace modsynth::kinematics {

struct LinkInertial {
  double mass = 0.0;
  Eigen::Vector3d com = Eigen::Vector3d::Zero();      ///< in the link frame
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();  ///< about the COM, link frame axes
};

/// numJoints + 1 links. With `with_payload`, the task's payload (a point mass at the tool
/// point) is part of the last link.
std::vector<LinkInertial> linkInertials(const model::Chain& chain, const Eigen::VectorXd& d, bool with_payload);

/// Which link (0 .. numJoints) a chain frame belongs to.
int linkOfFrame(const model::Chain& chain, int frame);

/// A uniform solid cylinder of mass m, length L and radius r, about its centre, axis z.
Eigen::Matrix3d cylinderInertia(double m, double L, double r);

/// Masses with their inertias about their own centres, combined about the common centre
/// of mass (parallel axes), all in one frame.
class MassSum {
 public:
  void add(double m, const Eigen::Vector3d& c, const Eigen::Matrix3d& I);
  LinkInertial total() const;

 private:
  struct Part {
    double m;
    Eigen::Vector3d c;
    Eigen::Matrix3d I;
  };
  double mass_ = 0.0;
  Eigen::Vector3d moment_ = Eigen::Vector3d::Zero();
  std::vector<Part> parts_;
};

}  // namespace modsynth::kinematics
