#pragma once
// Romiti et al.'s figure of merit for a motion: the effort, the integral of tau^T tau dt
// with tau the static torques that hold the arm against gravity and the payload (the
// motion's own inertia left out), by the trapezoid rule over the rows of a timed path.
// The design check computes the same from the written URDF (verify::DesignChecker::effort).
#include <vector>

#include <Eigen/Core>

#include "modsynth/model/chain.hpp"

namespace modsynth::kinematics {

/// N^2 m^2 s: the effort of the chain at design d along rows (t[k], q[k]).
double staticEffort(const model::Chain& chain, const Eigen::VectorXd& d, const std::vector<double>& t,
                    const std::vector<Eigen::VectorXd>& q, const Eigen::Vector3d& gravity);

}  // namespace modsynth::kinematics
