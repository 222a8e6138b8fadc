#include "run/check.hpp"

#include "integrators/registry.hpp"
#include "io/scene_io.hpp"

namespace wavetank {

void check_runnable(const Scene& sc) {
  validate_scene(sc);
  const auto model = make_model<double>(sc);  // the layout only; cheap next to any run
  check_integrator_for(find_integrator(sc.time.integrator), sc.time.integrator, sc, model->state_size(),
                       model->second_order() != nullptr);
}

}  // namespace wavetank
