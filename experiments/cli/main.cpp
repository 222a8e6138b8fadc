// wavetank-cli: the command-line program (CLI11 kept to this one file).
#include <CLI/CLI.hpp>
#include <iostream>

#include "experiments/cli/commands.hpp"
#include "models/provenance.hpp"

int main(int argc, char** argv) {
  using namespace wavetank;
  set_command_line(argc, argv);
  CLI::App app{"wavetank: a numerical wave tank around the spring-mass water surface"};
  app.require_subcommand(1);

  SimulateArgs sim;
  auto* s = app.add_subcommand("simulate", "run a scene with an integrator and write a result directory");
  s->add_option("scene", sim.scene, "scene TOML file")->required();
  s->add_option("--set", sim.set, "override a scene key: key=value (repeatable), e.g. --set model.c=10");
  s->add_option("--integrator", sim.integrator, "integrator name (see `wavetank integrators`)");
  s->add_option("--dt", sim.dt, "time step (fixed-step methods; step hint for adaptive ones)");
  s->add_option("--rtol", sim.rtol, "relative tolerance (adaptive methods)");
  s->add_option("--atol", sim.atol, "absolute tolerance (adaptive methods)");
  s->add_option("--out", sim.out, "result directory")->required();
  s->add_flag("--quiet", sim.quiet, "no progress line");

  std::string vscene;
  std::vector<std::string> vset;
  auto* v = app.add_subcommand("validate", "check a scene and print it fully resolved (JSON)");
  v->add_option("scene", vscene, "scene TOML file")->required();
  v->add_option("--set", vset, "override a scene key: key=value");

  bool ijson = false;
  auto* il = app.add_subcommand("integrators", "list the registered integrators");
  il->add_flag("--json", ijson, "machine-readable");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int rc = app.exit(e);
    return rc == 0 ? 0 : 2;
  }
  if (s->parsed()) return cmd_simulate(sim);
  if (v->parsed()) return cmd_validate(vscene, vset);
  if (il->parsed()) return cmd_integrators(ijson);
  return 2;
}
