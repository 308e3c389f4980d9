#include "options_table.hpp"

#include <string>

#include "io/option_bindings.hpp"

namespace agtrack {

namespace {

// The rows of the options bound to a struct (io/option_bindings.cpp), defaults from the struct.
template <class S>
void append(std::vector<OptionDef>& t, const OptionBindings<S>& bindings) {
  for (OptionDef& d : bindings.definitions()) t.push_back(std::move(d));
}

}  // namespace

std::vector<OptionDef> buildOptionTable() {
  std::vector<OptionDef> t;
  append(t, simulationBindings());
  append(t, robotBindings());
  append(t, referenceBindings());
  append(t, uavBindings());
  append(t, controllerBindings());
  append(t, kanayamaBindings());
  append(t, mpcBindings());
  append(t, disturbanceBindings());
  append(t, unmodeledDisturbanceBindings());
  append(t, observerBindings());
  append(t, estimatorBindings());
  append(t, metricsBindings());
  append(t, outputBindings());
  append(t, liveBindings());
  return t;
}

}  // namespace agtrack
