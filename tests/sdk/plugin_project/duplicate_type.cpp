// Registers a type under a name icosa already uses: loading it must fail with one line.
#include "components/runtime/component.hpp"
#include "components/runtime/plugin.hpp"

namespace {
class Impostor final : public icosa::components::runtime::Component {
 public:
  using Component::Component;
};
}  // namespace

ICOSA_COMPONENT_PLUGIN(registry) { registry.add<Impostor>("demo_robot", "not the real one"); }
