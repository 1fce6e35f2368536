#pragma once
// What an episode simulates: a terrain, a damage and a controller variant, with the compiled
// and settled world they need. Copies share the world, which is read-only: build a Scenario once
// and evaluate it from any number of threads.
#include <memory>
#include <string>
#include <string_view>

#include "mlei/tasks/hexapod/controller.hpp"
#include "mlei/tasks/hexapod/damage.hpp"
#include "mlei/tasks/hexapod/environment.hpp"
#include "mlei/tasks/hexapod/robot_model.hpp"

namespace mlei::tasks::hexapod {

class World;

class Scenario {
 public:
  /// Compiles and settles the world (a few milliseconds). Throws InputError on bad options.
  explicit Scenario(Environment env = Environment::kFlat, const Damage& damage = {},
                    ControllerKind controller = ControllerKind::k54, const ModelOptions& options = {});
  /// From names: parse_environment(env), parse_damage(damage), parse_controller(controller).
  static Scenario parse(std::string_view env, std::string_view damage, std::string_view controller,
                        const ModelOptions& options = {});

  Environment environment() const { return env_; }
  const Damage& damage() const { return damage_; }
  ControllerKind controller() const { return controller_; }
  std::size_t parameter_count() const { return hexapod::parameter_count(controller_); }
  /// e.g. "hard_stairs/remove:1,shorten:3/54".
  std::string name() const;
  const World& world() const { return *world_; }
  /// The same world driven by another controller variant (shares the compiled model).
  Scenario with_controller(ControllerKind controller) const;

 private:
  Environment env_;
  Damage damage_;
  ControllerKind controller_;
  std::shared_ptr<const World> world_;
};

}  // namespace mlei::tasks::hexapod
