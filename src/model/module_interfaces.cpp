#include "modsynth/model/module_interfaces.hpp"

namespace modsynth::model {

bool fitsAfter(const ModuleSpec& module, const ModuleSpec& next) {
  if (module.type == ModuleType::Composed || next.type == ModuleType::Composed) {
    const ModuleConnector &a = module.connector_out, &b = next.connector_in;
    if (module.type != next.type || a.type != b.type || a.size != b.size) return false;
    return a.gender == "h" ? b.gender == "h" : (b.gender != "h" && a.gender != b.gender);
  }
  const std::string& out = module.interface_out;
  const std::string& in = next.interface_in;
  if (out == "none") return false;
  if (out.empty() || in.empty() || out == "any" || in == "any") return true;
  // TYPE-P: the same type, the other polarity.
  const auto dash_out = out.rfind('-'), dash_in = in.rfind('-');
  if (dash_out == std::string::npos || dash_in == std::string::npos) return out != in;
  return out.substr(0, dash_out) == in.substr(0, dash_in) && out.substr(dash_out) != in.substr(dash_in);
}

std::optional<Misfit> firstMisfit(const Catalog& catalog, const std::vector<std::string>& modules) {
  for (std::size_t i = 1; i < modules.size(); ++i) {
    const ModuleSpec* a = catalog.find(modules[i - 1]);
    const ModuleSpec* b = catalog.find(modules[i]);
    if (!a || !b || fitsAfter(*a, *b)) continue;
    if (a->type == ModuleType::Composed || b->type == ModuleType::Composed) {
      auto describe = [](const ModuleConnector& c) {
        std::string sizes;
        for (double v : c.size) sizes += (sizes.empty() ? "" : ",") + std::to_string(v);
        return c.id + " (" + c.type + ", " + c.gender + ", size [" + sizes + "])";
      };
      return Misfit{static_cast<int>(i), "'" + b->name + "' (connector " + describe(b->connector_in) +
                                             ") does not mate with '" + a->name + "' (connector " +
                                             describe(a->connector_out) + ")"};
    }
    const std::string why =
        a->interface_out == "none"
            ? "'" + b->name + "' cannot follow '" + a->name + "', which ends the arm"
            : "'" + b->name + "' (input " + b->interface_in + ") does not mount on '" + a->name + "' (output " +
                  a->interface_out + ")";
    return Misfit{static_cast<int>(i), why};
  }
  return std::nullopt;
}

}  // namespace modsynth::model
