#include "mlei/tasks/hexapod/scenario.hpp"

#include "mlei/tasks/hexapod/world.hpp"

namespace mlei::tasks::hexapod {

Scenario::Scenario(Environment env, const Damage& damage, ControllerKind controller, const ModelOptions& options)
    : env_(env), damage_(damage), controller_(controller), world_(std::make_shared<const World>(env, damage, options)) {}

Scenario Scenario::parse(std::string_view env, std::string_view damage, std::string_view controller,
                         const ModelOptions& options) {
  return Scenario(parse_environment(env), parse_damage(damage), parse_controller(controller), options);
}

std::string Scenario::name() const { return to_string(env_) + "/" + to_string(damage_) + "/" + to_string(controller_); }

Scenario Scenario::with_controller(ControllerKind controller) const {
  Scenario s = *this;
  s.controller_ = controller;
  return s;
}

}  // namespace mlei::tasks::hexapod
