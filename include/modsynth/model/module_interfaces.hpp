#pragma once
// Which modules may follow which: HRDF's interface rule (hebi-hrdf FORMAT.md,
// "Interface types"). Each module's input and output is a type with a polarity
// ("X-AO-A": the X-series actuator output, polarity A); an output fits the next input
// when the types agree and the polarities differ. "any" fits everything; an output of
// "none" ends the arm; a module without interfaces (dh) fits anything.
#include <optional>
#include <string>
#include <vector>

#include "modsynth/model/catalog.hpp"

namespace modsynth::model {

/// Whether `next` may be mounted on the output of `module`.
bool fitsAfter(const ModuleSpec& module, const ModuleSpec& next);

/// The first place in `modules` where neighbours do not fit: the index i of the module
/// that cannot follow module i - 1, with a sentence saying why; nullopt when all fit.
/// Unknown names are not its concern (they fit).
struct Misfit {
  int index = 0;
  std::string why;
};
std::optional<Misfit> firstMisfit(const Catalog& catalog, const std::vector<std::string>& modules);

}  // namespace modsynth::model
