#pragma once
// The load a module carries (Romiti et al. Sec. III-D: "the weight of every successive
// module in the string"): the masses of every module after it and the payload. A link's
// mass is linear in its extension, so the carried mass is linear in the design vector d:
// a design row of the NLP, and over the design bounds its least value is exact, which
// lets the candidate search drop a sequence no design of it can carry.
#include <map>
#include <string>

#include <Eigen/Core>

#include "modsynth/model/chain.hpp"

namespace modsynth::model {

/// kg a module may carry: its catalog's max_carried_mass, or the task's limit for its
/// name when lower (infinity: none).
double maxCarriedMass(const ModuleSpec& module, const std::map<std::string, double>& task_limits);

/// kg module `module` carries at design d.
double carriedMass(const Chain& chain, int module, const Eigen::VectorXd& d);

/// d carriedMass / d d (1 x numDesign; the same for every d).
Eigen::RowVectorXd carriedMassGradient(const Chain& chain, int module);

/// The least carried mass over the design bounds.
double leastCarriedMass(const Chain& chain, int module);

/// The first load limit no design of the chain can meet, or null.
const CarriedLimit* unmeetableLoad(const Chain& chain);

}  // namespace modsynth::model
