#pragma once
// three.js (its ES module build), compiled in at build time when scripts/setup has
// installed it from the npm registry (cmake/ModsynthEmbed.cmake).

namespace modsynth::results {

/// The module's source text; empty when the build had none (then no HTML view).
const char* threeJsModule();

}  // namespace modsynth::results
